#pragma once
// sbgECom binary frames for the tests of the sbgecom reader (docs/formats.md): payloads in the
// protocol's little-endian layouts and frames with their CRC, computed here bit by bit (an
// oracle independent of the library's table-driven CRC).
#include <cstdint>
#include <string>
#include <vector>

namespace wavedir::test {

// Little-endian fields appended in order.
class SbgPayload {
 public:
  SbgPayload& u16(std::uint16_t v);
  SbgPayload& u32(std::uint32_t v);
  SbgPayload& i32(std::int32_t v);
  SbgPayload& f32(float v);
  SbgPayload& f64(double v);
  SbgPayload& zeros(std::size_t n);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// CRC-16, polynomial 0x8408 (reflected), initial value 0, one bit at a time.
std::uint16_t bitwise_sbgecom_crc(const std::string& bytes);

// 0xFF 0x5A | message | class | length u16 | payload | CRC u16 | 0x33.
std::string sbgecom_frame(std::uint8_t message, const std::string& payload, std::uint8_t message_class = 0);

// The payloads of the class-0 logs, timestamp first (us); fields not given are 0.
std::string sbg_imu_data(std::uint32_t us, const double accel[3], const double gyro[3]);
std::string sbg_imu_short(std::uint32_t us, const std::int32_t delta_velocity[3], const std::int32_t delta_angle[3]);
std::string sbg_mag(std::uint32_t us, const double mag[3]);
std::string sbg_euler(std::uint32_t us, double roll, double pitch, double yaw);
std::string sbg_quat(std::uint32_t us, double w, double x, double y, double z);
std::string sbg_nav(std::uint32_t us, const double velocity_ned[3], double lat, double lon, double alt);
std::string sbg_ship_motion(std::uint32_t us, double heave_period, double heave, double heave_accel);
// UTC_TIME: `utc_status` goes into bits 6..9 of the clock status (2: valid).
std::string sbg_utc_time(std::uint32_t us, unsigned utc_status, int year, int month, int day, int hour, int minute, int second, std::int32_t nanosecond);

// One time step of an INS at `us`: the six messages of configs/formats/sbgecom-binary.json.
struct SbgState {
  double accel[3], gyro[3], mag[3], roll, pitch, yaw, quat[4], velocity[3], lat, lon, alt, heave_period, heave, heave_accel;
};
std::string sbg_frames_of(std::uint32_t us, const SbgState& state);

}  // namespace wavedir::test
