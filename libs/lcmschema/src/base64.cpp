#include "base64.hpp"

#include <array>

namespace hibre::lcmschema::detail {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<int8_t, 256> make_values() {
  std::array<int8_t, 256> v{};
  for (auto& x : v) x = -1;
  for (int i = 0; i < 64; ++i) v[static_cast<unsigned char>(kAlphabet[i])] = static_cast<int8_t>(i);
  return v;
}
constexpr std::array<int8_t, 256> kValues = make_values();

// The text without its padding, when the padding is well formed.
std::optional<std::string_view> unpadded(std::string_view text) {
  size_t n = text.size();
  size_t pad = 0;
  while (n > 0 && text[n - 1] == '=' && pad < 2) {
    --n;
    ++pad;
  }
  if (pad > 0 && text.size() % 4 != 0) return std::nullopt;  // padding only completes a quad
  if (n % 4 == 1) return std::nullopt;                          // 6 bits cannot make a byte
  return text.substr(0, n);
}
}  // namespace

std::string base64_encode(const uint8_t* data, size_t size) {
  std::string out;
  out.resize((size + 2) / 3 * 4);
  size_t o = 0;
  size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8) | data[i + 2];
    out[o++] = kAlphabet[(v >> 18) & 63];
    out[o++] = kAlphabet[(v >> 12) & 63];
    out[o++] = kAlphabet[(v >> 6) & 63];
    out[o++] = kAlphabet[v & 63];
  }
  if (i < size) {
    uint32_t v = uint32_t{data[i]} << 16;
    if (i + 1 < size) v |= uint32_t{data[i + 1]} << 8;
    out[o++] = kAlphabet[(v >> 18) & 63];
    out[o++] = kAlphabet[(v >> 12) & 63];
    out[o++] = i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out[o++] = '=';
  }
  return out;
}

std::optional<size_t> base64_decoded_size(std::string_view text) {
  const auto body = unpadded(text);
  if (!body) return std::nullopt;
  return body->size() / 4 * 3 + (body->size() % 4 == 0 ? 0 : body->size() % 4 - 1);
}

bool base64_decode(std::string_view text, std::vector<uint8_t>& out) {
  const auto body = unpadded(text);
  if (!body) return false;
  const size_t start = out.size();
  out.reserve(start + body->size() / 4 * 3 + 2);
  uint32_t acc = 0;
  int bits = 0;
  for (char c : *body) {
    const int8_t v = kValues[static_cast<unsigned char>(c)];
    if (v < 0) {
      out.resize(start);
      return false;
    }
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>(acc >> bits));
    }
  }
  // Leftover bits must be zero: otherwise two texts would decode alike.
  if ((acc & ((1u << bits) - 1)) != 0) {
    out.resize(start);
    return false;
  }
  return true;
}

}  // namespace hibre::lcmschema::detail
