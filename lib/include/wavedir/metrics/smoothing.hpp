#pragma once
// Trailing circular moving average of the absolute estimate, within runs (docs/metrics.md):
// samples are ordered by (trajectory, transect, time); a run ends at a trajectory or transect
// change or at a time step larger than max_gap_s. The smoothed value at time t is the circular
// mean of the estimates of its run with time in (t - window_s, t].
#include <cstddef>
#include <optional>
#include <vector>

#include "wavedir/metrics/samples.hpp"

namespace wavedir::metrics {

struct Smoothed {
  std::vector<double> dir_deg;   // per sample, input order, [0, 360)
  double max_gap_s = 0.0;        // the gap threshold used (+inf when no step exists)
  std::size_t runs = 0;          // number of runs the average restarted in
};

// 1.5 x the median positive time step between consecutive samples of the same trajectory and
// transect (in time order); +inf when there is no such step.
double inferred_max_gap_s(const EvalSamples& samples);

// Smooths `dir_deg` (one absolute direction per sample, input order) over `window_s` > 0
// seconds. `max_gap_s` none: inferred_max_gap_s(samples).
Smoothed smooth_directions(const EvalSamples& samples, const std::vector<double>& dir_deg, double window_s,
                           std::optional<double> max_gap_s);

}  // namespace wavedir::metrics
