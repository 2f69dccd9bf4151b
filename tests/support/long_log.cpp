#include "long_log.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace wavedir::test {

std::int64_t write_long_log(const std::string& path, std::int64_t rows, Motion motion) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw std::runtime_error("cannot create " + path);
  std::string text = "time,roll,pitch,yaw,north_vel,east_vel,accel_z\n";
  const double speed = motion == Motion::Moving ? 1.0 : 0.05, yaw = 0.5;
  const double vn = speed * std::cos(yaw), ve = speed * std::sin(yaw);
  std::int64_t bytes = 0;
  auto number = [&text](double v) {
    char cell[32];
    text.append(cell, std::to_chars(cell, cell + sizeof cell, v).ptr);
  };
  for (std::int64_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) / 10.0, phase = 2.0 * M_PI * t / 6.0;
    number(t);
    text += ',';
    number(std::round(0.02 * std::sin(phase) * 1e4) / 1e4);
    text += ',';
    number(std::round(0.03 * std::cos(phase) * 1e4) / 1e4);
    text += ',';
    number(yaw);
    text += ',';
    number(std::round(vn * 1e4) / 1e4);
    text += ',';
    number(std::round(ve * 1e4) / 1e4);
    text += ',';
    number(std::round((-9.81 + 0.1 * std::sin(phase)) * 1e3) / 1e3);
    text += '\n';
    if (text.size() >= (1 << 20) || i + 1 == rows) {
      if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size()) throw std::runtime_error("cannot write " + path);
      bytes += static_cast<std::int64_t>(text.size());
      text.clear();
    }
  }
  if (rows == 0) {
    std::fwrite(text.data(), 1, text.size(), file.get());
    bytes += static_cast<std::int64_t>(text.size());
  }
  return bytes;
}

}  // namespace wavedir::test
