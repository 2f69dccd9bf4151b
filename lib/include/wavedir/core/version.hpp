#pragma once
#include <string>

namespace wavedir {

const char* version();        // "0.1.0"
const char* git_commit();     // short hash at configure time, or "unknown"
const char* build_flags();    // build type, compiler, optimisation and native/sanitizer options
std::string version_line();   // "wavedir 0.1.0 (commit abc, Release GNU-12.2 -O3 ...)"

}  // namespace wavedir
