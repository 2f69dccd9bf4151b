#pragma once
// Robust statistics for the spike test: median, median absolute deviation, Hampel's rule.
#include <cstddef>

namespace wavedir::data {

// Median of values[0..count) (reorders the buffer). count > 0.
double median_inplace(double* values, std::size_t count);

// Hampel's rule: x is a spike when |x - median| > threshold * max(1.4826 * MAD, min_scale),
// median and MAD over `neighbourhood` (which includes x itself). `scratch` holds >= count doubles.
bool is_spike(double x, const double* neighbourhood, std::size_t count, double threshold, double min_scale,
              double* scratch);

}  // namespace wavedir::data
