// The sbgECom binary reader (docs/formats.md, configs/formats/sbgecom-binary.json): its CRC,
// the payload layouts on hand-made frames, the clock's wrap, and damaged input (a CRC error,
// bytes between frames, a truncated frame, a length beyond the file) skipped without losing
// the good frames around it.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "sbgecom_log.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/io/format.hpp"
#include "wavedir/io/log_reader.hpp"
#include "wavedir/io/sbgecom.hpp"

using Catch::Detail::Approx;
using wavedir::ConfigError;
using wavedir::DataError;
using wavedir::test::TempDir;
namespace t = wavedir::test;

namespace {

std::vector<std::vector<double>> read_all(wavedir::io::LogReader& reader) {
  std::vector<std::vector<double>> rows;
  std::vector<double> row;
  while (reader.next(row)) rows.push_back(row);
  return rows;
}

std::string format_file(const TempDir& dir, const std::string& messages) {
  return dir.write("sbg.json", R"({"reader": "sbgecom", "time_base": "primary", "messages": [)" + messages + "]}");
}

std::string imu(std::uint32_t us, double ax) {
  const double accel[3] = {ax, 0.25, -9.75}, gyro[3] = {0.5, -0.125, 0.0625};
  return t::sbg_imu_data(us, accel, gyro);
}

}  // namespace

TEST_CASE("sbgecom_crc is CRC-16 with polynomial 0x8408 reflected, initial value 0", "[io][sbgecom]") {
  const std::string check = "123456789";
  CHECK(wavedir::io::sbgecom_crc(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()) == 0x2189);
  CHECK(t::bitwise_sbgecom_crc(check) == 0x2189);
  // A whole frame: the stored CRC (bytes len+6, len+7, little-endian) is that of message .. payload.
  const std::string frame = t::sbgecom_frame(6, std::string("\x01\x02\x03", 3));
  REQUIRE(frame.size() == 3 + 9);
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(frame.data());
  CHECK(wavedir::io::sbgecom_crc(bytes + 2, 4 + 3) == (bytes[9] | (bytes[10] << 8)));
  CHECK(bytes[11] == 0x33);
}

TEST_CASE("the sbgecom reader decodes the payload layouts onto the primary message's times", "[io][sbgecom]") {
  TempDir dir;
  const double velocity[3] = {1.5, -0.5, 0.25}, mag[3] = {0.5, -0.25, 1.0};
  std::string log;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const std::uint32_t us = 1000000 + 25000 * k;  // 1 s, then every 25 ms
    log += imu(us, 0.5 * k) + t::sbg_euler(us, 0.125, -0.0625, 3.0) + t::sbg_quat(us, 0.5, 0.5, -0.5, 0.5) +
           t::sbg_nav(us, velocity, 48.5, -4.25, 12.5) + t::sbg_mag(us, mag) + t::sbg_ship_motion(us, 8.5, 0.75 + k, -0.5);
  }
  const auto bin = dir.write("log.bin", log);
  const auto reader = wavedir::io::open_log(bin, format_file(dir, R"("IMU_DATA", "EKF_EULER", "EKF_QUAT", "EKF_NAV", "MAG", "SHIP_MOTION")"));
  CHECK(reader->columns() == std::vector<std::string>{"time", "accel_x", "accel_y", "accel_z", "gyro_x", "gyro_y", "gyro_z", "mag_x",
                                                      "mag_y", "mag_z", "north_vel", "east_vel", "down_vel", "alt", "roll", "pitch",
                                                      "yaw", "w_quat", "x_quat", "y_quat", "z_quat", "heave_period", "heave_motion",
                                                      "heave_accel", "lat", "lon"});
  const auto rows = read_all(*reader);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] == std::vector<double>{1.0, 0.0, 0.25, -9.75, 0.5, -0.125, 0.0625, 0.5, -0.25, 1.0, 1.5, -0.5, 0.25, 12.5, 0.125, -0.0625,
                                       static_cast<double>(3.0f), 0.5, 0.5, -0.5, 0.5, 8.5, 0.75, -0.5, 48.5, -4.25});
  CHECK(rows[2][0] == Approx(1.05).margin(1e-12));
  CHECK(rows[2][1] == 1.0);   // accel_x of the third IMU frame
  CHECK(rows[2][22] == 2.75);  // heave (positive down, as wavedir's) of the third SHIP_MOTION frame
}

TEST_CASE("IMU_SHORT: delta velocity / 2^20 m/s^2, delta angle / 2^26 rad/s", "[io][sbgecom]") {
  TempDir dir;
  const std::int32_t dv[3] = {2 * 1048576, -1048576 / 2, -10 * 1048576}, da[3] = {67108864 / 4, 0, -67108864};
  const auto bin = dir.write("short.bin", t::sbg_imu_short(5000, dv, da));
  const auto rows = read_all(*wavedir::io::open_log(bin, format_file(dir, R"("IMU_SHORT")")));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][0] == Approx(0.005).margin(1e-15));
  CHECK(std::vector<double>(rows[0].begin() + 1, rows[0].end()) == std::vector<double>{2.0, -0.5, -10.0, 0.25, 0.0, -1.0});
}

TEST_CASE("the device's u32 microsecond clock is unwrapped", "[io][sbgecom]") {
  TempDir dir;
  const auto bin = dir.write("wrap.bin", imu(4294000000u, 0) + imu(1000000, 1));
  const auto rows = read_all(*wavedir::io::open_log(bin, format_file(dir, R"("IMU_DATA")")));
  REQUIRE(rows.size() == 2);
  CHECK(rows[0][0] == Approx(4294.0).margin(1e-9));
  CHECK(rows[1][0] == Approx(4295.967296).margin(1e-9));  // (1e6 + 2^32) us
}

TEST_CASE("damaged sbgECom input: CRC errors, stray bytes, a truncated frame and a length beyond the file are skipped", "[io][sbgecom]") {
  TempDir dir;
  const auto format = format_file(dir, R"("IMU_DATA")");
  std::string bad_crc = imu(2000, 2);
  bad_crc[10] ^= 0x01;  // one payload bit
  std::string bad_end = imu(3000, 3);
  bad_end.back() = 0x34;
  const std::string stray("\x00\x12\xFF\x00\xFF", 5);
  const std::string truncated = imu(5000, 5).substr(0, 30);
  const std::string short_payload = t::sbgecom_frame(3, std::string(20, '\0'));  // a good CRC, not IMU_DATA's 58 bytes
  const auto bin = dir.write("damaged.bin", imu(1000, 1) + bad_crc + bad_end + stray + short_payload + imu(4000, 4) + truncated);
  const auto rows = read_all(*wavedir::io::open_log(bin, format));
  REQUIRE(rows.size() == 2);
  CHECK(rows[0][1] == 1.0);
  CHECK(rows[1][1] == 4.0);
  // A frame whose length field runs past the end of the file, after a good one.
  std::string long_frame = imu(6000, 6);
  long_frame[4] = '\x00';
  long_frame[5] = '\x0F';  // 3840 bytes
  const auto beyond = dir.write("beyond.bin", imu(1000, 1) + long_frame);
  CHECK(read_all(*wavedir::io::open_log(beyond, format)).size() == 1);
  // A message the log does not hold, a file that is no sbgECom log.
  const auto no_euler = format_file(dir, R"("IMU_DATA", "EKF_EULER")");
  CHECK_THROWS_WITH(wavedir::io::open_log(bin, no_euler),
                    bin + ": no EKF_EULER message in 3 good sbgECom frames (is it an sbgECom log, with that message enabled?)");
  const auto text = dir.write("text.csv", "time,z\n0,1\n");
  CHECK_THROWS_AS(read_all(*wavedir::io::open_log(text, format)), DataError);
}

TEST_CASE("sbgecom format files: unknown messages, duplicates and text settings name the key", "[io][format][sbgecom]") {
  TempDir dir;
  auto error_of = [&](const std::string& text) -> std::string {
    const auto path = dir.write("f.json", text);
    try {
      wavedir::io::load_format(path);
    } catch (const ConfigError& error) {
      return std::string(error.what()).substr(path.size() + 2);
    }
    return "";
  };
  CHECK(error_of(R"({"reader": "sbgecom", "messages": ["IMU_DATA", "EKF_EULR"]})") ==
        "/messages/1: 'EKF_EULR' is not an sbgECom message this reader decodes (IMU_DATA, IMU_SHORT, MAG, EKF_EULER, EKF_QUAT, EKF_NAV, "
        "SHIP_MOTION) (did you mean 'EKF_EULER'?)");
  CHECK(error_of(R"({"reader": "sbgecom", "messages": ["IMU_DATA", "IMU_SHORT"]})") ==
        "/messages/1: 'accel_x' is produced twice (by IMU_SHORT and an earlier message)");
  CHECK(error_of(R"({"reader": "sbgecom", "messages": []})") ==
        "/messages: expected a non-empty array of sbgECom message names (the first one is the primary source)");
  CHECK(error_of(R"({"reader": "sbgecom", "messages": ["IMU_DATA"], "angle_unit": "deg"})") ==
        "/angle_unit: not with \"reader\": \"sbgecom\" (the binary log is NED, SI units, radians)");
  CHECK(error_of(R"({"reader": "sbgcom", "messages": ["IMU_DATA"]})") == "/reader: 'sbgcom' is not one of \"text\", \"sbgecom\" (did you mean 'sbgecom'?)");
  CHECK(error_of(R"({"messages": ["IMU_DATA"], "sources": [{"file": "a", "columns": [{"source": "x", "canonical": "accel_x"}]}]})") ==
        "/messages: only with a binary \"reader\" (\"sbgecom\")");
  const auto shipped = wavedir::io::load_format(std::string(WAVEDIR_SOURCE_DIR) + "/configs/formats/sbgecom-binary.json");
  CHECK(shipped.reader == wavedir::io::BinaryReader::SbgEcom);
  CHECK(shipped.messages == std::vector<std::string>{"IMU_DATA", "EKF_EULER", "EKF_QUAT", "EKF_NAV", "MAG", "SHIP_MOTION"});
}

TEST_CASE("utc_time: the device clock becomes UTC by the first valid UTC_TIME message", "[io][sbgecom]") {
  TempDir dir;
  // An invalid UTC (status 0) first, then 2023-01-05T12:00:00.5Z at the device's 1.025 s: the
  // offset is 1672920000.5 - 1.025 s. The clock wraps once before the valid message.
  const std::string log = imu(4294000000u, 0) + t::sbg_utc_time(4294000000u, 0, 1980, 1, 6, 0, 0, 0, 0) + imu(1000000, 1) +
                          t::sbg_utc_time(1025000, 2, 2023, 1, 5, 12, 0, 0, 500000000) + imu(1025000, 2);
  const auto bin = dir.write("utc.bin", log);
  const auto format = dir.write("utc.json", R"({"reader": "sbgecom", "utc_time": true, "messages": ["IMU_DATA"]})");
  const auto rows = read_all(*wavedir::io::open_log(bin, format));
  REQUIRE(rows.size() == 3);
  const double offset = 1672920000.5 - (1025000.0 + 4294967296.0) * 1e-6;
  CHECK(rows[0][0] == Approx(4294.0 + offset).margin(1e-6));
  CHECK(rows[1][0] == Approx(1672920000.5 - 0.025).margin(1e-6));
  CHECK(rows[2][0] == Approx(1672920000.5).margin(1e-6));
  // Without a valid UTC_TIME the log is refused, naming the file; utc_time is a binary key.
  const auto no_utc = dir.write("no_utc.bin", imu(1000, 0) + t::sbg_utc_time(2000, 1, 2023, 1, 5, 12, 0, 0, 0));
  CHECK_THROWS_WITH(wavedir::io::open_log(no_utc, format),
                    no_utc + ": no UTC_TIME message with a valid UTC (status 2) in 2 good sbgECom frames: \"utc_time\" needs one (or set it "
                             "false to keep the device's clock)");
  const auto text = dir.write("t.json", R"({"utc_time": true, "sources": [{"file": "a", "columns": [{"source": "x", "canonical": "accel_x"}]}]})");
  CHECK_THROWS_WITH(wavedir::io::load_format(text), text + ": /utc_time: only with a binary \"reader\" (\"sbgecom\")");
}
