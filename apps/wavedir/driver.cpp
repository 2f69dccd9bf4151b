#include "driver.hpp"

#include <filesystem>
#include <memory>
#include <vector>

#include "wavedir/core/error.hpp"
#include "wavedir/io/folder_lock.hpp"
#include "wavedir/io/new_folders.hpp"

namespace wavedir::app {
namespace {

void create_output_folder(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir)) {
    if (!std::filesystem::is_directory(dir)) throw DataError(dir + ": exists and is not a folder");
    return;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw DataError(dir + ": cannot create the output folder (" + ec.message() + ")");
}

}  // namespace

CLI::App* add_command(CLI::App& parent, const experiment::CommandSpec& spec, const std::string& summary,
                      CommonOptions& common) {
  auto* command = parent.add_subcommand(spec.name.substr(spec.name.rfind(' ') + 1), summary);
  add_config_options(command, common, spec.sections);
  return command;
}

void run_command(const experiment::CommandSpec& spec, const CommonOptions& common,
                 const experiment::CommandPaths& paths, const CommandRun& run) {
  const auto config = resolve_config(spec.sections, common);
  const auto files = experiment::plan_command_files(spec, common.config, paths);
  // Declared first, so that it is destroyed last: by then the transaction has removed what it
  // staged, and a folder that holds nothing else is empty.
  io::NewFolders made(files.folders);
  io::OutputTransaction outputs(files.plan);
  for (const auto& dir : files.output_folders) create_output_folder(dir);
  std::vector<std::unique_ptr<io::FolderLock>> locks;
  const std::string family = spec.name.substr(0, spec.name.find(' '));  // "sweep" of "sweep merge"
  for (const auto& dir : files.locked) locks.push_back(std::make_unique<io::FolderLock>(dir, family));
  const auto report = run(config);
  outputs.commit();
  made.keep();
  if (!report.is_null()) print_result(report);
}

}  // namespace wavedir::app
