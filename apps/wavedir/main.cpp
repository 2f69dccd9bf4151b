// wavedir: the command-line front end. Parses arguments, maps errors to exit codes
// (0 ok, 1 bad data / runtime, 2 usage or config, 130 interrupted) and prints; nothing else.
#include <algorithm>
#include <cctype>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/core/suggest.hpp"
#include "wavedir/core/version.hpp"

namespace {

// The first word that looks like an option the command does not have, with a "did you mean".
// CLI11 checks required options before unexpected ones, so "--ouput x" would read only as
// "--out is required"; the misspelt option is the error a person needs. "" when there is none.
std::string unknown_option_error(CLI::App& app, int argc, char** argv) {
  CLI::App* command = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    if (word.size() < 2 || word[0] != '-' || (word[1] != '-' && !std::isalpha(static_cast<unsigned char>(word[1])))) {
      // A subcommand's name (sweep merge) moves the search into it; other words are values.
      for (CLI::App* sub : command->get_subcommands([](const CLI::App*) { return true; }))
        if (sub->get_name() == word) command = sub;
      continue;
    }
    const std::string name = word.substr(0, word.find('='));
    const bool is_long = name.rfind("--", 0) == 0;
    if (!is_long && name.size() > 2) continue;  // -abc: short flags together, or a negative number
    bool known = false;
    for (const CLI::App* scope = command; scope != nullptr && !known; scope = scope->get_parent())
      known = scope->get_option_no_throw(name) != nullptr;
    if (known) continue;
    std::vector<std::string> names;
    for (const CLI::Option* option : command->get_options())
      for (const auto& long_name : option->get_lnames()) names.push_back("--" + long_name);
    // Of equally near names the one with the same first letter wins ("--ouput": --out, not --input).
    if (is_long && name.size() > 2)
      std::stable_partition(names.begin(), names.end(), [&](const std::string& n) { return n.size() > 2 && n[2] == name[2]; });
    std::string path;  // "sweep merge "
    for (const CLI::App* scope = command; scope != &app && scope != nullptr; scope = scope->get_parent())
      path = scope->get_name() + " " + path;
    return "unknown option '" + name + "'" + wavedir::did_you_mean_suffix(name, names) +
           "; the options are listed by wavedir " + path + "--help";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wavedir;
  // Logs go to stderr; stdout carries results only.
  spdlog::set_default_logger(spdlog::stderr_color_mt("wavedir"));
  spdlog::set_pattern("[%l] %v");
  install_interrupt_handler();

  CLI::App app{"wavedir: wave direction from the motion of unmanned surface vehicles"};
  app.set_version_flag("--version", version_line());
  app.require_subcommand(1);
  app.fallthrough();
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.parse_complete_callback([&] { spdlog::set_level(spdlog::level::from_str(log_level)); });

  app::add_simulate_command(app);
  app::add_clean_command(app);
  app::add_segment_command(app);
  app::add_window_command(app);
  app::add_train_command(app);
  app::add_eval_command(app);
  app::add_sweep_command(app);
  app::add_compare_command(app);
  app::add_spectral_command(app);
  app::add_predict_command(app);
  app::add_check_command(app);

  std::string command = argc > 1 ? argv[1] : "";
  // A word where the command belongs that names none: say so (CLI11 would only say that a
  // subcommand is required).
  if (!command.empty() && command.front() != '-') {
    std::vector<std::string> names;
    const CLI::App& all = app;
    for (const auto* sub : all.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), command) == names.end()) {
      std::cerr << "wavedir: error: unknown command '" << command << "'" << did_you_mean_suffix(command, names)
                << "; the commands are listed by wavedir --help\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string unknown = unknown_option_error(app, argc, argv);
    std::cerr << "wavedir: error: " << (unknown.empty() ? std::string(e.what()) : unknown) << "\n";
    return 2;
  } catch (const std::exception& e) {
    for (auto* sub : app.get_subcommands()) command = sub->get_name();
    // After SIGINT or SIGTERM, a failure is the signal's doing (a system call it cut short
    // fails as a read or write error): the command was interrupted.
    // What failed while stopping (a state that could not be saved on a full disk) is said too.
    if (interrupt_requested()) {
      std::cerr << "wavedir " << command << ": error: interrupted";
      if (dynamic_cast<const Interrupted*>(&e) == nullptr) std::cerr << ", and then: " << e.what();
      std::cerr << "\n";
      return Interrupted().exit_code();
    }
    if (const auto* error = dynamic_cast<const Error*>(&e)) {
      std::cerr << "wavedir " << command << ": error: " << e.what() << "\n";
      return error->exit_code();
    }
    if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
      std::cerr << "wavedir " << command << ": error: out of memory: a size in the config or an input is larger than "
                << "this machine can hold\n";
      return 1;
    }
    std::cerr << "wavedir: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
