#pragma once
// A duration as a person reads it in a log line: enough digits that a fast step does not print
// as "0.0 s" ("0.042 s", "3.21 s", "47.5 s", "812 s", "2 h 05 min").
#include <string>

namespace wavedir {

std::string duration_text(double seconds);

}  // namespace wavedir
