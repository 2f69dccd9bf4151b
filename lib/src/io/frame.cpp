#include "wavedir/io/frame.hpp"

#include <algorithm>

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

}  // namespace wavedir::io
