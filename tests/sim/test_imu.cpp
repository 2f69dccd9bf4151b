// IMU synthesis: frames, quaternion, specific force, magnetometer, against hand values.
#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/rng.hpp"
#include "wavedir/sim/imu.hpp"

using namespace wavedir;
using namespace wavedir::sim;

TEST_CASE("quaternion and Euler angles are one rotation (Hamilton, w first, body -> NED)", "[sim][imu]") {
  // Yaw 90 deg: q = (cos 45, 0, 0, sin 45) and the bow (body x) points east.
  const Eigen::Quaterniond q = quaternion_from_euler(0.0, 0.0, kPi / 2);
  CHECK(q.w() == Approx(std::sqrt(0.5)));
  CHECK(q.z() == Approx(std::sqrt(0.5)));
  const Eigen::Vector3d bow = body_to_ned(0.0, 0.0, kPi / 2) * Eigen::Vector3d::UnitX();
  CHECK(bow.y() == Approx(1.0));
  // Roll 10 deg (starboard down): body y (starboard) gets a down component sin 10 deg.
  CHECK((body_to_ned(deg_to_rad(10), 0, 0) * Eigen::Vector3d::UnitY()).z() == Approx(std::sin(deg_to_rad(10))));
  // Pitch 10 deg (bow up): the bow gets an up (negative down) component.
  CHECK((body_to_ned(0, deg_to_rad(10), 0) * Eigen::Vector3d::UnitX()).z() == Approx(-std::sin(deg_to_rad(10))));

  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const double r = rng.uniform(-1, 1), p = rng.uniform(-1.2, 1.2), y = rng.uniform(-kPi, kPi);
    const Eigen::Quaterniond qq = quaternion_from_euler(r, p, y);
    CHECK(qq.w() >= 0.0);
    CHECK((qq.toRotationMatrix() - body_to_ned(r, p, y)).norm() < 1e-12);
    // Euler angles back from the quaternion (ZYX): the same angles.
    const double roll = std::atan2(2 * (qq.w() * qq.x() + qq.y() * qq.z()), 1 - 2 * (qq.x() * qq.x() + qq.y() * qq.y()));
    const double pitch = std::asin(2 * (qq.w() * qq.y() - qq.z() * qq.x()));
    const double yaw = std::atan2(2 * (qq.w() * qq.z() + qq.x() * qq.y()), 1 - 2 * (qq.y() * qq.y() + qq.z() * qq.z()));
    CHECK(roll == Approx(r).margin(1e-12));
    CHECK(pitch == Approx(p).margin(1e-12));
    CHECK(yaw == Approx(y).margin(1e-12));
  }
}

TEST_CASE("specific force: level at rest (0, 0, -g), and bow up by theta gives +g sin theta on x", "[sim][imu]") {
  VehicleState s;
  VehicleRates r;
  const MagneticField field{0.0, deg_to_rad(63.5), 1.0};
  ImuSample m = ideal_imu(s, r, field, 50.0);
  CHECK(m.accel.x() == Approx(0.0).margin(1e-15));
  CHECK(m.accel.z() == Approx(-kGravity));
  CHECK(m.gyro.norm() == 0.0);
  CHECK(m.alt == 50.0);
  s.pitch = deg_to_rad(10.0);
  m = ideal_imu(s, r, field, 50.0);
  CHECK(m.accel.x() == Approx(kGravity * std::sin(deg_to_rad(10.0))));
  CHECK(m.accel.z() == Approx(-kGravity * std::cos(deg_to_rad(10.0))));
  s.pitch = 0.0;
  s.heave = 0.3;  // 0.3 m down
  CHECK(ideal_imu(s, r, field, 50.0).alt == Approx(49.7));
}

TEST_CASE("magnetometer: the local field rotated into the body", "[sim][imu]") {
  const double inc = deg_to_rad(63.5);
  const MagneticField field{0.0, inc, 1.0};
  VehicleState s;
  s.yaw = kPi / 2;  // heading east: north is to port (-y), the vertical part stays on z
  const ImuSample m = ideal_imu(s, VehicleRates{}, field, 0.0);
  CHECK(m.mag.x() == Approx(0.0).margin(1e-12));
  CHECK(m.mag.y() == Approx(-std::cos(inc)));
  CHECK(m.mag.z() == Approx(std::sin(inc)));
}

TEST_CASE("body rates from Euler rates (ZYX kinematics)", "[sim][imu]") {
  // Level: p = roll rate, q = pitch rate, r = yaw rate.
  Eigen::Vector3d w = body_rates(0, 0, 0.1, 0.2, 0.3);
  CHECK(w.x() == Approx(0.1));
  CHECK(w.y() == Approx(0.2));
  CHECK(w.z() == Approx(0.3));
  // Rolled 30 deg and turning at 0.3 rad/s: the turn shows on q (sin 30) and r (cos 30).
  w = body_rates(deg_to_rad(30), 0, 0, 0, 0.3);
  CHECK(w.y() == Approx(0.15));
  CHECK(w.z() == Approx(0.3 * std::cos(deg_to_rad(30))));
}
