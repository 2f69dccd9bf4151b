#pragma once
// A first-in first-out queue for trailing time windows: its storage doubles when full and is
// reused after that, so a stream allocates only while its window is still widening.
#include <cstddef>
#include <vector>

namespace wavedir {

template <typename T>
class Fifo {
 public:
  void push_back(const T& v) {
    if (size_ == buf_.size()) grow();
    buf_[(head_ + size_) & (buf_.size() - 1)] = v;
    ++size_;
  }
  void pop_front() {  // the queue must not be empty
    head_ = (head_ + 1) & (buf_.size() - 1);
    --size_;
  }
  const T& front() const { return buf_[head_]; }
  const T& operator[](std::size_t i) const { return buf_[(head_ + i) & (buf_.size() - 1)]; }  // 0: the oldest
  T& operator[](std::size_t i) { return buf_[(head_ + i) & (buf_.size() - 1)]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { head_ = size_ = 0; }  // keeps the storage

 private:
  void grow() {
    std::vector<T> next(buf_.empty() ? 16 : 2 * buf_.size());  // a power of two
    for (std::size_t i = 0; i < size_; ++i) next[i] = (*this)[i];
    buf_.swap(next);
    head_ = 0;
  }
  std::vector<T> buf_;
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace wavedir
