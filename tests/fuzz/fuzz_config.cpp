// libFuzzer target: config parsing with --set, as every command does it: params::resolve over
// every section wavedir knows (defaults < config file < --set), then each resolved section
// turned into its typed config (clean_binder().read, ...), where a value that validation
// let through must not break the conversion. The input is a config file's text, then a line
// "%%%%", then one --set assignment per line ("window.n=20").
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/experiment/compare_params.hpp"
#include "wavedir/experiment/sections.hpp"
#include "wavedir/experiment/sweep_params.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/sim/sim_params.hpp"
#include "wavedir/spectral/spectral_params.hpp"
#include "wavedir/train/train_params.hpp"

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
  return wavedir::fuzz::run_one([&] {
    // An empty config part stands for no --config at all.
    const auto config = wavedir::params::resolve(sections, parts[0].empty() ? "" : path, sets);
    (void)wavedir::sim::simulate_binder().read(config.at("simulate"));
    (void)wavedir::data::clean_binder().read(config.at("clean"));
    (void)wavedir::data::segment_binder().read(config.at("segment"));
    (void)wavedir::data::window_binder().read(config.at("window"));
    (void)wavedir::train::train_binder().read_checked(config.at("train"), "train config");
    (void)wavedir::metrics::eval_binder().read_checked(config.at("eval"), "eval config");
    (void)wavedir::experiment::read_compare_config(config.at("compare"), config.at("train"));
    (void)wavedir::experiment::read_sweep_config(config.at("sweep"), sections);
    (void)wavedir::spectral::spectral_binder().read(config.at("spectral"));
  });
}
