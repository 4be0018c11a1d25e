#pragma once
// What the decoder and the guard both need to know of a type's layout on the
// wire, beyond schema.hpp: one place, so that the JSON decoder and the length
// guard in front of lcm-gen's decoder agree on what a message may claim.
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <string>

#include "hibre/lcmschema/schema.hpp"
#include "wire.hpp"

namespace hibre::lcmschema::detail {

// Only recursive types nest this deep; deeper is refused, so that no
// recursive decoder can be driven to the end of its stack.
constexpr int kMaxDepth = 100;
// Elements that take no bytes (empty structs, rows of a variable inner
// dimension) cost memory but no input, so a hostile size could ask for
// billions: at most this many per message.
constexpr int64_t kMaxEmptyElements = int64_t{1} << 16;

// Fewest bytes one element at dimension `d` of `m` takes; 0 when it may take
// none (a variable dimension inside, an empty struct), which
// kMaxEmptyElements bounds instead.
inline int64_t element_min_size(const Member& m, size_t d) {
  int64_t each = m.kind == Kind::Struct   ? m.struct_type->min_encoded_size
                 : m.kind == Kind::String ? 5  // int32 length, then at least the NUL
                                          : wire_size(m.kind);
  for (size_t k = d; k < m.dims.size() && each > 0; ++k) {
    if (m.dims[k].variable) return 0;
    each = each > INT64_MAX / m.dims[k].fixed_size ? INT64_MAX : each * m.dims[k].fixed_size;
  }
  return each;
}

// A big-endian signed integer of 1, 2, 4 or 8 bytes.
inline int64_t read_signed(const uint8_t* p, int bytes) {
  const uint64_t u = get_be(p, bytes);
  switch (bytes) {
    case 1: return static_cast<int8_t>(u);
    case 2: return static_cast<int16_t>(u);
    case 4: return static_cast<int32_t>(u);
    default: return static_cast<int64_t>(u);
  }
}

// A fingerprint as people compare them: 0x0123456789abcdef.
inline std::string hex(int64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, static_cast<uint64_t>(v));
  return buf;
}

}  // namespace hibre::lcmschema::detail
