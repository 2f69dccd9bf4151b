#pragma once
// The fused estimate of a stream (predict and eval --causal; docs/metrics.md "Fused estimate"):
// the spectral vessel estimate over trailing windows of the stream's steady rows
// (spectral::TrailingEstimate), and each steady learned estimate fused with the latest unflagged
// window that ends at or before it, by the pairing rule and fuse_window of eval's fused rows
// (experiment/fused_estimate.hpp). A row is used when a steady estimate's window holds it: a
// stretch starts with the rows of its first steady estimate's window and ends at an unsteady
// estimate; rows the stream dropped are left out. So the spectral windows see the steady
// stretches the learned estimates are scored on, as batch eval's see the segmented transects.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "wavedir/experiment/fused_estimate.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/spectral/trailing_estimate.hpp"
#include "wavedir/train/predictor.hpp"

namespace wavedir::experiment {

// The spectral and fused absolute directions of one learned estimate, deg in [0, 360); NaN when
// the fusion is off, the estimate is not steady or no spectral window pairs with it.
struct FusedDirections {
  double spectral_deg = std::numeric_limits<double>::quiet_NaN();
  double fused_deg = std::numeric_limits<double>::quiet_NaN();
};

class FusedStream {
 public:
  // `columns` of the stream; `window_rate_hz`: the learned estimates' rate, whose step with the
  // spectral windows' step bounds a window's age (fused_step_s + 1 / rate, as batch eval);
  // `window_span_s`: the time a learned window spans ((n - 1) / rate), whose rows a steady
  // estimate says were steady.
  // ConfigError naming eval.fuse.window_s when the spectral estimate cannot take it; DataError
  // naming `source` and the column when the stream lacks one the spectral estimate reads.
  // `keep_directions`: keep every unflagged window for directions() (eval --causal); otherwise
  // only the ones a later estimate may still pair with, so that memory stays bounded on board.
  FusedStream(const std::vector<std::string>& columns, const metrics::FuseConfig& config, double window_rate_hz,
              double window_span_s, const std::string& source, bool keep_directions = false);

  // After the learned stream took `row`: whether it dropped the row, and its estimates of that
  // push (in time order; the ensemble's when there are members). Feeds the row to the spectral
  // estimate with the stretch they say and fuses each estimate; fused(i) is estimate i's.
  void push(const double* row, bool dropped, const std::vector<train::Estimate>& estimates);
  const FusedDirections& fused(std::size_t i) const { return fused_[i]; }

  // With keep_directions, the unflagged windows so far (eval --causal pairs them with its samples
  // as batch eval does).
  const std::vector<SpectralDirection>& directions() const { return directions_; }
  long windows() const { return trailing_.windows(); }          // estimated (two segments or more)
  long windows_skipped() const { return trailing_.windows_skipped(); }
  std::int64_t paired() const { return paired_; }               // estimates given a fused direction

 private:
  metrics::FuseConfig config_;
  double max_age_s_ = 0.0, span_s_ = 0.0;
  spectral::TrailingEstimate trailing_;
  long stretch_ = -1;  // the current steady stretch, -1 while the latest estimate is not steady
  long next_stretch_ = 0;
  bool keep_directions_ = false;
  std::vector<SpectralDirection> directions_;
  std::deque<SpectralDirection> recent_;  // the windows an estimate may still pair with
  std::vector<FusedDirections> fused_;
  std::int64_t paired_ = 0;
};

}  // namespace wavedir::experiment
