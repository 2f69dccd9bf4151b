#pragma once
// One source file of a format, read as time-stamped samples of canonical values (scale,
// offset and angle units applied; the frame is converted later, on merged rows).
#include <cstdint>
#include <string>
#include <vector>

#include "wavedir/io/csv.hpp"
#include "wavedir/io/format.hpp"

namespace wavedir::io::detail {

struct Sample {
  double time = 0.0;  // seconds
  std::vector<double> values;
  std::int64_t line = 0;
};

class SourceStream {
 public:
  // `strictly_increasing`: drop samples whose time is NaN or does not advance (they cannot be
  // interpolated); off for the primary source of a primary-grid merge, whose rows pass
  // through to `clean`, which reports them.
  SourceStream(const SourceSpec& spec, const std::string& path, const LogFormat& format, bool strictly_increasing);

  const std::vector<std::string>& outputs() const { return outputs_; }  // canonical names, in `values` order
  const std::string& path() const { return reader_.path(); }
  bool read(Sample& sample);  // false at the end of the file

 private:
  struct Input {
    int column;
    double scale, offset;
  };
  double seconds(double raw_time);
  double calendar_seconds() const;

  CsvReader reader_;
  const SourceSpec& spec_;
  int time_column_;           // -1 when the time comes from calendar columns
  std::vector<int> calendar_;  // per calendar field its column, -1 where absent
  std::vector<Input> inputs_;
  std::vector<std::string> outputs_;
  bool strictly_increasing_;
  bool have_time_ = false;
  double last_raw_time_ = 0.0, wraps_ = 0.0, last_time_ = 0.0;
};

}  // namespace wavedir::io::detail
