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

SortedWindow::SortedWindow(std::size_t capacity)
    : order_(std::max<std::size_t>(capacity, 1)), sorted_(order_.size()), distances_(order_.size()) {}

// Windows are a few dozen values: shifting in a plain loop beats a memmove call.
void SortedWindow::insert_sorted(double value) {
  double* const v = sorted_.data();
  std::size_t i = size_;
  for (; i > 0 && v[i - 1] > value; --i) v[i] = v[i - 1];  // after any equal values
  v[i] = value;
}

void SortedWindow::erase_sorted(double value) {
  // The first value equal to it (0.0 and -0.0 are equal: which of them goes does not change the
  // median's magnitude, the distances or the MAD).
  double* const v = sorted_.data();
  std::size_t i = static_cast<std::size_t>(std::lower_bound(v, v + size_, value) - v);
  for (; i + 1 < size_; ++i) v[i] = v[i + 1];
}

std::size_t SortedWindow::slot(std::size_t i) const {
  const std::size_t at = front_ + i;
  return at < order_.size() ? at : at - order_.size();
}

void SortedWindow::push_back(double value) {
  order_[slot(size_)] = value;
  insert_sorted(value);
  ++size_;
}

void SortedWindow::pop_front() {
  erase_sorted(order_[front_]);
  front_ = slot(1);
  --size_;
}

void SortedWindow::pop_back() {
  erase_sorted(order_[slot(size_ - 1)]);
  --size_;
}

void SortedWindow::slide(double value) {
  double* const v = sorted_.data();
  const double leaving = order_[front_];
  front_ = slot(1);
  order_[slot(size_ - 1)] = value;
  // The leaving value's place is the first equal one (erase_sorted's), i; without it, the
  // entering value goes after the values not greater than it (insert_sorted's place), j. Both
  // are counts, which vectorize and do not branch on the data as a search does; the values
  // between the two places move by one.
  std::size_t i = 0, j = 0;
  for (std::size_t k = 0; k < size_; ++k) {
    i += v[k] < leaving;
    j += v[k] <= value;
  }
  j -= leaving <= value;  // the leaving value was counted if it is not greater
  if (j >= i) {
    for (std::size_t k = i; k < j; ++k) v[k] = v[k + 1];
  } else {
    for (std::size_t k = i; k > j; --k) v[k] = v[k - 1];
  }
  v[j] = value;
}

void SortedWindow::clear() { front_ = size_ = 0; }

double SortedWindow::median() const {
  const std::size_t mid = size_ / 2;
  if (size_ % 2 == 1) return sorted_[mid];
  return 0.5 * (sorted_[mid - 1] + sorted_[mid]);
}

// In the sorted values the distances |v - centre| fall, then rise: the j smallest of them are
// a run of j neighbours, and the largest distance in a run is at one of its ends. So the j-th
// smallest distance is the least, over the runs of j neighbours, of their ends' larger
// distance: exactly one of the distances, with no selection and no branch. The median of n
// distances is the (n+1)/2-th smallest (odd n), or the mean of the n/2-th and (n/2+1)-th.
double SortedWindow::mad(double centre) const {
  const double* const v = sorted_.data();
  double* const d = distances_.data();
  const std::size_t n = size_;
  for (std::size_t i = 0; i < n; ++i) d[i] = std::abs(v[i] - centre);
  const auto smallest = [d, n](std::size_t j) {  // the j-th smallest distance, 1 <= j <= n
    double best = std::max(d[0], d[j - 1]);
    for (std::size_t a = 1; a + j <= n; ++a) best = std::min(best, std::max(d[a], d[a + j - 1]));
    return best;
  };
  if (n % 2 == 1) return smallest(n / 2 + 1);
  return 0.5 * (smallest(n / 2) + smallest(n / 2 + 1));
}

bool is_spike(double x, const SortedWindow& window, double threshold, double min_scale) {
  const double med = window.median();
  const double deviation = std::abs(x - med);
  // Within threshold floors of the median: not a spike whatever the MAD (the scale is at least
  // the floor), so the MAD is not needed.
  if (deviation <= threshold * min_scale) return false;
  const double mad = window.mad(med);
  // 1.4826 MAD estimates the standard deviation of Gaussian noise.
  const double scale = std::max(1.4826 * mad, min_scale);
  return deviation > threshold * scale;
}

}  // namespace wavedir::data
