#include "wavedir/data/stream_rate.hpp"

#include <cmath>
#include <cstdio>

#include "wavedir/data/robust.hpp"

namespace wavedir::data {

StreamRateCheck::StreamRateCheck(double expected_hz, double tolerance, std::size_t steps)
    : expected_hz_(expected_hz), tolerance_(tolerance), steps_(steps) {
  collected_.reserve(steps_);
}

std::optional<std::string> StreamRateCheck::observe(double dt) {
  if (judged_ || !(dt > 0.0) || !std::isfinite(dt)) return std::nullopt;
  collected_.push_back(dt);
  if (collected_.size() < steps_) return std::nullopt;
  judged_ = true;
  // The median step, as eval's windowing estimates a log's rate: robust to the odd gap.
  const double step = median_inplace(collected_.data(), collected_.size());
  const double rate = 1.0 / step;
  if (std::abs(rate - expected_hz_) <= tolerance_ * expected_hz_) return std::nullopt;
  char text[200];
  std::snprintf(text, sizeof text, "the stream's rate is %.2f Hz (median time step %.4f s of its first %zu steps), the model's is %.2f Hz",
                rate, step, collected_.size(), expected_hz_);
  return std::string(text);
}

}  // namespace wavedir::data
