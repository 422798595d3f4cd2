#pragma once
// A vector with its capacity fixed at compile time and its storage inline, so that copying a
// robot state (how parallel behaviors get private states) never touches the heap. The member
// names are std-style so that range-for and <algorithm> work on it.
#include <array>
#include <cstddef>
#include <vector>

namespace swarmanoid {

template <typename T, std::size_t N>
class FixedVector {
 public:
  static constexpr std::size_t kCapacity = N;
  using value_type = T;
  using iterator = typename std::array<T, N>::iterator;
  using const_iterator = typename std::array<T, N>::const_iterator;

  std::size_t size() const { return size_; }
  static constexpr std::size_t capacity() { return N; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }
  void clear() { size_ = 0; }

  // Appends `value`; false, and nothing appended, when full.
  bool push_back(const T& value) {
    if (size_ == N) return false;
    items_[size_++] = value;
    return true;
  }
  // Replaces the contents with the first N items of `source`; returns how many did not fit.
  std::size_t assign(const std::vector<T>& source) {
    const std::size_t n = source.size() < N ? source.size() : N;
    for (std::size_t i = 0; i < n; ++i) items_[i] = source[i];
    size_ = n;
    return source.size() - n;
  }

  T& operator[](std::size_t i) { return items_[i]; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  iterator begin() { return items_.begin(); }
  iterator end() { return items_.begin() + size_; }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.begin() + size_; }

 private:
  std::array<T, N> items_{};
  std::size_t size_ = 0;
};

}  // namespace swarmanoid
