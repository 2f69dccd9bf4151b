#pragma once
// Conversion of a canonical row from the ENU convention of ROS sbg_driver (`use_enu: true`)
// to wavedir's NED convention (docs/design.md §3). sbg_driver builds its ENU output from the
// device's NED data as: velocity (x, y, z) = (east, north, -down); body axes forward-left-up,
// so accel/gyro/mag (x, -y, -z); Euler (roll, -pitch, pi/2 - yaw); quaternion (w, x, -y, -z).
// A format maps each source axis onto the canonical column of the axis it lies along
// (ENU x = east -> east_vel, z = up -> down_vel, body y = left -> accel_y, ...); this function
// then undoes the driver's sign flips and heading reference, exactly inverting the mapping.
#include <string>
#include <vector>

namespace wavedir::io {

// Positions of the canonical columns a row holds (-1 when absent), resolved once per reader.
struct CanonicalSlots {
  int down_vel = -1, roll = -1, pitch = -1, yaw = -1;
  int accel_y = -1, accel_z = -1, gyro_y = -1, gyro_z = -1, mag_y = -1, mag_z = -1;
  int w_quat = -1, x_quat = -1, y_quat = -1, z_quat = -1;
  explicit CanonicalSlots(const std::vector<std::string>& columns);
};

// In place, angles in radians; yaw comes out in (-pi, pi].
void enu_to_ned(std::vector<double>& row, const CanonicalSlots& slots);

// Turns the heading by `offset_rad` about the down axis (a magnetic declination: true = magnetic
// + declination, east positive): yaw + offset, wrapped to (-pi, pi], and the body-to-NED
// quaternion q becomes (cos(offset/2), 0, 0, sin(offset/2)) * q. Other columns are unchanged
// (velocities from GNSS are already true; the magnetometer stays as measured).
void turn_heading(std::vector<double>& row, const CanonicalSlots& slots, double offset_rad);

}  // namespace wavedir::io
