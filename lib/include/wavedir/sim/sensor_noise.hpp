#pragma once
// Sensor errors: white noise plus a slowly drifting bias per channel. The bias is a
// first-order Gauss-Markov process b' = -b / tau + w, so it wanders on the scale of tau and
// stays bounded with the stated standard deviation (a random walk would grow without bound).
#include "wavedir/core/rng.hpp"
#include "wavedir/sim/imu.hpp"

namespace wavedir::sim {

struct ChannelNoise {
  double white = 0.0;  // standard deviation of the white noise, channel units
  double bias = 0.0;   // steady-state standard deviation of the bias, channel units
};

struct SensorNoiseParams {
  ChannelNoise accel{0.02, 0.01};     // m/s^2
  ChannelNoise gyro{0.002, 0.0005};   // rad/s
  ChannelNoise mag{0.005, 0.002};     // field units
  ChannelNoise vel{0.01, 0.005};      // m/s
  ChannelNoise alt{0.02, 0.05};       // m
  ChannelNoise angle{0.001, 0.002};   // rad, roll / pitch / yaw (the quaternion follows)
  ChannelNoise heave{0.005, 0.002};   // m
  ChannelNoise heave_accel{0.02, 0.01};  // m/s^2
  double bias_time_constant_s = 300.0;
};

class GaussMarkov {
 public:
  GaussMarkov() = default;
  GaussMarkov(double sigma, double tau, Rng& rng);  // starts at a draw from its steady state
  double step(double dt, Rng& rng);  // exact discretization; returns the new value
  double value() const { return x_; }

 private:
  double sigma_ = 0.0, tau_ = 1.0, x_ = 0.0;
};

// Applies the noise model sample by sample; Euler angles get the angle noise and the
// quaternion is recomputed from them, so the two stay one attitude.
class SensorNoise {
 public:
  SensorNoise(const SensorNoiseParams& p, Rng rng);
  ImuSample apply(const ImuSample& ideal, double dt);

 private:
  static constexpr int kChannels = 18;  // 3 accel, 3 gyro, 3 mag, 3 vel, alt, 3 angles, heave, heave accel
  SensorNoiseParams p_;
  Rng rng_;
  ChannelNoise spec_[kChannels];
  GaussMarkov bias_[kChannels];
};

}  // namespace wavedir::sim
