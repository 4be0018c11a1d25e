#pragma once
// The length check that runs before lcm-gen's decoder sees a message.
//
// lcm-gen's C++ resizes a vector to the size member it has just read, and
// assigns a string from the length it has just read, before it checks that
// the bytes are there: one 44-byte request_t whose payload_size is 0x7fffffff
// makes it allocate and zero 2 GB; a string length of 0 or less throws.
// Guard walks the schema's layout over the bytes, reading only the length
// fields (array size members, string lengths) and skipping everything else,
// and accepts a message only when lcm-gen's decoder will read it whole with
// every length within the bytes that follow. It builds no JSON, copies
// nothing and allocates nothing, so it costs far less than the decode it
// protects (an image_t's 300 KB of pixels are one bounds check).
//
// After it accepts, what lcm-gen allocates is bounded by a small multiple of
// the message's size (a std::string or a vector per few bytes at worst), plus
// at most 65536 elements that take no bytes (empty structs, empty rows).
//
// It is stricter than lcm-gen in two ways only, both on bytes that no
// encoder writes: a negative size member is refused even when no element
// would be read with it (an empty outer dimension), and bytes after the end
// of the message are refused (lcm-gen ignores them; hibre::rt::decode already
// refused such messages).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hibre/lcmschema/schema.hpp"

namespace hibre::lcmschema {

class Guard {
 public:
  // max_size: the longest message accepted, fingerprint included (the
  // per-channel or per-type limit); a message longer than that is refused
  // before its bytes are read. `type` must outlive the guard (it lives in a
  // Registry).
  explicit Guard(const StructType& type, size_t max_size = SIZE_MAX);

  const StructType& type() const { return *type_; }
  size_t max_size() const { return max_size_; }

  // True when data[0, size) is exactly one encoding of the type: its
  // fingerprint, no negative array size, no string length below 1, every
  // length within the bytes left, at most 100 nested structs (only recursive
  // types nest: deeper could exhaust lcm-gen's recursive decoder's stack).
  bool accepts(const uint8_t* data, size_t size) const noexcept;

  // Why a message is refused: "" when accepted, else the field and byte, e.g.
  // "hibre.request_t.payload: 2147483647 elements of at least 1 bytes at
  // byte 44, 0 bytes left". Slower than accepts() (it names the path): for logs and tests.
  std::string explain(const uint8_t* data, size_t size) const;

 private:
  const StructType* type_;
  size_t max_size_;
};

// A length field of an encoded message: where it is and what it sizes.
struct LengthField {
  size_t offset = 0;   // of its first byte, from the start of the message
  int width = 0;       // 1, 2, 4 or 8 bytes, big-endian, signed
  int64_t value = 0;   // as encoded
  bool is_string = false;  // a string's length (it counts the final NUL), else an array size
  std::string path;    // "header.client", "points[1].status", "payload_size"
};

// Every length field of a message the guard accepts, in wire order; empty
// when it refuses it. For tests and tools that want to damage or point at
// them (a hostile-length generator, for instance).
std::vector<LengthField> length_fields(const StructType& type, const uint8_t* data, size_t size);

// The longest encoding of `type`, fingerprint included, given the range of
// each size member's integer type (an int16_t n allows 32767 elements); nullopt
// when it is beyond any sensible message (a string, or an int32_t/int64_t size).
std::optional<size_t> max_encoded_size(const StructType& type);

}  // namespace hibre::lcmschema
