// The `clean` section: each parameter declared once (docs/design.md §2).
#include <cmath>

#include "wavedir/core/error.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/schema.hpp"

namespace wavedir::data {
namespace {

using params::Json;
using params::Type;

Json default_bounds() {
  // Sensor ranges of an SBG Ellipse (accelerometer +-16 g, gyroscope +-1000 deg/s), unit
  // quaternion components, Euler angles in either (-pi, pi] or [0, 2 pi) for yaw.
  return Json{{"accel_x", {-160.0, 160.0}},    {"accel_y", {-160.0, 160.0}},   {"accel_z", {-160.0, 160.0}},
              {"gyro_x", {-17.5, 17.5}},       {"gyro_y", {-17.5, 17.5}},      {"gyro_z", {-17.5, 17.5}},
              {"north_vel", {-30.0, 30.0}},    {"east_vel", {-30.0, 30.0}},    {"down_vel", {-30.0, 30.0}},
              {"roll", {-3.1416, 3.1416}},     {"pitch", {-1.5708, 1.5708}},   {"yaw", {-6.2832, 6.2832}},
              {"w_quat", {-1.001, 1.001}},     {"x_quat", {-1.001, 1.001}},    {"y_quat", {-1.001, 1.001}},
              {"z_quat", {-1.001, 1.001}},     {"heave_period", {0.0, 100.0}}, {"heave_motion", {-50.0, 50.0}},
              {"heave_accel", {-160.0, 160.0}}};
}

std::optional<std::string> check_bounds(const Json& v) {
  if (!v.is_object()) return "expected an object {column: [min, max]}";
  const auto& cols = canonical_columns();
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (std::find(cols.begin(), cols.end(), it.key()) == cols.end()) return "unknown column \"" + it.key() + "\"";
    if (it.value().is_null()) continue;  // removes a default bound
    if (!it.value().is_array() || it.value().size() != 2 || !it.value()[0].is_number() || !it.value()[1].is_number())
      return "bound of \"" + it.key() + "\" must be [min, max]";
    if (it.value()[0].get<double>() > it.value()[1].get<double>()) return "bound of \"" + it.key() + "\" has min > max";
  }
  return std::nullopt;
}

std::optional<std::string> check_channels(const Json& v) {
  if (!v.is_array()) return "expected a list of column names";
  const auto& cols = canonical_columns();
  for (const auto& c : v) {
    if (!c.is_string() || std::find(cols.begin(), cols.end(), c.get<std::string>()) == cols.end())
      return "unknown column " + c.dump();
  }
  return std::nullopt;
}

}  // namespace

const params::Section& clean_section() {
  static const params::Section s{
      "clean",
      "removes non-finite values, out-of-range values, spikes, time reversals and stationary periods",
      {
          {"bounds", Type::Json, default_bounds(), {}, {}, {},
           "physical bounds {column: [min, max]}; rows outside are dropped (reason out_of_bounds). Entries given "
           "replace the defaults for those columns; null removes a bound",
           check_bounds},
          {"spike.channels", Type::Json, Json{"accel_x", "accel_y", "accel_z", "gyro_x", "gyro_y", "gyro_z", "mag_x", "mag_y", "mag_z"}, {}, {},
           {}, "channels tested for isolated spikes", check_channels},
          {"spike.half_window", Type::Int, 5, 1.0, 200.0, {}, "rows on each side of the tested row in the median/MAD test", {}},
          {"spike.threshold", Type::Number, 8.0, 1.0, 1e6, {},
           "a value further than this many robust standard deviations (1.4826 MAD) from the local median is a spike", {}},
          {"spike.min_scale", Type::Number, 1e-3, 0.0, {}, {},
           "floor of the robust scale in channel units, so a flat signal does not make noise a spike", {}},
          {"stationary.speed_mps", Type::Number, 0.2, 0.0, {}, {},
           "speed (m/s) of the horizontal velocity averaged as a vector over stationary.window_s (the orbital motion cancels) below which the vehicle counts as stationary", {}},
          {"stationary.window_s", Type::Number, 3.0, 0.0, 600.0, {},
           "centred averaging window of the speed, s (orbital velocity makes the instantaneous speed oscillate)", {}},
          {"stationary.min_duration_s", Type::Number, 5.0, 0.0, {}, {},
           "a slow period is dropped (reason stationary) only when it lasts at least this long, s. Its rows wait for "
           "the decision in at most 4 MiB of memory, the rest in a temporary file beside the output", {}},
          {"gap_s", Type::Number, 0.5, 0.0, {}, {}, "a time step larger than this, s, starts a new piece", {}},
          {"min_kept_share", Type::Number, 0.05, 0.0, 1.0, {},
           "clean fails (exit 1, naming the rule that dropped the most rows) when it keeps less than this share of "
           "the input rows, and always when it keeps none; 0: only when it keeps none", {}},
      }};
  return s;
}

CleanConfig clean_config_from_json(const Json& j) {
  CleanConfig c;
  for (auto it = j.at("bounds").begin(); it != j.at("bounds").end(); ++it) {
    if (it.value().is_null()) continue;
    c.bounds[it.key()] = {it.value()[0].get<double>(), it.value()[1].get<double>()};
  }
  c.spike_channels = params::at(j, "spike.channels").get<std::vector<std::string>>();
  c.spike_half_window = params::at(j, "spike.half_window").get<int>();
  c.spike_threshold = params::at(j, "spike.threshold").get<double>();
  c.spike_min_scale = params::at(j, "spike.min_scale").get<double>();
  c.stationary_speed = params::at(j, "stationary.speed_mps").get<double>();
  c.stationary_window_s = params::at(j, "stationary.window_s").get<double>();
  c.stationary_min_duration_s = params::at(j, "stationary.min_duration_s").get<double>();
  c.gap_s = params::at(j, "gap_s").get<double>();
  c.min_kept_share = params::at(j, "min_kept_share").get<double>();
  return c;
}

}  // namespace wavedir::data
