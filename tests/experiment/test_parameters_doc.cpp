#include <catch2/catch.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/experiment/sections.hpp"

TEST_CASE("docs/parameters.md is generated from the declarations and up to date", "[docs]") {
  const std::string expected = wavedir::params::render_markdown(wavedir::experiment::all_sections());
  const std::string committed = wavedir::test::read_text(wavedir::test::source_path("docs/parameters.md"));
  INFO("regenerate with: ./build/apps/wavedir/wavedir check --params-doc > docs/parameters.md");
  CHECK(committed == expected);
}

TEST_CASE("every parameter has help text and a valid default", "[docs]") {
  for (const auto* s : wavedir::experiment::all_sections()) {
    nlohmann::json defaults = nlohmann::json::object();
    defaults[s->name] = wavedir::params::with_defaults(*s, nlohmann::json::object());
    for (const auto& p : s->params) {
      INFO(s->name + "." + p.name);
      CHECK(!p.help.empty());
    }
    const auto problems = wavedir::params::validate({s}, defaults, "defaults");
    for (const auto& p : problems) FAIL_CHECK(p.pointer + ": " + p.message);
  }
}
