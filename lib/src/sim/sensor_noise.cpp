#include "wavedir/sim/sensor_noise.hpp"

#include <cmath>

#include "wavedir/core/angles.hpp"

namespace wavedir::sim {

GaussMarkov::GaussMarkov(double sigma, double tau, Rng& rng) : sigma_(sigma), tau_(tau), x_(sigma * rng.normal()) {}

double GaussMarkov::step(double dt, Rng& rng) {
  const double phi = std::exp(-dt / tau_);
  x_ = phi * x_ + sigma_ * std::sqrt(1.0 - phi * phi) * rng.normal();
  return x_;
}

SensorNoise::SensorNoise(const SensorNoiseParams& p, Rng rng) : p_(p), rng_(rng) {
  const ChannelNoise* groups[] = {&p.accel, &p.accel, &p.accel, &p.gyro, &p.gyro, &p.gyro, &p.mag,
                                  &p.mag,   &p.mag,   &p.vel,   &p.vel,  &p.vel,  &p.alt,  &p.angle,
                                  &p.angle, &p.angle, &p.heave, &p.heave_accel};
  static_assert(sizeof(groups) / sizeof(groups[0]) == kChannels);
  for (int i = 0; i < kChannels; ++i) spec_[i] = *groups[i];
  for (int i = 0; i < kChannels; ++i) bias_[i] = GaussMarkov(spec_[i].bias, p.bias_time_constant_s, rng_);
}

ImuSample SensorNoise::apply(const ImuSample& ideal, double dt) {
  double e[kChannels];
  for (int i = 0; i < kChannels; ++i) e[i] = bias_[i].step(dt, rng_) + spec_[i].white * rng_.normal();
  ImuSample m = ideal;
  for (int j = 0; j < 3; ++j) {
    m.accel[j] += e[j];
    m.gyro[j] += e[3 + j];
    m.mag[j] += e[6 + j];
    m.vel[j] += e[9 + j];
  }
  m.alt += e[12];
  m.roll += e[13];
  m.pitch += e[14];
  m.yaw = wrap_pi(m.yaw + e[15]);
  const Eigen::Quaterniond q = quaternion_from_euler(m.roll, m.pitch, m.yaw);
  m.quat = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  m.heave += e[16];
  m.heave_accel += e[17];
  return m;
}

}  // namespace wavedir::sim
