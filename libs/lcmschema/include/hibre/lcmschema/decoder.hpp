#pragma once
// LCM bytes -> JSON for a type known only by its schema, or found by the
// fingerprint at the head of the message: what `hibre watch CHANNEL` prints.
//
// The JSON has the shape encode() takes (see encoder.hpp), so decoding then
// encoding gives the same bytes back, with these choices:
//   - byte arrays: arrays of integers 0..255, except that the last dimension
//     of a byte array becomes a base64 string (RFC 4648, padded) when it has
//     at least DecodeOptions::base64_from elements (an image, a payload);
//   - float: the shortest decimal that reads back as the same float (0.1f
//     prints 0.1, not 0.10000000149011612); NaN and infinities, which JSON
//     cannot hold, are the strings "nan", "inf", "-inf";
//   - boolean: any non-zero byte is true (LCM writes 1);
//   - string: bytes that are not UTF-8 become U+FFFD, so the JSON can always
//     be dumped.
// Every read is bounds-checked: truncated data, a wrong fingerprint, a
// negative or impossible array size, a bad string length or trailing bytes
// are a DecodeError naming the field and byte offset, never a crash.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "hibre/lcmschema/registry.hpp"
#include "hibre/lcmschema/schema.hpp"

namespace hibre::lcmschema {

struct DecodeOptions {
  // Byte arrays (last dimension) at least this long are base64 strings; 0
  // means always, SIZE_MAX never.
  size_t base64_from = 256;
  // LCM's generated decoders ignore bytes after the message; by default they
  // are an error here, as they mean the type does not match.
  bool allow_trailing_bytes = false;
};

// The fingerprint at the head of an LCM message; DecodeError if shorter than 8.
int64_t read_fingerprint(const uint8_t* data, size_t size);

// Decodes a `type` message (fingerprint first, which must be type's).
nlohmann::json decode(const StructType& type, const uint8_t* data, size_t size,
                      const DecodeOptions& options = {});
inline nlohmann::json decode(const StructType& type, const std::vector<uint8_t>& bytes,
                             const DecodeOptions& options = {}) {
  return decode(type, bytes.data(), bytes.size(), options);
}

struct Decoded {
  const StructType* type = nullptr;
  // Other types with the same fingerprint (same structure); rarely any.
  std::vector<const StructType*> same_fingerprint;
  nlohmann::json value;
};

// Decodes a message of any type in `registry`, found by its fingerprint.
// With several candidates, the first (by name) that decodes the whole buffer
// is taken. DecodeError when no known type has this fingerprint.
Decoded decode_any(const Registry& registry, const uint8_t* data, size_t size,
                   const DecodeOptions& options = {});

}  // namespace hibre::lcmschema
