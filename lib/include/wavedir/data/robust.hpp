#pragma once
// Robust statistics for the spike test: median, median absolute deviation, Hampel's rule, over
// a window of values that slides by whole rows (clean's centred window, the causal cleaner's
// trailing one).
#include <cstddef>
#include <vector>

namespace wavedir::data {

// Median of values[0..count) (reorders the buffer), for a median taken once (a log's time
// step). count > 0.
double median_inplace(double* values, std::size_t count);

// A window of at most `capacity` values, in arrival order (a deque), kept sorted beside it so
// that a row's median is read off and its MAD is a pass over the sorted values (mad()): pushing
// or popping a value moves at most `capacity` values, instead of two selections over the whole
// window for every row. No allocation after construction. Values must not be NaN (both
// cleaners drop non-finite rows before the test).
class SortedWindow {
 public:
  explicit SortedWindow(std::size_t capacity);
  void push_back(double value);  // size() < capacity()
  void pop_front();              // the oldest value; not empty
  void pop_back();               // the newest value; not empty
  // pop_front() then push_back(value), with the same result, in one pass over the values that
  // lie between the one leaving and the one entering. Not empty.
  void slide(double value);
  void clear();
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return order_.size(); }
  bool empty() const { return size_ == 0; }
  double min() const { return sorted_[0]; }  // not empty
  double max() const { return sorted_[size_ - 1]; }
  // The middle value (odd size), the mean of the two middle ones (even size). Not empty.
  double median() const;
  // The median of |value - centre| over the window (centre: median()). Not empty.
  double mad(double centre) const;

 private:
  std::size_t slot(std::size_t i) const;  // of the i-th oldest value in order_
  void insert_sorted(double value);
  void erase_sorted(double value);
  std::vector<double> order_;   // circular, arrival order
  std::vector<double> sorted_;  // the first size_ are the window's values, ascending
  mutable std::vector<double> distances_;  // mad()'s scratch
  std::size_t front_ = 0, size_ = 0;
};

// Hampel's rule: x is a spike when |x - median| > threshold * max(1.4826 * MAD, min_scale),
// median and MAD over `window` (which includes x itself). Not empty.
bool is_spike(double x, const SortedWindow& window, double threshold, double min_scale);

}  // namespace wavedir::data
