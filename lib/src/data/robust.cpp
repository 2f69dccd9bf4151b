#include "wavedir/data/robust.hpp"

#include <algorithm>
#include <cmath>

namespace wavedir::data {

double median_inplace(double* values, std::size_t count) {
  const std::size_t mid = count / 2;
  std::nth_element(values, values + mid, values + count);
  const double upper = values[mid];
  if (count % 2 == 1) return upper;
  const double lower = *std::max_element(values, values + mid);
  return 0.5 * (lower + upper);
}

bool is_spike(double x, const double* neighbourhood, std::size_t count, double threshold, double min_scale,
              double* scratch) {
  std::copy(neighbourhood, neighbourhood + count, scratch);
  const double med = median_inplace(scratch, count);
  for (std::size_t i = 0; i < count; ++i) scratch[i] = std::abs(neighbourhood[i] - med);
  const double mad = median_inplace(scratch, count);
  // 1.4826 MAD estimates the standard deviation of Gaussian noise.
  const double scale = std::max(1.4826 * mad, min_scale);
  return std::abs(x - med) > threshold * scale;
}

}  // namespace wavedir::data
