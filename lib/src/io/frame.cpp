#include "wavedir/io/frame.hpp"

#include <algorithm>
#include <cmath>

#include "wavedir/core/angles.hpp"

namespace wavedir::io {
namespace {
int position(const std::vector<std::string>& columns, const char* name) {
  const auto found = std::find(columns.begin(), columns.end(), name);
  return found == columns.end() ? -1 : static_cast<int>(found - columns.begin());
}
}  // namespace

CanonicalSlots::CanonicalSlots(const std::vector<std::string>& columns)
    : down_vel(position(columns, "down_vel")),
      roll(position(columns, "roll")),
      pitch(position(columns, "pitch")),
      yaw(position(columns, "yaw")),
      accel_y(position(columns, "accel_y")),
      accel_z(position(columns, "accel_z")),
      gyro_y(position(columns, "gyro_y")),
      gyro_z(position(columns, "gyro_z")),
      mag_y(position(columns, "mag_y")),
      mag_z(position(columns, "mag_z")),
      w_quat(position(columns, "w_quat")),
      x_quat(position(columns, "x_quat")),
      y_quat(position(columns, "y_quat")),
      z_quat(position(columns, "z_quat")) {}

void enu_to_ned(std::vector<double>& row, const CanonicalSlots& slots) {
  auto negate = [&row](int slot) {
    if (slot >= 0) row[static_cast<std::size_t>(slot)] = -row[static_cast<std::size_t>(slot)];
  };
  // Up becomes down; the body's left and up axes become starboard and down.
  for (int slot : {slots.down_vel, slots.accel_y, slots.accel_z, slots.gyro_y, slots.gyro_z, slots.mag_y, slots.mag_z, slots.y_quat, slots.z_quat})
    negate(slot);
  negate(slots.pitch);  // nose-down positive about the left axis -> bow-up positive about starboard
  if (slots.yaw >= 0) {
    double& yaw = row[static_cast<std::size_t>(slots.yaw)];
    yaw = wrap_pi(kPi / 2 - yaw);  // counter-clockwise from east -> clockwise from north
  }
}

void turn_heading(std::vector<double>& row, const CanonicalSlots& slots, double offset_rad) {
  if (slots.yaw >= 0) {
    double& yaw = row[static_cast<std::size_t>(slots.yaw)];
    yaw = wrap_pi(yaw + offset_rad);
  }
  if (slots.w_quat < 0 || slots.x_quat < 0 || slots.y_quat < 0 || slots.z_quat < 0) return;
  const double c = std::cos(offset_rad / 2), s = std::sin(offset_rad / 2);
  double& w = row[static_cast<std::size_t>(slots.w_quat)];
  double& x = row[static_cast<std::size_t>(slots.x_quat)];
  double& y = row[static_cast<std::size_t>(slots.y_quat)];
  double& z = row[static_cast<std::size_t>(slots.z_quat)];
  // (c, 0, 0, s) * (w, x, y, z), the Hamilton product.
  const double w2 = c * w - s * z, x2 = c * x - s * y, y2 = c * y + s * x, z2 = c * z + s * w;
  w = w2;
  x = x2;
  y = y2;
  z = z2;
}

}  // namespace wavedir::io
