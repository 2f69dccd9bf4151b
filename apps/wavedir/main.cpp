// wavedir: the command-line front end. Parses arguments, maps errors to exit codes
// (0 ok, 1 bad data / runtime, 2 usage or config, 130 interrupted) and prints; nothing else.
#include <algorithm>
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
    std::cerr << "wavedir: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    for (auto* sub : app.get_subcommands()) command = sub->get_name();
    // After SIGINT or SIGTERM, a failure is the signal's doing (a system call it cut short
    // fails as a read or write error): the command was interrupted.
    if (interrupt_requested()) {
      std::cerr << "wavedir " << command << ": error: interrupted\n";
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
