#include "wavedir/core/angles.hpp"

#include <limits>

namespace wavedir {

double wrap_pi(double rad) {
  double r = std::fmod(rad + kPi, 2.0 * kPi);
  if (r < 0) r += 2.0 * kPi;
  // r in [0, 2pi) -> r - pi in [-pi, pi); move -pi to +pi.
  r -= kPi;
  return r <= -kPi ? kPi : r;
}

double wrap360(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  return r >= 360.0 ? 0.0 : r;
}

double CircularMean::resultant_length() const {
  if (w_ <= 0.0) return 0.0;
  const double r = std::hypot(c_, s_) / w_;
  return r > 1.0 ? 1.0 : r;
}

double CircularMean::std_dev() const {
  const double r = resultant_length();
  if (r <= 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(-2.0 * std::log(r));
}

}  // namespace wavedir
