#pragma once
// Reads a fuzzer's bytes as a sequence of small choices; past the end every read is 0, so any
// input, however short, is a valid case.
#include <cstddef>
#include <cstdint>
#include <cstring>

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  /// An integer in [lo, hi].
  int in(int lo, int hi) { return lo + static_cast<int>(byte() % static_cast<unsigned>(hi - lo + 1)); }
  /// Any double, NaN and infinities included (8 raw bytes).
  double raw_double() {
    std::uint8_t bytes[8] = {};
    for (std::uint8_t& b : bytes) b = byte();
    double value;
    std::memcpy(&value, bytes, sizeof value);
    return value;
  }
  /// Any int (4 raw bytes).
  int raw_int() {
    std::uint32_t value = 0;
    for (int k = 0; k < 4; ++k) value = (value << 8) | byte();
    return static_cast<int>(value);
  }
  std::size_t left() const { return at_ < size_ ? size_ - at_ : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};
