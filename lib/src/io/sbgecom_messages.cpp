#include "sbgecom_messages.hpp"

namespace wavedir::io::detail {

// Layouts of the sbgECom protocol's log messages (NED frame, SI units, angles in radians). IMU
// short stores its delta velocity as m/s^2 x 2^20 and its delta angle as rad/s x 2^26 in i32.
// SHIP_MOTION's heave, accelerations and velocities are positive down, as wavedir's heave.
const std::vector<SbgMessage>& sbgecom_messages() {
  constexpr double kImuShortVelocity = 1.0 / 1048576.0, kImuShortAngle = 1.0 / 67108864.0;
  static const std::vector<SbgMessage> messages = {
      // timestamp u32, status u16, accel f32 x3, gyro f32 x3, temperature, delta velocity x3, delta angle x3
      {"IMU_DATA", 3, 58,
       {{"accel_x", 6, SbgType::F32, 1}, {"accel_y", 10, SbgType::F32, 1}, {"accel_z", 14, SbgType::F32, 1},
        {"gyro_x", 18, SbgType::F32, 1}, {"gyro_y", 22, SbgType::F32, 1}, {"gyro_z", 26, SbgType::F32, 1}}},
      // timestamp u32, status u16, delta velocity i32 x3, delta angle i32 x3, temperature i16
      {"IMU_SHORT", 44, 32,
       {{"accel_x", 6, SbgType::I32, kImuShortVelocity}, {"accel_y", 10, SbgType::I32, kImuShortVelocity},
        {"accel_z", 14, SbgType::I32, kImuShortVelocity}, {"gyro_x", 18, SbgType::I32, kImuShortAngle},
        {"gyro_y", 22, SbgType::I32, kImuShortAngle}, {"gyro_z", 26, SbgType::I32, kImuShortAngle}}},
      // timestamp u32, status u16, magnetic field f32 x3, accel f32 x3
      {"MAG", 4, 30, {{"mag_x", 6, SbgType::F32, 1}, {"mag_y", 10, SbgType::F32, 1}, {"mag_z", 14, SbgType::F32, 1}}},
      // timestamp u32, roll, pitch, yaw f32, their accuracies f32 x3, status u32
      {"EKF_EULER", 6, 32, {{"roll", 4, SbgType::F32, 1}, {"pitch", 8, SbgType::F32, 1}, {"yaw", 12, SbgType::F32, 1}}},
      // timestamp u32, quaternion w, x, y, z f32, accuracies f32 x3, status u32
      {"EKF_QUAT", 7, 36,
       {{"w_quat", 4, SbgType::F32, 1}, {"x_quat", 8, SbgType::F32, 1}, {"y_quat", 12, SbgType::F32, 1}, {"z_quat", 16, SbgType::F32, 1}}},
      // timestamp u32, velocity N, E, D f32, accuracies f32 x3, latitude, longitude (deg), altitude (m) f64,
      // undulation f32, position accuracies f32 x3, status u32
      {"EKF_NAV", 8, 72,
       {{"north_vel", 4, SbgType::F32, 1}, {"east_vel", 8, SbgType::F32, 1}, {"down_vel", 12, SbgType::F32, 1},
        {"lat", 28, SbgType::F64, 1}, {"lon", 36, SbgType::F64, 1}, {"alt", 44, SbgType::F64, 1}}},
      // timestamp u32, status u16, main heave period f32, surge, sway, heave f32, accel x, y, z f32, velocity x, y, z f32
      {"SHIP_MOTION", 9, 46,
       {{"heave_period", 6, SbgType::F32, 1}, {"heave_motion", 18, SbgType::F32, 1}, {"heave_accel", 30, SbgType::F32, 1}}},
  };
  return messages;
}

const SbgMessage* find_sbgecom_message(const std::string& name) {
  for (const auto& message : sbgecom_messages())
    if (name == message.name) return &message;
  return nullptr;
}

std::vector<std::string> sbgecom_message_names() {
  std::vector<std::string> names;
  for (const auto& message : sbgecom_messages()) names.emplace_back(message.name);
  return names;
}

}  // namespace wavedir::io::detail
