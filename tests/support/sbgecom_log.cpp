#include "sbgecom_log.hpp"

#include <cstring>

namespace wavedir::test {

SbgPayload& SbgPayload::u16(std::uint16_t v) {
  bytes_ += static_cast<char>(v & 0xFF);
  bytes_ += static_cast<char>(v >> 8);
  return *this;
}
SbgPayload& SbgPayload::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes_ += static_cast<char>((v >> (8 * i)) & 0xFF);
  return *this;
}
SbgPayload& SbgPayload::i32(std::int32_t v) { return u32(static_cast<std::uint32_t>(v)); }
SbgPayload& SbgPayload::f32(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return u32(bits);
}
SbgPayload& SbgPayload::f64(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  u32(static_cast<std::uint32_t>(bits & 0xFFFFFFFFu));
  return u32(static_cast<std::uint32_t>(bits >> 32));
}
SbgPayload& SbgPayload::zeros(std::size_t n) {
  bytes_.append(n, '\0');
  return *this;
}

std::uint16_t bitwise_sbgecom_crc(const std::string& bytes) {
  std::uint16_t crc = 0;
  for (const char c : bytes) {
    crc ^= static_cast<std::uint8_t>(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408) : static_cast<std::uint16_t>(crc >> 1);
  }
  return crc;
}

std::string sbgecom_frame(std::uint8_t message, const std::string& payload, std::uint8_t message_class) {
  std::string body;
  body += static_cast<char>(message);
  body += static_cast<char>(message_class);
  body += static_cast<char>(payload.size() & 0xFF);
  body += static_cast<char>(payload.size() >> 8);
  body += payload;
  const std::uint16_t crc = bitwise_sbgecom_crc(body);
  return std::string("\xFF\x5A", 2) + body + static_cast<char>(crc & 0xFF) + static_cast<char>(crc >> 8) + '\x33';
}

std::string sbg_imu_data(std::uint32_t us, const double accel[3], const double gyro[3]) {
  SbgPayload p;
  p.u32(us).u16(0);
  for (int i = 0; i < 3; ++i) p.f32(static_cast<float>(accel[i]));
  for (int i = 0; i < 3; ++i) p.f32(static_cast<float>(gyro[i]));
  p.f32(20.0f).zeros(24);  // temperature, delta velocity, delta angle
  return sbgecom_frame(3, p.bytes());
}

std::string sbg_imu_short(std::uint32_t us, const std::int32_t delta_velocity[3], const std::int32_t delta_angle[3]) {
  SbgPayload p;
  p.u32(us).u16(0);
  for (int i = 0; i < 3; ++i) p.i32(delta_velocity[i]);
  for (int i = 0; i < 3; ++i) p.i32(delta_angle[i]);
  p.u16(20 * 256);  // temperature
  return sbgecom_frame(44, p.bytes());
}

std::string sbg_mag(std::uint32_t us, const double mag[3]) {
  SbgPayload p;
  p.u32(us).u16(0);
  for (int i = 0; i < 3; ++i) p.f32(static_cast<float>(mag[i]));
  p.zeros(12);  // accelerations
  return sbgecom_frame(4, p.bytes());
}

std::string sbg_euler(std::uint32_t us, double roll, double pitch, double yaw) {
  SbgPayload p;
  p.u32(us).f32(static_cast<float>(roll)).f32(static_cast<float>(pitch)).f32(static_cast<float>(yaw)).zeros(12).u32(0);
  return sbgecom_frame(6, p.bytes());
}

std::string sbg_quat(std::uint32_t us, double w, double x, double y, double z) {
  SbgPayload p;
  p.u32(us).f32(static_cast<float>(w)).f32(static_cast<float>(x)).f32(static_cast<float>(y)).f32(static_cast<float>(z)).zeros(12).u32(0);
  return sbgecom_frame(7, p.bytes());
}

std::string sbg_nav(std::uint32_t us, const double velocity_ned[3], double lat, double lon, double alt) {
  SbgPayload p;
  p.u32(us);
  for (int i = 0; i < 3; ++i) p.f32(static_cast<float>(velocity_ned[i]));
  p.zeros(12).f64(lat).f64(lon).f64(alt).zeros(16).u32(0);  // accuracies; undulation, position accuracies; status
  return sbgecom_frame(8, p.bytes());
}

std::string sbg_ship_motion(std::uint32_t us, double heave_period, double heave, double heave_accel) {
  SbgPayload p;
  p.u32(us).u16(0).f32(static_cast<float>(heave_period)).f32(0).f32(0).f32(static_cast<float>(heave));
  p.f32(0).f32(0).f32(static_cast<float>(heave_accel)).zeros(12);  // accel x, y, z; velocity x, y, z
  return sbgecom_frame(9, p.bytes());
}

std::string sbg_utc_time(std::uint32_t us, unsigned utc_status, int year, int month, int day, int hour, int minute, int second, std::int32_t nanosecond) {
  SbgPayload p;
  p.u32(us).u16(static_cast<std::uint16_t>(utc_status << 6)).u16(static_cast<std::uint16_t>(year));
  std::string bytes = p.bytes();
  for (int field : {month, day, hour, minute, second}) bytes += static_cast<char>(field);
  SbgPayload rest;
  rest.i32(nanosecond).u32(0);  // GPS time of week
  return sbgecom_frame(2, bytes + rest.bytes());
}

std::string sbg_frames_of(std::uint32_t us, const SbgState& s) {
  return sbg_imu_data(us, s.accel, s.gyro) + sbg_euler(us, s.roll, s.pitch, s.yaw) + sbg_quat(us, s.quat[0], s.quat[1], s.quat[2], s.quat[3]) +
         sbg_nav(us, s.velocity, s.lat, s.lon, s.alt) + sbg_mag(us, s.mag) + sbg_ship_motion(us, s.heave_period, s.heave, s.heave_accel);
}

}  // namespace wavedir::test
