#pragma once
// JSON -> LCM bytes for a type known only by its schema: what `hibre call
// MODULE SERVICE JSON` needs to build a request payload.
//
// The JSON value of a struct is an object with one key per member:
//   - integers (int8_t..int64_t, byte 0..255): JSON integers, or floats with an
//     integral value; out of range is an error;
//   - float, double: numbers, or the strings "nan", "inf", "-inf" (JSON has
//     no literal for them); a float beyond +-FLT_MAX is an error;
//   - boolean: true or false; string: a JSON string without NUL characters;
//   - a struct member: an object, recursively;
//   - arrays: nested JSON arrays, outer dimension first (`double m[3][n]` is
//     [[...n], [...n], [...n]]); the last dimension of a byte array may also
//     be a base64 string.
// Missing members (or null) take their zero value: 0, false, "", zeros for a
// fixed-size array, an empty variable-size array, a struct of zeros. The
// `defaulted` list says which. Unknown members are an error.
// The size member of a variable-size array (`n` of `double v[n]`) is set
// from the JSON array's length; when it is given too it must agree, and all
// arrays sized by the same member must agree. An array left out while its
// size is known to be non-zero is an error, not a silent fill.
// Errors are EncodeError "field.path[2].x: what".
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "hibre/lcmschema/registry.hpp"
#include "hibre/lcmschema/schema.hpp"

namespace hibre::lcmschema {

// The LCM encoding (8-byte fingerprint, then the members) of `value` as a
// `type`. When `defaulted` is given, the paths of members that were missing
// and took their zero value are appended to it (a missing struct is listed,
// not its members).
std::vector<uint8_t> encode(const StructType& type, const nlohmann::json& value,
                            std::vector<std::string>* defaulted = nullptr);

// By type name (full or short), looked up in `registry` (LookupError if
// unknown).
std::vector<uint8_t> encode(const Registry& registry, std::string_view type_name,
                            const nlohmann::json& value,
                            std::vector<std::string>* defaulted = nullptr);

// The value of a `type` whose members all have their zero value, as JSON: a
// template to fill in (`hibre list` shows it).
nlohmann::json zero_value(const StructType& type);

}  // namespace hibre::lcmschema
