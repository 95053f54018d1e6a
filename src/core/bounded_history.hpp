// Fixed-capacity FIFO: keeps the newest `capacity` items, so a tracklet's memory
// does not grow with the sequence length.
#pragma once

#include <cstddef>
#include <vector>

namespace mot3d {

template <class T>
class BoundedHistory {
 public:
  explicit BoundedHistory(std::size_t capacity = 1) : items_(capacity ? capacity : 1) {}
  void push(const T& v) {
    items_[(start_ + count_) % items_.size()] = v;
    if (count_ < items_.size()) ++count_;
    else start_ = (start_ + 1) % items_.size();
  }
  std::size_t size() const { return count_; }
  std::size_t capacity() const { return items_.size(); }
  bool empty() const { return count_ == 0; }
  /// i = 0 is the oldest kept item.
  const T& operator[](std::size_t i) const { return items_[(start_ + i) % items_.size()]; }
  const T& back() const { return (*this)[count_ - 1]; }
  /// Appends `other`'s items after ours (oldest of ours dropped first when full).
  void append(const BoundedHistory& other) {
    for (std::size_t i = 0; i < other.size(); ++i) push(other[i]);
  }

 private:
  std::vector<T> items_;
  std::size_t start_ = 0, count_ = 0;
};

}  // namespace mot3d
