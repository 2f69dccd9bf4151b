// libFuzzer target: the format-file parser (io::load_format). A format it accepts is then used
// on a copy of the repository's sbg, spotter and canonical fixtures, so the values it lets
// through (rates, scales, wraps, calendar columns) meet real rows.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>

#include "fuzz_support.hpp"
#include "wavedir/io/format.hpp"
#include "wavedir/io/log_reader.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kMaxRows = 2000;

// The fixtures' files side by side in the scratch folder (copied once).
const std::string& fixture_dir() {
  static const std::string dir = [] {
    const std::string d = wavedir::fuzz::scratch_file("fixtures");
    fs::create_directory(d);
    const std::string src = std::string(WAVEDIR_SOURCE_DIR) + "/tests/fixtures/";
    for (const char* sub : {"sbg", "spotter"})
      for (const auto& entry : fs::directory_iterator(src + sub))
        if (entry.path().extension() != ".md") fs::copy_file(entry.path(), d + "/" + entry.path().filename().string());
    wavedir::fuzz::write_file(d + "/log.csv", "time,accel_x,yaw\n0,0.1,0.5\n0.1,0.2,0.6\n0.2,0.3,0.7\n");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = wavedir::fuzz::scratch_file("format.json");
  wavedir::fuzz::write_file(path, {reinterpret_cast<const char*>(data), size});
  const std::string& fixtures = fixture_dir();
  return wavedir::fuzz::run_one([&] {
    const wavedir::io::LogFormat format = wavedir::io::load_format(path);
    // Only sources among the fixtures are opened: a format naming /dev/zero would read forever,
    // which is what the user asked for, not a defect.
    for (const auto& source : format.sources) {
      const fs::path file(source.file);
      if (file.has_parent_path() || !fs::is_regular_file(fixtures + "/" + source.file)) return;
    }
    auto log = wavedir::io::open_log(format.sources.size() == 1 ? fixtures + "/" + format.sources[0].file : fixtures, format);
    std::vector<double> row;
    double last_time = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < kMaxRows && log->next(row); ++i) {
      if (row.size() != log->columns().size()) std::abort();
      // A uniform grid's times strictly increase (a grid that stands still never ends).
      if (format.time_base == wavedir::io::TimeBase::Uniform && !(row[0] > last_time)) std::abort();
      last_time = row[0];
    }
  });
}
