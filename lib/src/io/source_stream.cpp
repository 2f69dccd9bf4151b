#include "source_stream.hpp"

#include <cmath>
#include <memory>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"

namespace wavedir::io::detail {
namespace {

CsvOptions csv_options(const SourceSpec& spec) {
  CsvOptions options;
  options.separator = spec.separator;
  options.skip_lines = spec.skip_lines;
  options.units_row = spec.units_row;
  options.comment = spec.comment;
  options.header_in_comment = spec.header_in_comment;
  return options;
}

// Days from 1970-01-01 to the proleptic Gregorian date (y, m, d): years counted from March, so
// the leap day is the last day of the shifted year.
double days_since_epoch(double year, double month, double day) {
  const long y = static_cast<long>(year) - (month <= 2 ? 1 : 0);
  const long m = static_cast<long>(month);
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long year_of_era = y - era * 400;                                   // [0, 399]
  const long day_of_year = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + static_cast<long>(day) - 1;  // [0, 365]
  const long day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return static_cast<double>(era * 146097 + day_of_era - 719468);  // 719468: 0000-03-01 to 1970-01-01
}

// Degrees to radians for the Euler angles and the angular rates when the format says so.
double unit_factor(const std::string& canonical, const LogFormat& format) {
  const bool euler = canonical == "roll" || canonical == "pitch" || canonical == "yaw";
  const bool rate = canonical == "gyro_x" || canonical == "gyro_y" || canonical == "gyro_z";
  if ((euler && format.angle_unit == AngleUnit::Deg) || (rate && format.rate_unit == AngleUnit::Deg)) return 1.0 / kDegPerRad;
  return 1.0;
}

// The units row must show what the format file expects: an export of another generation of the
// same logger (sbgECom 4.0 writes Euler angles in rad, 5.x in deg) would otherwise be read with
// a wrong factor and no error. The row is read by a second reader that takes it as its first
// data row.
class UnitsRow {
 public:
  UnitsRow(const SourceSpec& spec, const std::string& path, const LogFormat& format) : format_(format) {
    bool stated = !spec.time_unit.empty() || !spec.quaternion_unit.empty();
    for (const auto& map : spec.columns) stated = stated || !map.unit.empty();
    if (!spec.units_row || !stated) return;  // nothing to check: the file is opened once
    CsvOptions options = csv_options(spec);
    options.units_row = false;
    reader_ = std::make_unique<CsvReader>(path, options);
    if (!reader_->next()) throw DataError(located(path, 0, 0, "missing units row after the header"));
  }

  void check(int column, const std::string& expected) const {
    if (expected.empty() || !reader_) return;
    const std::string found(reader_->field(column));
    if (same_unit(found, expected)) return;
    throw DataError(located(reader_->path(), reader_->line(), column + 1,
                            "column '" + reader_->header()[static_cast<std::size_t>(column)] + "' is in '" + found +
                                "' by the units row, but the format file " + format_.path + " expects '" + expected +
                                "': this export is not the layout that format describes (docs/formats.md lists the shipped formats)"));
  }

 private:
  const LogFormat& format_;
  std::unique_ptr<CsvReader> reader_;
};

}  // namespace

SourceStream::SourceStream(const SourceSpec& spec, const std::string& path, const LogFormat& format, bool strictly_increasing)
    : reader_(path, csv_options(spec)),
      spec_(spec),
      time_column_(spec.calendar_columns.empty() ? reader_.require_column(spec.time_column) : -1),
      strictly_increasing_(strictly_increasing) {
  for (const auto& name : spec.calendar_columns) calendar_.push_back(name.empty() ? -1 : reader_.require_column(name));
  const UnitsRow units(spec, path, format);
  if (time_column_ >= 0) units.check(time_column_, spec.time_unit);
  for (const auto& map : spec.columns) {
    const int column = map.optional ? reader_.column_index(map.source) : reader_.require_column(map.source);
    if (column < 0) continue;
    units.check(column, map.unit);
    const double factor = unit_factor(map.canonical, format);
    inputs_.push_back({column, map.scale * factor, map.offset * factor});
    outputs_.push_back(map.canonical);
  }
  if (!spec.quaternion_columns.empty()) {
    // Source order -> canonical (w, x, y, z).
    const int w = spec.quaternion_order == QuaternionOrder::WXYZ ? 0 : 3;
    const int first_vector = spec.quaternion_order == QuaternionOrder::WXYZ ? 1 : 0;
    const int order[4] = {w, first_vector, first_vector + 1, first_vector + 2};
    const char* names[4] = {"w_quat", "x_quat", "y_quat", "z_quat"};
    for (int i = 0; i < 4; ++i) {
      const int column = reader_.require_column(spec.quaternion_columns[static_cast<std::size_t>(order[i])]);
      units.check(column, spec.quaternion_unit);
      inputs_.push_back({column, 1.0, 0.0});
      outputs_.push_back(names[i]);
    }
  }
}

// A clock that wraps (sbgECom's 32-bit microsecond counter, every 71.6 min) is unwrapped
// where it jumps back by more than half its period.
double SourceStream::seconds(double raw_time) {
  if (spec_.time_wrap > 0 && std::isfinite(raw_time)) {
    if (have_time_ && raw_time < last_raw_time_ - spec_.time_wrap / 2) wraps_ += 1;
    last_raw_time_ = raw_time;
  }
  return (raw_time + wraps_ * spec_.time_wrap) * spec_.time_scale + spec_.time_offset;
}

// Seconds since 1970 (UTC) of the row's calendar columns; NaN when a field is missing or out of
// its range (month 1..12, day 1..31, hour 0..23, minute 0..59, second 0..60, ms 0..999.999).
double SourceStream::calendar_seconds() const {
  static const double lows[7] = {-9999, 1, 1, 0, 0, 0, 0}, highs[7] = {9999, 12, 31, 23, 59, 60, 999.999999};
  double v[7] = {0, 0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < calendar_.size(); ++i) {
    if (calendar_[i] < 0) continue;
    v[i] = reader_.number(calendar_[i]);
    if (!(v[i] >= lows[i] && v[i] <= highs[i])) return std::nan("");
    if (i < 5 && v[i] != std::floor(v[i])) return std::nan("");  // year .. minute are whole numbers
  }
  return days_since_epoch(v[0], v[1], v[2]) * 86400.0 + v[3] * 3600.0 + v[4] * 60.0 + v[5] + v[6] * 1e-3;
}

bool SourceStream::read(Sample& sample) {
  while (reader_.next()) {
    const double time = seconds(time_column_ >= 0 ? reader_.number(time_column_) : calendar_seconds());
    if (strictly_increasing_ && (!std::isfinite(time) || (have_time_ && time <= last_time_))) continue;
    if (std::isfinite(time)) {
      have_time_ = true;
      last_time_ = time;
    }
    sample.time = time;
    sample.line = reader_.line();
    sample.values.resize(inputs_.size());
    for (std::size_t i = 0; i < inputs_.size(); ++i) sample.values[i] = reader_.number(inputs_[i].column) * inputs_[i].scale + inputs_[i].offset;
    return true;
  }
  return false;
}

}  // namespace wavedir::io::detail
