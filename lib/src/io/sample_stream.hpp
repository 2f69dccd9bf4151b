#pragma once
// A stream of time-stamped samples of canonical values, one per source of a format: a text
// source (SourceStream) or one message of a binary log (SbgMessageStream). The merge onto one
// time base (format_log_reader.cpp) reads sources only through this interface.
#include <cstdint>
#include <string>
#include <vector>

namespace wavedir::io::detail {

struct Sample {
  double time = 0.0;  // seconds
  std::vector<double> values;
  std::int64_t line = 0;  // source line (text) or frame number (binary), for messages
};

class SampleStream {
 public:
  virtual ~SampleStream() = default;
  virtual const std::vector<std::string>& outputs() const = 0;  // canonical names, in `values` order
  virtual const std::string& path() const = 0;                  // the file being read
  virtual bool read(Sample& sample) = 0;                        // false at the end
};

}  // namespace wavedir::io::detail
