// The bad-inputs corpus (tests/bad-inputs/README.md): every case folder is run with the real CLI
// on a copy of itself, and must give its expected exit code and message, leave no output behind
// when it fails, and leave its inputs byte for byte as they were.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using wavedir::test::read_text;
using wavedir::test::TempDir;

namespace {

// Every regular file under `root`, by its path relative to it, with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = read_text(entry.path().string());
  return files;
}

std::vector<std::string> entries_under(const fs::path& root) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(root)) names.push_back(fs::relative(entry.path(), root).string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Run {
  int exit_code = -1;
  std::string err;
};

// Runs `wavedir <args>` inside `dir`, stdin empty, bounded in time (a hang fails the case).
Run run_in(const fs::path& dir, const std::string& args, const fs::path& err_file) {
  const std::string cmd = "cd '" + dir.string() + "' && timeout 120 '" + WAVEDIR_BINARY + "' " + args + " </dev/null >/dev/null 2>'" +
                          err_file.string() + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.err = read_text(err_file.string());
  return r;
}

std::string trimmed_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

TEST_CASE("every case of the bad-inputs corpus gives its exit code and message, no partial output, inputs untouched",
          "[e2e][bad-inputs]") {
  const fs::path corpus = wavedir::test::source_path("tests/bad-inputs");
  std::vector<fs::path> cases;
  for (const auto& entry : fs::directory_iterator(corpus))
    if (entry.is_directory()) cases.push_back(entry.path());
  std::sort(cases.begin(), cases.end());
  REQUIRE(cases.size() >= 25);

  for (const auto& source : cases) {
    const std::string name = source.filename().string();
    INFO("case tests/bad-inputs/" << name);
    REQUIRE(fs::is_regular_file(source / "args"));
    REQUIRE(fs::is_regular_file(source / "expect.json"));
    const std::string args_text = trimmed_line(read_text((source / "args").string()));
    REQUIRE(args_text.find('\n') == std::string::npos);  // one line
    const auto expect = nlohmann::json::parse(read_text((source / "expect.json").string()));
    REQUIRE(expect.contains("exit"));
    const int expected_exit = expect["exit"].get<int>();
    const std::string message = expect.value("message", "");

    TempDir work;
    const fs::path copy = fs::path(work.path()) / "case", out = fs::path(work.path()) / "out";
    fs::copy(source, copy, fs::copy_options::recursive);
    fs::remove(copy / "args");
    fs::remove(copy / "expect.json");
    fs::create_directory(out);
    const auto before = snapshot(copy);
    // OUT as a word or the start of a path stands for the fresh output folder.
    const std::string args = std::regex_replace(args_text, std::regex("(^|[ =])OUT(?=$|[ /])"), "$1" + out.string());
    INFO("wavedir " << args);

    const Run r = run_in(copy, args, fs::path(work.path()) / "stderr.txt");
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == expected_exit);
    if (!message.empty()) CHECK_THAT(r.err, Catch::Contains(message));
    CHECK_THAT(r.err, !Catch::Contains("internal error"));
    // The inputs are byte-identical, and nothing was added beside them.
    const auto after = snapshot(copy);
    std::vector<std::string> changed;
    for (const auto& [file, bytes] : after)
      if (!before.count(file) || before.at(file) != bytes) changed.push_back(file);
    for (const auto& [file, bytes] : before)
      if (!after.count(file)) changed.push_back(file + " (removed)");
    CHECK(changed == std::vector<std::string>{});
    if (expected_exit == 0) {
      const auto outputs = expect.value("outputs", std::vector<std::string>{});
      CHECK_FALSE(entries_under(out).empty());
      for (const auto& output : outputs) {
        INFO("expected output " << output);
        CHECK(fs::exists(out / output));
      }
    } else {
      CHECK(entries_under(out).empty());  // a failed command leaves nothing, not even a temporary
    }
  }
}
