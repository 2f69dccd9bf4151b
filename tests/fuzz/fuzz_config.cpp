// libFuzzer target: config parsing with --set (params::resolve over every section wavedir
// knows, as `wavedir check` and every command resolve their config). The input is a config
// file's text, then a line "%%%%", then one --set assignment per line ("window.n=20").
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/experiment/sections.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto sections = wavedir::experiment::all_sections();
  const auto parts = wavedir::fuzz::split_parts({reinterpret_cast<const char*>(data), size}, "%%%%");
  const std::string path = wavedir::fuzz::scratch_file("config.json");
  wavedir::fuzz::write_file(path, parts[0]);
  std::vector<std::string> sets;
  if (parts.size() > 1) {
    std::string_view rest = parts[1];
    while (!rest.empty()) {
      const std::size_t eol = rest.find('\n');
      sets.emplace_back(rest.substr(0, eol));
      rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
    }
  }
  // An empty config part stands for no --config at all.
  return wavedir::fuzz::run_one([&] { (void)wavedir::params::resolve(sections, parts[0].empty() ? "" : path, sets); });
}
