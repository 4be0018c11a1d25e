// Damaged and random buffers: decoding never crashes (run it under the
// sanitizer build to be sure), and whatever does decode encodes back to
// bytes that decode to the same JSON.
#include <gtest/gtest.h>

#include <random>

#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/error.hpp"
#include "mutate.hpp"
#include "random_value.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

using Bytes = std::vector<uint8_t>;
using test::mutate;

TEST(LcmSchemaFuzz, MutatedBuffersDecodeOrFailCleanly) {
  const Registry& registry = test::test_registry();
  std::mt19937_64 rng = test::fuzz_rng(4242);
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
