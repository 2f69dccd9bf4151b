#pragma once
// Builders for hand-written evaluation samples, in degrees as the tests' comments are.
#include <cmath>
#include <cstdint>
#include <vector>

#include "wavedir/core/angles.hpp"
#include "wavedir/metrics/samples.hpp"

namespace wavedir::test {

// Appends one sample: predicted and true relative directions (deg), yaw (deg), time (s).
inline void add_sample(metrics::EvalSamples& s, double rel_pred_deg, double rel_true_deg, double yaw_deg = 0.0,
                       double time = -1.0, std::int32_t transect = 0, std::int32_t trajectory = 0) {
  s.cos_pred.push_back(std::cos(deg_to_rad(rel_pred_deg)));
  s.sin_pred.push_back(std::sin(deg_to_rad(rel_pred_deg)));
  s.cos_true.push_back(std::cos(deg_to_rad(rel_true_deg)));
  s.sin_true.push_back(std::sin(deg_to_rad(rel_true_deg)));
  s.yaw.push_back(deg_to_rad(yaw_deg));
  s.time.push_back(time >= 0.0 ? time : static_cast<double>(s.time.size()));
  s.transect.push_back(transect);
  s.trajectory.push_back(trajectory);
}

// A sample whose absolute estimate is `wave_dir_deg` at yaw 0: rel = wrap(yaw - dir) = -dir.
inline void add_estimate(metrics::EvalSamples& s, double wave_dir_deg, double time, std::int32_t transect = 0,
                         std::int32_t trajectory = 0) {
  add_sample(s, -wave_dir_deg, 0.0, 0.0, time, transect, trajectory);
}

// Signed circular difference a - b in degrees, in (-180, 180]: compares directions near north.
inline double circ_diff_deg(double a, double b) { return rad_to_deg(wrap_pi(deg_to_rad(a - b))); }

}  // namespace wavedir::test
