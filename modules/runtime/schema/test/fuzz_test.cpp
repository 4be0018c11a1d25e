// Damaged and random buffers: decoding never crashes (run it under the
// sanitizer build to be sure), and whatever does decode encodes back to
// bytes that decode to the same JSON.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/error.hpp"
#include "random_value.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

using Bytes = std::vector<uint8_t>;

Bytes mutate(Bytes b, std::mt19937_64& rng) {
  switch (rng() % 5) {
    case 0:  // flip a few bytes; keep the fingerprint often, to get past it
      for (int k = 0, n = 1 + static_cast<int>(rng() % 4); k < n && !b.empty(); ++k) {
        const size_t at = b.size() > 8 && rng() % 2 ? 8 + rng() % (b.size() - 8) : rng() % b.size();
        b[at] ^= static_cast<uint8_t>(1 + rng() % 255);
      }
      break;
    case 1:  // cut
      b.resize(rng() % (b.size() + 1));
      break;
    case 2:  // append garbage
      for (int k = 0, n = 1 + static_cast<int>(rng() % 16); k < n; ++k) b.push_back(static_cast<uint8_t>(rng()));
      break;
    case 3:  // a size or length field set to something extreme
      if (b.size() >= 12) {
        const size_t at = 8 + rng() % (b.size() - 11);
        const uint8_t fill = rng() % 2 ? 0xFF : 0x7F;
        for (size_t k = 0; k < 4; ++k) b[at + k] = k == 0 ? fill : static_cast<uint8_t>(rng());
      }
      break;
    default:  // random bytes after a valid fingerprint
      b.resize(8 + rng() % 64);
      for (size_t k = 8; k < b.size(); ++k) b[k] = static_cast<uint8_t>(rng());
      break;
  }
  return b;
}

TEST(LcmSchemaFuzz, MutatedBuffersDecodeOrFailCleanly) {
  const Registry& registry = test::test_registry();
  // Deterministic by default; HIBRE_FUZZ_SEED=n explores other cases.
  const char* seed_text = std::getenv("HIBRE_FUZZ_SEED");
  std::mt19937_64 rng(seed_text != nullptr ? std::strtoull(seed_text, nullptr, 10) : 4242);
  size_t decoded = 0, refused = 0;
  for (const StructType* type : registry.types()) {
    for (int seed = 0; seed < 8; ++seed) {
      const Bytes valid = encode(*type, test::random_value(*type, rng));
      for (int i = 0; i < 100; ++i) {
        const Bytes b = mutate(valid, rng);
        try {
          const nlohmann::json value = decode(*type, b);
          ++decoded;
          // Booleans, NaN payloads and bad UTF-8 are normalised, so compare
          // the JSON of a second pass rather than the bytes. A string with a
          // NUL inside decodes faithfully but cannot be encoded (LCM strings
          // end at their first NUL), so it is left out.
          if (value.dump().find("\\u0000") == std::string::npos) {
            EXPECT_EQ(decode(*type, encode(*type, value)), value);
          }
        } catch (const DecodeError&) {
          ++refused;
        }
        try {
          decode_any(registry, b.data(), b.size());
        } catch (const DecodeError&) {
        }
      }
    }
  }
  EXPECT_GT(decoded, 0u);
  EXPECT_GT(refused, 0u);
}

}  // namespace
}  // namespace hibre::lcmschema
