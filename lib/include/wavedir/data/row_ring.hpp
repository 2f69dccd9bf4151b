#pragma once
// A queue of fixed-width rows addressed by their sequence number (0, 1, 2, ... in push order).
// Storage grows by doubling and is reused, so a streaming stage allocates only while its
// look-back/look-ahead window is still widening.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace wavedir::data {

class RowRing {
 public:
  explicit RowRing(std::size_t width) : width_(width) {}

  std::int64_t push(const double* row);              // returns the new row's sequence number
  // The same, keeping a copy of the row's source text (string capacity is reused per slot).
  std::int64_t push(const double* row, std::string_view text);
  std::string_view text(std::int64_t seq) const { return texts_[slot(seq)]; }
  const double* at(std::int64_t seq) const { return storage_.data() + slot(seq) * width_; }
  double* at(std::int64_t seq) { return storage_.data() + slot(seq) * width_; }
  void pop_front() { ++front_; }
  void pop_back() { --end_; }  // takes back the newest row (the ring must not be empty)
  bool empty() const { return front_ == end_; }
  std::int64_t front_seq() const { return front_; }  // oldest row kept
  std::int64_t end_seq() const { return end_; }      // one past the newest row
  std::size_t width() const { return width_; }

 private:
  std::size_t slot(std::int64_t seq) const { return static_cast<std::size_t>(seq) & (capacity_ - 1); }
  std::size_t width_;
  std::size_t capacity_ = 0;  // rows; a power of two
  std::int64_t front_ = 0, end_ = 0;
  std::vector<double> storage_;
  std::vector<std::string> texts_;  // per slot; empty unless push(row, text) is used
};

}  // namespace wavedir::data
