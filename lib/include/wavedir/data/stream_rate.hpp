#pragma once
// The rate of a log read row by row, checked against the rate a model was trained at
// (docs/predict.md): a stream at another rate gives windows of another length in seconds, so a
// model's answer on it means nothing. eval refuses such a log from its median step; a stream
// is judged the same way once its first steps are in.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace wavedir::data {

// How far a log's rate may be from a model's, relative: eval (a whole log's median step) and
// predict (the stream's first steps) judge by this one figure.
inline constexpr double kRateTolerance = 0.02;

class StreamRateCheck {
 public:
  // `expected_hz` > 0; a measured rate more than `tolerance` (relative) away is wrong.
  // `steps` time steps are collected before the one judgement.
  explicit StreamRateCheck(double expected_hz, double tolerance = kRateTolerance, std::size_t steps = 64);

  // One more time step between rows that advance (dt > 0, finite). Returns the message, once,
  // when the steps collected so far say the rate is wrong: "the stream's rate is 10.00 Hz
  // (median time step 0.1000 s of its first 64 steps), the model's is 40.00 Hz". Steps after
  // the judgement are ignored.
  std::optional<std::string> observe(double dt);
  bool judged() const { return judged_; }

 private:
  double expected_hz_, tolerance_;
  std::size_t steps_;
  std::vector<double> collected_;
  bool judged_ = false;
};

}  // namespace wavedir::data
