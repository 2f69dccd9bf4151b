#include "wavedir/sim/heave_period.hpp"

namespace wavedir::sim {

HeavePeriodEstimator::HeavePeriodEstimator(double window_s, double hysteresis_m, double initial_s)
    : window_(window_s), hyst_(hysteresis_m), period_(initial_s) {}

double HeavePeriodEstimator::update(double t, double x) {
  if (x < -hyst_) armed_ = true;
  if (armed_ && have_prev_ && x > hyst_) {
    // Crossing time interpolated where the signal passed +h (the same offset on every
    // crossing, so the intervals are unbiased).
    const double tc = prev_x_ < hyst_ ? prev_t_ + (t - prev_t_) * (hyst_ - prev_x_) / (x - prev_x_) : t;
    crossings_.push_back(tc);
    armed_ = false;
  }
  while (!crossings_.empty() && crossings_.front() < t - window_) crossings_.pop_front();
  if (crossings_.size() >= 2) period_ = (crossings_.back() - crossings_.front()) / (crossings_.size() - 1);
  prev_t_ = t;
  prev_x_ = x;
  have_prev_ = true;
  return period_;
}

}  // namespace wavedir::sim
