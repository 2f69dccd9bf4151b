#pragma once
// What every libFuzzer target of tests/fuzz/ shares: a private scratch folder for the files the
// readers open by path, and the rule that decides what counts as a finding.
//
// The rule: a reader may refuse an input only with a wavedir::Error (DataError or ConfigError,
// which name the place). Any other exception (std::out_of_range from nlohmann, std::bad_alloc,
// std::invalid_argument from stoi, ...) surfaces as "internal error" with exit 1 in the CLI, so
// it is reported here as a crash, like a sanitizer error.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "wavedir/core/error.hpp"

namespace wavedir::fuzz {

// One scratch folder per process (libFuzzer's -jobs/-fork run several), removed at exit.
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/wavedir-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) std::abort();
    return pattern;
  }();
  return dir;
}

inline std::string scratch_file(const std::string& name) { return scratch_dir() + "/" + name; }

inline void write_file(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();
}

// `bytes` cut at every line that is exactly `separator` (the multi-part inputs of a target).
inline std::vector<std::string_view> split_parts(std::string_view bytes, std::string_view separator) {
  std::vector<std::string_view> parts;
  const std::string marker = "\n" + std::string(separator) + "\n";
  std::size_t begin = 0;
  for (;;) {
    const std::size_t at = bytes.find(marker, begin);
    if (at == std::string_view::npos) {
      parts.push_back(bytes.substr(begin));
      return parts;
    }
    parts.push_back(bytes.substr(begin, at - begin));
    begin = at + marker.size();
  }
}

// Runs `body`; a wavedir::Error is a refusal (fine), anything else a finding (abort, so
// libFuzzer keeps the input as a crash).
template <typename Body>
int run_one(Body&& body) {
  try {
    body();
  } catch (const wavedir::Error&) {
    // A refusal that names the place: what a reader should do with a bad input.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wavedir fuzz: exception that is not a wavedir::Error: %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace wavedir::fuzz
