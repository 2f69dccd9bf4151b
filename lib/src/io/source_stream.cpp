#include "source_stream.hpp"

#include <cmath>

#include "wavedir/core/angles.hpp"

namespace wavedir::io::detail {
namespace {

CsvOptions csv_options(const SourceSpec& spec) {
  CsvOptions options;
  options.separator = spec.separator;
  options.skip_lines = spec.skip_lines;
  options.units_row = spec.units_row;
  options.comment = spec.comment;
  return options;
}

// Degrees to radians for the Euler angles and the angular rates when the format says so.
double unit_factor(const std::string& canonical, const LogFormat& format) {
  const bool euler = canonical == "roll" || canonical == "pitch" || canonical == "yaw";
  const bool rate = canonical == "gyro_x" || canonical == "gyro_y" || canonical == "gyro_z";
  if ((euler && format.angle_unit == AngleUnit::Deg) || (rate && format.rate_unit == AngleUnit::Deg)) return 1.0 / kDegPerRad;
  return 1.0;
}

}  // namespace

SourceStream::SourceStream(const SourceSpec& spec, const std::string& path, const LogFormat& format, bool strictly_increasing)
    : reader_(path, csv_options(spec)), spec_(spec), time_column_(reader_.require_column(spec.time_column)), strictly_increasing_(strictly_increasing) {
  for (const auto& map : spec.columns) {
    const int column = map.optional ? reader_.column_index(map.source) : reader_.require_column(map.source);
    if (column < 0) continue;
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
      inputs_.push_back({reader_.require_column(spec.quaternion_columns[static_cast<std::size_t>(order[i])]), 1.0, 0.0});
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

bool SourceStream::read(Sample& sample) {
  while (reader_.next()) {
    const double time = seconds(reader_.number(time_column_));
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
