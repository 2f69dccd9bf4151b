#pragma once
// Runs the built `wavedir` binary for end-to-end tests and captures what it printed.
#include <string>

namespace wavedir::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `WAVEDIR_BINARY <args>` through the shell (args are shell words, quote them yourself).
CommandResult run_wavedir(const std::string& args);

// Path of a file under the source tree, e.g. source_path("configs/clean/pool.json").
std::string source_path(const std::string& relative);

}  // namespace wavedir::test
