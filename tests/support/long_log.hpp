#pragma once
// A canonical log of any length, written row by row (never held in memory) for the tests of
// interrupts and of memory that does not grow with the log: 10 Hz, columns time, roll, pitch,
// yaw, north_vel, east_vel, accel_z; a gentle roll and pitch, a steady heading.
#include <cstdint>
#include <string>

namespace wavedir::test {

enum class Motion {
  Moving,  // 1 m/s: clean keeps every row, segment finds one transect
  Slow,    // 0.05 m/s: clean finds one slow run as long as the log
};

// Returns the file's size in bytes.
std::int64_t write_long_log(const std::string& path, std::int64_t rows, Motion motion);

}  // namespace wavedir::test
