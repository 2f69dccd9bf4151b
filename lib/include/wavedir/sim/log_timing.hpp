#pragma once
// The logger's side of a trajectory: which rows it loses (sensors.drop_probability) and each
// row's timestamp jitter (sensors.time_jitter_s). They come from a random stream of their own,
// so they are known before the motion is simulated: the faults can be placed first and the
// rows then written as they are made, without holding the trajectory (docs/design.md §6).
// Memory: a generator state per 4,096 rows and one index per lost row.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "wavedir/core/rng.hpp"

namespace wavedir::sim {

class LogTiming {
 public:
  // `rng`: the logging stream; rows: the rows the vehicle produces (k = 0 .. rows - 1) at
  // rate_hz. The first and the last row are never lost (a loss there would leave no gap).
  LogTiming(Rng rng, std::size_t rows, double rate_hz, double drop_probability, double jitter_s);

  struct Row {
    bool dropped = false;
    double time = 0.0;  // nominal time k / rate plus the jitter (the nominal time when dropped)
  };
  // Row k. Reading rows in order costs a few draws each; any other access replays from the
  // nearest stored state (at most 4,095 rows).
  Row row(std::size_t k) const;

  std::size_t rows() const { return rows_; }
  std::size_t kept() const { return rows_ - dropped_.size(); }
  const std::vector<std::size_t>& dropped() const { return dropped_; }  // lost rows, ascending
  // k of the logged row `r` (0-based among the rows kept), and its time.
  std::size_t k_of_kept(std::size_t r) const;
  double kept_time(std::size_t r) const { return row(k_of_kept(r)).time; }

 private:
  Row draw(std::size_t k, Rng& rng) const;
  std::size_t rows_;
  double dt_, drop_probability_, jitter_s_;
  std::vector<Rng> states_;  // the stream before row 4096 i
  std::vector<std::size_t> dropped_;
  // The sequential cursor: the stream before row next_.
  mutable Rng cursor_;
  mutable std::size_t next_ = 0;
};

}  // namespace wavedir::sim
