// libFuzzer target: the CSV reader through a shipped format file (configs/formats/*.json), as
// `clean --format F --input FOLDER` reads an export. The input's first line names the format
// file; the rest holds the format's source files in the order of its "sources", separated by
// lines "%%%%" (docs/reliability.md). Missing parts are missing files.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>

#include "fuzz_support.hpp"
#include "wavedir/io/format.hpp"
#include "wavedir/io/log_reader.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kMaxRows = 10000;

// Every shipped format, loaded once, by file name.
const std::map<std::string, wavedir::io::LogFormat>& formats() {
  static const auto all = [] {
    std::map<std::string, wavedir::io::LogFormat> loaded;
    for (const auto& entry : fs::directory_iterator(std::string(WAVEDIR_SOURCE_DIR) + "/configs/formats"))
      if (entry.path().extension() == ".json") loaded.emplace(entry.path().filename().string(), wavedir::io::load_format(entry.path().string()));
    return loaded;
  }();
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t eol = bytes.find('\n');
  if (eol == std::string_view::npos) return 0;
  const auto format = formats().find(std::string(bytes.substr(0, eol)));
  if (format == formats().end()) return 0;
  const auto parts = wavedir::fuzz::split_parts(bytes.substr(eol + 1), "%%%%");
  const std::string dir = wavedir::fuzz::scratch_file("export");
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  fs::create_directory(dir);
  const auto& sources = format->second.sources;
  for (std::size_t i = 0; i < sources.size() && i < parts.size(); ++i) wavedir::fuzz::write_file(dir + "/" + sources[i].file, parts[i]);
  // A one-file format reads the file itself, as the CLI's --input FILE does; others the folder.
  const std::string input = sources.size() == 1 ? dir + "/" + sources[0].file : dir;
  return wavedir::fuzz::run_one([&] {
    auto log = wavedir::io::open_log(input, format->second);
    std::vector<double> row;
    double last_time = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < kMaxRows && log->next(row); ++i) {
      if (row.size() != log->columns().size()) std::abort();
      // A uniform grid's times strictly increase (a grid that stands still never ends).
      if (format->second.time_base == wavedir::io::TimeBase::Uniform && !(row[0] > last_time)) std::abort();
      last_time = row[0];
    }
  });
}
