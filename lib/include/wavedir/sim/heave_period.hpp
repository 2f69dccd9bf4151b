#pragma once
// The heave period as an INS estimates it from its own heave signal (not copied from the
// wave period): the mean interval between up-crossings of zero over a trailing window, with
// a hysteresis band so that sensor noise around zero does not count as crossings.
#include <deque>

namespace wavedir::sim {

class HeavePeriodEstimator {
 public:
  // window_s: trailing window; hysteresis_m: the signal must go below -h and then above +h
  // for an up-crossing; initial_s: reported until two up-crossings lie in the window.
  HeavePeriodEstimator(double window_s, double hysteresis_m, double initial_s);
  // Feeds one sample of heave (any sign convention) and returns the current estimate, s.
  double update(double t, double heave);
  double value() const { return period_; }

 private:
  double window_, hyst_, period_;
  bool armed_ = false;        // went below -h since the last up-crossing
  bool have_prev_ = false;
  double prev_t_ = 0.0, prev_x_ = 0.0;
  std::deque<double> crossings_;  // times of up-crossings within the window
};

}  // namespace wavedir::sim
