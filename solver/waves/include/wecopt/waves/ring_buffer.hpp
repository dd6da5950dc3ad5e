#pragma once
// A first-in first-out queue on one reused block of storage. It grows (by
// doubling) only when it is full, so a sliding window over the time loop
// stops allocating once it has held its longest span; a std::deque, by
// contrast, frees and allocates a block every few hundred pushes for ever.
#include <cstddef>
#include <vector>

namespace wecopt::waves {

template <class T>
class RingBuffer {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return data_.size(); }
  const T& front() const { return data_[head_]; }
  // The k-th element from the front.
  const T& operator[](std::size_t k) const { return data_[(head_ + k) % data_.size()]; }

  void push_back(const T& v) {
    if (size_ == data_.size()) grow();
    data_[(head_ + size_) % data_.size()] = v;
    ++size_;
  }
  void pop_front() {
    head_ = (head_ + 1) % data_.size();
    --size_;
  }
  void clear() { head_ = size_ = 0; }

 private:
  void grow() {
    std::vector<T> bigger(data_.empty() ? 64 : 2 * data_.size());
    for (std::size_t k = 0; k < size_; ++k) bigger[k] = (*this)[k];
    data_.swap(bigger);
    head_ = 0;
  }
  std::vector<T> data_;
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace wecopt::waves
