#pragma once
// A small synthetic window task for the trainer tests: every step carries the target angle's
// cosine and sine plus noise, and a distractor feature; y = (cos a, sin a).
#include <cmath>

#include "wavedir/core/rng.hpp"
#include "wavedir/data/window_set.hpp"

namespace synthetic {

inline wavedir::data::WindowSet angle_windows(std::int64_t count, std::int64_t steps, std::uint64_t seed,
                                              bool random_targets = false) {
  wavedir::data::WindowSet s;
  s.count = count;
  s.steps = steps;
  s.features = 3;
  s.n = int(steps + 1);
  s.rate_hz = 10.0;
  s.feature_names = {"c", "s", "noise"};
  wavedir::Rng rng(seed);
  for (std::int64_t i = 0; i < count; ++i) {
    const double a = rng.uniform(-3.14159, 3.14159);
    for (std::int64_t t = 0; t < steps; ++t) {
      s.X.push_back(float(std::cos(a) + 0.1 * rng.normal()));
      s.X.push_back(float(std::sin(a) + 0.1 * rng.normal()));
      s.X.push_back(float(rng.normal()));
    }
    const double b = random_targets ? rng.uniform(-3.14159, 3.14159) : a;
    s.y.push_back(float(std::cos(b)));
    s.y.push_back(float(std::sin(b)));
    s.time.push_back(double(i));
    s.yaw.push_back(0.0);
    s.transect.push_back(0);
    s.trajectory.push_back(0);
  }
  return s;
}

}  // namespace synthetic
