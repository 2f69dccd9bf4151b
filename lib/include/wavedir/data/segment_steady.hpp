#pragma once
// segment's notion of a transect judged over the last n rows of a stream (docs/predict.md):
// every row moving (its trailing segment.speed_window_s average speed above
// segment.speed_mps) and every yaw within segment.heading_tolerance_deg of the rows' circular
// mean. The streaming Predictor calls an estimate steady when its window passes: the transects
// the model was trained on.
#include <cstdint>
#include <vector>

#include "wavedir/core/fifo.hpp"
#include "wavedir/data/segment.hpp"

namespace wavedir::data {

class SteadyTest {
 public:
  // `n` >= 1 rows are judged together.
  SteadyTest(const SegmentConfig& config, int n);
  // The next row of the run (time s, yaw rad, horizontal speed m/s). No allocation once the
  // speed window is warm.
  void add(double t, double yaw, double speed);
  // Whether the last n rows added since restart() are steady; false with fewer than n.
  bool steady() const;
  // A new run: the rows so far and the speed average are forgotten.
  void restart();

 private:
  std::size_t slot(std::int64_t i) const { return static_cast<std::size_t>(i % n_); }
  SegmentConfig config_;
  std::int64_t n_;
  double cos_tol_;  // |wrap(yaw - mean)| <= tol  <=>  cos(yaw - mean) >= cos(tol)
  std::int64_t count_ = 0;  // rows since restart()
  std::vector<double> cos_yaw_, sin_yaw_;  // [n] ring, once per row for the n windows it is in
  std::vector<char> fast_;
  struct Speed {
    double t, v;
  };
  Fifo<Speed> speeds_;
  double speed_sum_ = 0.0;
};

}  // namespace wavedir::data
