#include "wavedir/metrics/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "wavedir/core/error.hpp"
#include "wavedir/core/trailing_circular_mean.hpp"
#include "wavedir/metrics/metrics.hpp"

namespace wavedir::metrics {
namespace {

bool same_group(const EvalSamples& s, std::size_t a, std::size_t b) {
  return s.trajectory_of(a) == s.trajectory_of(b) && s.transect_of(a) == s.transect_of(b);
}

// Indices ordered by (trajectory, transect, time): window files may hold shuffled windows.
std::vector<std::size_t> time_order(const EvalSamples& s) {
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (s.trajectory_of(a) != s.trajectory_of(b)) return s.trajectory_of(a) < s.trajectory_of(b);
    if (s.transect_of(a) != s.transect_of(b)) return s.transect_of(a) < s.transect_of(b);
    return s.time[a] < s.time[b];
  });
  return order;
}

}  // namespace

double inferred_max_gap_s(const EvalSamples& s) {
  const auto order = time_order(s);
  std::vector<double> steps;
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (!same_group(s, order[k - 1], order[k])) continue;
    const double dt = s.time[order[k]] - s.time[order[k - 1]];
    if (dt > 0.0) steps.push_back(dt);
  }
  if (steps.empty()) return std::numeric_limits<double>::infinity();
  return 1.5 * median(std::move(steps));
}

Smoothed smooth_directions(const EvalSamples& s, const std::vector<double>& dir_deg, double window_s,
                           std::optional<double> max_gap_s) {
  if (dir_deg.size() != s.size()) throw DataError("smoothing: one direction per sample expected");
  if (!(window_s > 0.0)) throw ConfigError("smoothing: the window must be longer than 0 s");
  Smoothed out;
  out.max_gap_s = max_gap_s ? *max_gap_s : inferred_max_gap_s(s);
  out.dir_deg.assign(s.size(), 0.0);

  const auto order = time_order(s);
  TrailingCircularMean window(window_s);  // the trailing rule, shared with the streaming Predictor
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    const bool restart = k == 0 || !same_group(s, order[k - 1], i) || s.time[i] - s.time[order[k - 1]] > out.max_gap_s;
    if (restart) {
      window.restart();
      ++out.runs;
    }
    out.dir_deg[i] = window.add(s.time[i], dir_deg[i]);
  }
  return out;
}

}  // namespace wavedir::metrics
