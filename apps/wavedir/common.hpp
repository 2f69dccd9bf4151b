#pragma once
// What every subcommand shares: --config/--set, config resolution, reports, output folders.
// Apps only parse arguments and print; the work is in lib/.
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "wavedir/core/params.hpp"

namespace wavedir::app {

struct CommonOptions {
  std::string config;
  std::vector<std::string> sets;
};

// Adds --config FILE and --set key.path=value (repeatable) to a subcommand.
void add_config_options(CLI::App* command, CommonOptions& options);

// Defaults < --config < --set for `sections`; every other known section in the file is validated
// too, so a typo anywhere is an error. Throws ConfigError listing every problem.
nlohmann::json resolve_config(const std::vector<const params::Section*>& sections, const CommonOptions& options);

// A subcommand that a later release implements: says so and exits 2.
void add_unavailable_command(CLI::App& app, const std::string& name, const std::string& description);

// Creates `dir` when missing; remove_if_created() undoes it when the command fails, so a failed
// command leaves nothing behind.
class OutputDir {
 public:
  explicit OutputDir(const std::string& dir);
  ~OutputDir();
  void keep() { keep_ = true; }

 private:
  std::string dir_;
  bool created_ = false, keep_ = false;
};

// Prints a JSON result to stdout (the only thing commands print there).
void print_result(const nlohmann::json& result);

}  // namespace wavedir::app
