#include "run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace wavedir::test {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

CommandResult run_wavedir(const std::string& args) {
  static int counter = 0;
  const std::string base = "/tmp/wavedir_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
  const std::string out_path = base + ".out", err_path = base + ".err";
  const std::string cmd = std::string("'") + WAVEDIR_BINARY + "' " + args + " </dev/null >'" + out_path + "' 2>'" + err_path + "'";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return r;
}

std::string source_path(const std::string& relative) { return std::string(WAVEDIR_SOURCE_DIR) + "/" + relative; }

}  // namespace wavedir::test
