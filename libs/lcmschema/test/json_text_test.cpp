// to_text against nlohmann's dump(): the same text where both print numbers
// alike, and text that parses back to the same value for every decoded type.
#include "hibre/lcmschema/json_text.hpp"

#include <gtest/gtest.h>

#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "random_value.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

using nlohmann::json;

TEST(LcmSchemaJsonText, SameTextAsDumpForCommonValues) {
  const json v = json::parse(R"({
    "a": [1, -2, 18446744073709551615, -9223372036854775808, 0.5, 1.0, -0.0, 0.1, 1e39, 2.5e-300],
    "b": {"nested": {"deeper": []}, "empty": {}},
    "c": "plain ascii", "d": "quote \" backslash \\ newline \n tab \t bell \u0007",
    "e": "h\u00e9llo \u20ac \ud83e\udd16", "f": true, "g": false, "h": null,
    "i": [[1, [2, [3]]], {}], "j": ""
  })");
  EXPECT_EQ(to_text(v), v.dump());
  EXPECT_EQ(to_text(v, 2), v.dump(2));
  EXPECT_EQ(to_text(v, 0), v.dump(0));
  EXPECT_EQ(to_text(json(3)), "3");
  EXPECT_EQ(to_text(json("x")), "\"x\"");
}

TEST(LcmSchemaJsonText, ParsesBackToTheDecodedValueOfEveryType) {
  const Registry& registry = test::test_registry();
  std::mt19937_64 rng(77);
  DecodeOptions options;
  options.base64_from = 2;  // exercise base64 strings too
  for (const StructType* type : registry.types()) {
    for (int i = 0; i < 20; ++i) {
      const json value = decode(*type, encode(*type, test::random_value(*type, rng)), options);
      EXPECT_EQ(json::parse(to_text(value)), value) << type->full_name;
      EXPECT_EQ(json::parse(to_text(value, 1)), value) << type->full_name;
    }
  }
}

TEST(LcmSchemaJsonText, InvalidUtf8IsReplacedNotThrown) {
  const json v = std::string("a\xFF");
  EXPECT_EQ(to_text(v), "\"a\xEF\xBF\xBD\"");
}

}  // namespace
}  // namespace hibre::lcmschema
