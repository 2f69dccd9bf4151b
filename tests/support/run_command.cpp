#include "run_command.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "json_schema.hpp"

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

// Every report a command prints must match its schema in docs/schemas/ (docs/regression.md):
// so every e2e test checks the schema of the reports it makes.
void check_printed_report(const std::string& out) {
  if (out.empty() || out[0] != '{') return;
  const auto report = nlohmann::json::parse(out, nullptr, false);
  if (!report.is_object() || !report.contains("schema_version") || !report.contains("command")) return;
  const auto errors = validate_report(report);
  std::string text;
  for (std::size_t i = 0; i < errors.size() && i < 10; ++i) text += "\n  " + errors[i];
  INFO("the " << report["command"] << " report does not match docs/schemas/:" << text);
  CHECK(errors.empty());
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
  check_printed_report(r.out);
  return r;
}

std::string source_path(const std::string& relative) { return std::string(WAVEDIR_SOURCE_DIR) + "/" + relative; }

}  // namespace wavedir::test
