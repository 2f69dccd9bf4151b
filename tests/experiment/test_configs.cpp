#include <catch2/catch.hpp>

#include <filesystem>

#include "run_command.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/experiment/sections.hpp"
#include "wavedir/io/format.hpp"

namespace fs = std::filesystem;

TEST_CASE("every shipped config validates against the declarations", "[configs]") {
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(wavedir::test::source_path("configs"))) {
    if (entry.path().extension() != ".json") continue;
    const std::string path = entry.path().string();
    INFO(path);
    if (entry.path().parent_path().filename() == "formats") {
      CHECK_NOTHROW(wavedir::io::load_format(path));
    } else {
      CHECK_NOTHROW(wavedir::params::resolve(wavedir::experiment::all_sections(), path, {}));
    }
    ++checked;
  }
  CHECK(checked >= 8);
}
