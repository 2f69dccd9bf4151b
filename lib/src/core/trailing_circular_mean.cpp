#include "wavedir/core/trailing_circular_mean.hpp"

namespace wavedir {

double TrailingCircularMean::add(double t, double dir_deg) {
  const double rad = deg_to_rad(dir_deg);
  samples_.push_back({t, rad});
  mean_.add(rad);
  // The newest sample always stays: the window is never empty.
  while (samples_.size() > 1 && t - samples_.front().t >= window_s_ - kTimeTolerance) {
    mean_.remove(samples_.front().rad);
    samples_.pop_front();
  }
  return mean_.resultant_length() < kMinResultant ? dir_deg : wrap360(rad_to_deg(mean_.mean()));
}

void TrailingCircularMean::restart() {
  samples_.clear();
  mean_ = CircularMean();
}

}  // namespace wavedir
