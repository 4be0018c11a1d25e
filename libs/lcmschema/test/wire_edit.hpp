#pragma once
// Reading and overwriting integer fields of an encoded message, for the tests
// and tools that damage length fields on purpose.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hibre::lcmschema::test {

using Bytes = std::vector<uint8_t>;

// Writes v into bytes[at, at + width) big-endian (two's complement, cut to width).
inline void put_be(Bytes& bytes, size_t at, int width, int64_t v) {
  for (int i = width - 1; i >= 0; --i) {
    bytes[at + static_cast<size_t>(i)] = static_cast<uint8_t>(v);
    v = static_cast<int64_t>(static_cast<uint64_t>(v) >> 8);
  }
}

// The signed big-endian integer of `width` bytes at bytes[at].
inline int64_t get_be(const Bytes& bytes, size_t at, int width) {
  uint64_t u = 0;
  for (int i = 0; i < width; ++i) u = (u << 8) | bytes[at + static_cast<size_t>(i)];
  const int shift = 64 - 8 * width;
  return static_cast<int64_t>(u << shift) >> shift;  // sign-extend from `width` bytes
}

}  // namespace hibre::lcmschema::test
