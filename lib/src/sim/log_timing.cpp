#include "wavedir/sim/log_timing.hpp"

#include <algorithm>

namespace wavedir::sim {
namespace {
constexpr std::size_t kStride = 4096;  // rows between stored generator states
}  // namespace

LogTiming::LogTiming(Rng rng, std::size_t rows, double rate_hz, double drop_probability, double jitter_s)
    : rows_(rows), dt_(1.0 / rate_hz), drop_probability_(drop_probability), jitter_s_(jitter_s), cursor_(rng) {
  for (std::size_t k = 0; k < rows; ++k) {
    if (k % kStride == 0) states_.push_back(rng);
    if (draw(k, rng).dropped) dropped_.push_back(k);
  }
}

// The draws of one row, in the order the logger makes them: the loss, then the jitter (drawn
// for the first row too, whose time stays 0).
LogTiming::Row LogTiming::draw(std::size_t k, Rng& rng) const {
  Row row;
  row.dropped = rng.uniform() < drop_probability_ && k > 0 && k + 1 < rows_;
  const double jitter = k > 0 ? std::clamp(jitter_s_ * rng.normal(), -0.2 * dt_, 0.2 * dt_) : 0.0 * rng.normal();
  const double nominal = static_cast<double>(k) * dt_;
  row.time = row.dropped ? nominal : nominal + jitter;
  return row;
}

LogTiming::Row LogTiming::row(std::size_t k) const {
  if (k < next_ || k - next_ >= kStride) {  // else draw forward from the cursor
    cursor_ = states_[k / kStride];
    next_ = k - k % kStride;
  }
  for (; next_ < k; ++next_) draw(next_, cursor_);
  next_ = k + 1;
  return draw(k, cursor_);
}

std::size_t LogTiming::k_of_kept(std::size_t r) const {
  // The kept row r is k = r + (lost rows before it): the smallest k with k - lost(<= k) == r
  // that is not itself lost.
  std::size_t k = r;
  for (std::size_t lost = 0;;) {
    const auto upto = static_cast<std::size_t>(std::upper_bound(dropped_.begin(), dropped_.end(), k) - dropped_.begin());
    if (upto == lost) return k;
    k += upto - lost;
    lost = upto;
  }
}

}  // namespace wavedir::sim
