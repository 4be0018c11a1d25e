#pragma once
// Small JSON text helpers shared by the encoder and the decoder.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace hibre::lcmschema::detail {

// A JSON value as it appears in an error message, cut to a readable length.
std::string show(const nlohmann::json& value);

// `bytes` as valid UTF-8: each byte that does not start or continue a valid
// sequence becomes U+FFFD, so that any decoded string can be dumped as JSON.
std::string to_valid_utf8(std::string_view bytes);

}  // namespace hibre::lcmschema::detail
