// validate_reports FILE...: checks each report against its schema in docs/schemas/ (the tests'
// validator, tests/support/json_schema.hpp); prints every violation, exits 1 on any.
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "json_schema.hpp"

int main(int argc, char** argv) {
  int bad = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i]);
    const auto report = nlohmann::json::parse(in, nullptr, false);
    const auto errors = report.is_discarded() ? std::vector<std::string>{"not valid JSON"}
                                              : wavedir::test::validate_report(report);
    for (const auto& e : errors) std::cerr << argv[i] << ": " << e << "\n";
    bad += !errors.empty();
  }
  std::cerr << "validate_reports: " << argc - 1 - bad << " of " << argc - 1 << " reports match their schemas\n";
  return bad ? 1 : 0;
}
