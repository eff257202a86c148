#pragma once
// A fixed-capacity ring buffer: pushing onto a full buffer overwrites the oldest element, so
// memory is bounded by the capacity chosen at construction, however long the session runs.
#include <cassert>
#include <cstddef>
#include <vector>

namespace sins::ui::plot {

template <typename T>
class RingBuffer {
 public:
  explicit RingBuffer(std::size_t capacity) : data_(capacity > 0 ? capacity : 1) {}

  void push(const T& value) {
    data_[(head_ + size_) % data_.size()] = value;
    if (size_ < data_.size())
      ++size_;
    else
      head_ = (head_ + 1) % data_.size();
  }

  /// Element i counted from the oldest (0) to the newest (size() - 1).
  const T& operator[](std::size_t i) const {
    assert(i < size_);
    // head_ + i < 2 * capacity: one conditional subtraction instead of a division (this is the
    // innermost access of every plot's decimation).
    const std::size_t k = head_ + i;
    return data_[k < data_.size() ? k : k - data_.size()];
  }
  const T& back() const { return (*this)[size_ - 1]; }
  const T& front() const { return (*this)[0]; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return data_.size(); }
  bool empty() const { return size_ == 0; }
  void clear() {
    head_ = 0;
    size_ = 0;
  }

 private:
  std::vector<T> data_;
  std::size_t head_ = 0;  // index of the oldest element
  std::size_t size_ = 0;
};

}  // namespace sins::ui::plot
