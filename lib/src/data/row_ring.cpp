#include "wavedir/data/row_ring.hpp"

#include <algorithm>

namespace wavedir::data {

std::int64_t RowRing::push(const double* row) {
  const auto size = static_cast<std::size_t>(end_ - front_);
  if (size == capacity_) {
    // Grow: copy the live rows into a buffer twice as large, keeping sequence-number slots.
    const std::size_t new_capacity = capacity_ == 0 ? 64 : capacity_ * 2;
    std::vector<double> grown(new_capacity * width_);
    for (std::int64_t s = front_; s < end_; ++s) {
      const std::size_t to = static_cast<std::size_t>(s) & (new_capacity - 1);
      std::copy(at(s), at(s) + width_, grown.data() + to * width_);
    }
    storage_.swap(grown);
    if (!texts_.empty()) {
      std::vector<std::string> grown_texts(new_capacity);
      for (std::int64_t s = front_; s < end_; ++s)
        grown_texts[static_cast<std::size_t>(s) & (new_capacity - 1)].swap(texts_[slot(s)]);
      texts_.swap(grown_texts);
    }
    capacity_ = new_capacity;
  }
  std::copy(row, row + width_, storage_.data() + slot(end_) * width_);
  return end_++;
}

}  // namespace wavedir::data

namespace wavedir::data {

std::int64_t RowRing::push(const double* row, std::string_view text) {
  if (texts_.size() != capacity_) texts_.resize(capacity_);
  const std::int64_t seq = push(row);
  if (texts_.size() != capacity_) texts_.resize(capacity_);  // push may have grown the ring
  texts_[slot(seq)].assign(text.data(), text.size());
  return seq;
}

}  // namespace wavedir::data
