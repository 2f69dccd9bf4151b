#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include "wavedir/core/error.hpp"
#include "wavedir/core/params.hpp"

using namespace wavedir;
using namespace wavedir::params;

namespace {
const Section& window_like() {
  static const Section s{"window",
                         "test section",
                         {{"n", Type::Int, 10, 2.0, 1000.0, {}, "window length", {}},
                          {"stride", Type::Int, 1, 1.0, std::nullopt, {}, "stride", {}},
                          {"split.method", Type::String, "random", {}, {}, {"random", "block", "transect"}, "split", {}},
                          {"split.test_fraction", Type::Number, 0.2, 0.0, 1.0, {}, "fraction", {}}}};
  return s;
}
std::vector<const Section*> all() { return {&window_like()}; }
}  // namespace

TEST_CASE("did_you_mean finds close names only", "[params]") {
  CHECK(did_you_mean("strid", {"n", "stride"}) == "stride");
  CHECK(did_you_mean("zzzzzz", {"n", "stride"}).empty());
}

TEST_CASE("defaults < file < --set", "[params]") {
  const std::string path = "test_params_cfg.json";
  std::ofstream(path) << R"({"window": {"n": 20, "split": {"method": "block"}}})";
  Json r = resolve(all(), path, {"window.n=30", "window.split.test_fraction=0.5"});
  CHECK(r["window"]["n"] == 30);
  CHECK(r["window"]["stride"] == 1);
  CHECK(r["window"]["split"]["method"] == "block");
  CHECK(r["window"]["split"]["test_fraction"] == 0.5);
  std::remove(path.c_str());
}

TEST_CASE("every config problem is reported at once, with file and pointer", "[params]") {
  const std::string path = "test_params_bad.json";
  std::ofstream(path) << R"({"window": {"strid": 2, "n": 1, "split": {"method": "blok"}}, "windw": {}})";
  try {
    resolve(all(), path, {"window.n=abc"});
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    CHECK(e.exit_code() == 2);
    CHECK_THAT(msg, Catch::Contains("test_params_bad.json: /window/strid: unknown key (did you mean /window/stride?)"));
    CHECK_THAT(msg, Catch::Contains("/window/n: value 1 is below the minimum 2"));
    CHECK_THAT(msg, Catch::Contains("(did you mean \"block\"?)"));
    CHECK_THAT(msg, Catch::Contains("/windw: unknown section (did you mean /window?)"));
    CHECK_THAT(msg, Catch::Contains("--set window.n: /window/n: expected an integer"));
  }
  std::remove(path.c_str());
}

TEST_CASE("a duplicate key or a number beyond a double does not hide the other problems", "[params]") {
  // Before, the first of these stopped validation: only one error was printed.
  const std::string path = "test_params_dup.json";
  std::ofstream(path) << R"({"window": {"n": 10, "n": 12}})";
  try {
    resolve(all(), path, {"window.stride=1e400", "window.split.test_fraction=2", "window.split={\"method\": \"block\", \"method\": \"random\"}"});
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains("test_params_dup.json: /window/n: duplicate key 'n'"));
    CHECK_THAT(msg, Catch::Contains("--set window.stride: /window/stride: number 1e400 is out of range"));
    CHECK_THAT(msg, Catch::Contains("--set window.split.test_fraction: /window/split/test_fraction: value 2 is above the maximum 1"));
    CHECK_THAT(msg, Catch::Contains("--set window.split: /window/split/method: duplicate key 'method'"));
    CHECK(std::count(msg.begin(), msg.end(), '\n') == 3);  // four problems, one per line
  }
  std::remove(path.c_str());
}

TEST_CASE("invalid JSON names line and column", "[params]") {
  const std::string path = "test_params_syntax.json";
  std::ofstream(path) << "{\n  \"window\": {\n    \"n\": 10,\n  }\n}";
  try {
    resolve(all(), path, {});
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("test_params_syntax.json:4:"));
  }
  std::remove(path.c_str());
}

TEST_CASE("markdown lists every parameter", "[params]") {
  const std::string md = render_markdown(all());
  CHECK_THAT(md, Catch::Contains("| `window.split.method` | string | `\"random\"` | random, block, transect |"));
  CHECK_THAT(md, Catch::Contains("| `window.n` | integer | `10` | [2, 1000] |"));
}

TEST_CASE("an override names its source, and the last assignment of a key wins", "[params]") {
  const Json r = resolve_overrides(all(), "", {{"--set window.n", "window.n", "30"}, {"--n (window.n)", "window.n", "40"}});
  CHECK(r["window"]["n"] == 40);
  CHECK_THROWS_WITH(resolve_overrides(all(), "", {{"--n (window.n)", "window.n", "5000"}}),
                    Catch::Contains("--n (window.n): /window/n: value 5000 is above the maximum 1000"));
  CHECK_THROWS_WITH(resolve(all(), "", {"window.n"}), Catch::Contains("--set: window.n: expected key.path=value"));
}

TEST_CASE("find_param and describe read the declaration", "[params]") {
  const Param* n = find_param(all(), "window.n");
  REQUIRE(n != nullptr);
  CHECK(describe(*n) == "integer, default 10, [2, 1000]");
  REQUIRE(find_param(all(), "window.split.method") != nullptr);
  CHECK(describe(*find_param(all(), "window.split.method")) == "string, default \"random\", random, block, transect");
  CHECK(find_param(all(), "window.m") == nullptr);
  CHECK(find_param(all(), "n") == nullptr);
}

TEST_CASE("a half-open range refuses its maximum and says so", "[params]") {
  Param dir{"dir_deg", Type::Number, Json(), 0.0, 360.0, {}, "direction", {}};
  dir.max_exclusive = true;
  const Section s{"eval", "test", {dir}};
  CHECK(describe(s.params[0]) == "number, default (none), [0, 360)");
  CHECK_NOTHROW(resolve({&s}, "", {"eval.dir_deg=359.9"}));
  CHECK_THROWS_WITH(resolve({&s}, "", {"eval.dir_deg=360"}), Catch::Contains("the range is [0, 360)"));
}

TEST_CASE("--help puts a section's long help after its title, not inside it", "[params]") {
  const Section s{"simulate", "One line.\n\n| a | b |\n|---|---|\n| 1 | 2 |", {{"n", Type::Int, 1, {}, {}, {}, "n", {}}}};
  const std::string help = render_help(s);
  CHECK(help.rfind("Parameters of section 'simulate' (One line.):\n", 0) == 0);
  CHECK_THAT(help, Catch::Contains("\n    | a | b |\n    |---|---|\n    | 1 | 2 |\n\n  simulate.n"));
}
