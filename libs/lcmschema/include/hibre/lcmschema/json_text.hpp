#pragma once
// JSON text for decoded messages, fast on what camera-sized messages hold:
// long base64 strings and long arrays of numbers. nlohmann's dump() checks
// every byte of a string for UTF-8 and escapes; that alone takes ~9 ms for a
// 640x480 rgb8 image in base64, 10x the decoding.
#include <string>

#include <nlohmann/json.hpp>

namespace hibre::lcmschema {

// Like value.dump(indent) (indent < 0: one line; otherwise that many spaces
// per level): same layout and key order, and a string's escapes are
// nlohmann's. Numbers are written by std::to_chars: doubles in their shortest
// round-trip form ("0.1", "1e+39"), with ".0" added to integral doubles as
// nlohmann does. Strings that are not valid UTF-8 have their bad bytes
// replaced by U+FFFD (the decoder never produces such strings).
std::string to_text(const nlohmann::json& value, int indent = -1);

}  // namespace hibre::lcmschema
