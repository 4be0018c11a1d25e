#pragma once
// Base64 (RFC 4648, standard alphabet) for long byte arrays in JSON.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hibre::lcmschema::detail {

std::string base64_encode(const uint8_t* data, size_t size);
// Bytes `text` decodes to, or nullopt when it is not base64 (bad character,
// bad length, misplaced padding). Padding is optional.
std::optional<size_t> base64_decoded_size(std::string_view text);
// Appends the decoded bytes; false (and `out` unchanged) when not base64.
bool base64_decode(std::string_view text, std::vector<uint8_t>& out);

}  // namespace hibre::lcmschema::detail
