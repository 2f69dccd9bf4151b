#include "common.hpp"

#include <filesystem>
#include <iostream>

#include "wavedir/core/error.hpp"
#include "wavedir/experiment/sections.hpp"

namespace wavedir::app {

void add_config_options(CLI::App* command, CommonOptions& options) {
  command->add_option("--config,-c", options.config, "JSON config file (sections named after the stages)")
      ->check(CLI::ExistingFile);
  command->add_option("--set", options.sets, "override a parameter: --set window.n=20 (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
}

nlohmann::json resolve_config(const std::vector<const params::Section*>& sections, const CommonOptions& options) {
  // Validate against every known section (a pipeline file holds them all), keep the ones asked for.
  const auto all = experiment::all_sections();
  nlohmann::json resolved = params::resolve(all, options.config, options.sets);
  nlohmann::json out = nlohmann::json::object();
  for (const auto* s : sections) out[s->name] = resolved[s->name];
  return out;
}

void add_unavailable_command(CLI::App& app, const std::string& name, const std::string& description) {
  auto* cmd = app.add_subcommand(name, description + " (not available yet)");
  cmd->allow_extras();
  cmd->callback([name] { throw ConfigError("wavedir " + name + " is not available yet in this version"); });
}

OutputDir::OutputDir(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir_)) {
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw DataError(dir_ + ": cannot create the output folder (" + ec.message() + ")");
    created_ = true;
  } else if (!std::filesystem::is_directory(dir_)) {
    throw DataError(dir_ + ": exists and is not a folder");
  }
}

OutputDir::~OutputDir() {
  if (created_ && !keep_) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
}

void print_result(const nlohmann::json& result) { std::cout << result.dump(2) << std::endl; }

}  // namespace wavedir::app
