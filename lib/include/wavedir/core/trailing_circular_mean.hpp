#pragma once
// The trailing circular moving average of a direction over a time window (docs/metrics.md):
// the one rule of metrics' smoothing (batch) and of the streaming Predictor's, so both give
// the same value from the same samples.
#include "wavedir/core/angles.hpp"
#include "wavedir/core/fifo.hpp"

namespace wavedir {

// The paper's smoothing window, s ("about 16 s"): the default of eval.smooth_s and of a
// Predictor built in code.
constexpr double kPaperSmoothS = 16.0;

class TrailingCircularMean {
 public:
  // `window_s` > 0: the samples with time in (t - window_s, t] are averaged.
  explicit TrailingCircularMean(double window_s) : window_s_(window_s) {}

  // Adds the direction `dir_deg` at time `t` (not earlier than the previous sample's) and
  // returns the circular mean of the window's samples, [0, 360) degrees; when they cancel out
  // (resultant below kMinResultant) the sample's own direction. Allocates only while the
  // window holds more samples than ever before.
  double add(double t, double dir_deg);
  // Forgets every sample (a new run); keeps the storage.
  void restart();

  // A sample exactly window_s old leaves the window even when the times carry rounding error
  // (a microsecond is far below any sample interval).
  static constexpr double kTimeTolerance = 1e-6;
  // Below this mean resultant length the circular mean is numerically meaningless.
  static constexpr double kMinResultant = 1e-9;

 private:
  struct Sample {
    double t, rad;
  };
  double window_s_;
  Fifo<Sample> samples_;
  CircularMean mean_;
};

}  // namespace wavedir
