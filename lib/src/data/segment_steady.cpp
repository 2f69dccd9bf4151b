#include "wavedir/data/segment_steady.hpp"

#include <cmath>

#include "wavedir/core/angles.hpp"

namespace wavedir::data {

SteadyTest::SteadyTest(const SegmentConfig& config, int n)
    : config_(config),
      n_(n),
      cos_tol_(std::cos(deg_to_rad(config.heading_tolerance_deg))),
      cos_yaw_(static_cast<std::size_t>(n)),
      sin_yaw_(static_cast<std::size_t>(n)),
      fast_(static_cast<std::size_t>(n)) {}

void SteadyTest::add(double t, double yaw, double speed) {
  speeds_.push_back({t, speed});
  speed_sum_ += speed;
  while (speeds_.front().t <= t - config_.speed_window_s) {
    speed_sum_ -= speeds_.front().v;
    speeds_.pop_front();
  }
  const std::size_t s = slot(count_);
  fast_[s] = speed_sum_ / static_cast<double>(speeds_.size()) > config_.speed_mps;
  cos_yaw_[s] = std::cos(yaw);
  sin_yaw_[s] = std::sin(yaw);
  ++count_;
}

bool SteadyTest::steady() const {
  if (count_ < n_) return false;
  const std::int64_t first = count_ - n_;
  double c = 0.0, sn = 0.0;
  bool fast = true;
  for (std::int64_t i = first; i < count_; ++i) {
    c += cos_yaw_[slot(i)];
    sn += sin_yaw_[slot(i)];
    fast = fast && fast_[slot(i)];
  }
  const double R = std::hypot(c, sn);
  if (!fast || !(R > 0.0)) return false;
  // Against the unit mean vector, with no trigonometry per row.
  const double mc = c / R, ms = sn / R;
  for (std::int64_t i = first; i < count_; ++i)
    if (cos_yaw_[slot(i)] * mc + sin_yaw_[slot(i)] * ms < cos_tol_) return false;
  return true;
}

void SteadyTest::restart() {
  count_ = 0;
  speeds_.clear();
  speed_sum_ = 0.0;
}

}  // namespace wavedir::data
