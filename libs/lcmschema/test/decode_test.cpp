// Bytes -> JSON against lcm-gen's C++: values set by hand in the generated
// classes, encoded by them, must decode to the same values. Damaged bytes are
// refused with a message, never a crash.
#include "hibre/lcmschema/decoder.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <random>

#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/error.hpp"
#include "fixtures.hpp"
#include "random_value.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

using nlohmann::json;
using test::cpp_encode;

const StructType& type(const char* name) { return test::test_registry().get(name); }

std::string decode_error(const char* type_name, const std::vector<uint8_t>& bytes) {
  try {
    decode(type(type_name), bytes);
  } catch (const DecodeError& e) {
    return e.what();
  }
  return "(decoded)";
}

json arrays_with_sizes() {
  json j = test::some_arrays_json();
  j["n"] = 2, j["rows"] = 2, j["cols"] = 3, j["nb"] = 3, j["nstr"] = 2;
  return j;
}

TEST(LcmSchemaDecode, PrimitivesLikeGeneratedCpp) {
  EXPECT_EQ(decode(type("primitives_t"), cpp_encode(test::some_primitives())),
            test::kSomePrimitives);
}

TEST(LcmSchemaDecode, ArraysWithBytesAsIntegersOrBase64) {
  const auto bytes = cpp_encode(test::some_arrays());
  EXPECT_EQ(decode(type("arrays_t"), bytes), arrays_with_sizes());  // 3 bytes: below the default
  DecodeOptions base64;
  base64.base64_from = 3;
  json expected = arrays_with_sizes();
  expected["blob"] = "AID/";
  expected["image"] = {"AQID", "BAUG"};
  EXPECT_EQ(decode(type("arrays_t"), bytes, base64), expected);
}

TEST(LcmSchemaDecode, NestedStructsAndArraysOfStructs) {
  schematest::nested_t n{};
  n.utime = -42;
  n.origin.z = 2.5f;
  n.npoints = 2;
  n.path.resize(2);
  n.path[1].y = -1;
  n.corners[1][0].x = 5;
  n.nitems = 1;
  n.items.resize(1);
  n.items[0].name = "box";
  n.items[0].ncorners = 1;
  n.items[0].corners.resize(1);
  n.items[0].corners[0].z = 0.1f;
  n.last.prims.i8 = 1;
  const json j = decode(type("nested_t"), cpp_encode(n));
  EXPECT_EQ(j["utime"], -42);
  EXPECT_EQ(j["origin"], (json{{"x", 0}, {"y", 0}, {"z", 2.5}}));
  EXPECT_EQ(j["path"][1]["y"], -1);
  EXPECT_EQ(j["path"].size(), 2u);
  EXPECT_EQ(j["corners"][1][0]["x"], 5);
  EXPECT_EQ(j["items"][0]["name"], "box");
  EXPECT_EQ(j["items"][0]["corners"][0]["z"], 0.1);
  EXPECT_EQ(j["last"]["prims"]["i8"], 1);
  EXPECT_EQ(j["nothing"], json::object());
  EXPECT_EQ(j["nothings"], json::array({json::object(), json::object(), json::object()}));
  EXPECT_EQ(j["arrays"]["names"], json::array());
  EXPECT_EQ(j.size(), 12u);
}

TEST(LcmSchemaDecode, NonFiniteNumbersInvalidUtf8AndBooleans) {
  schematest::primitives_t p{};
  p.f32 = -INFINITY;
  p.f64 = NAN;
  p.text = "a\xFF" "b\xC3";  // a stray byte and a cut sequence
  p.flag = 2;                // LCM writes 1, but any non-zero byte is true
  const json j = decode(type("primitives_t"), cpp_encode(p));
  EXPECT_EQ(j["f32"], "-inf");
  EXPECT_EQ(j["f64"], "nan");
  EXPECT_EQ(j["text"], "a\xEF\xBF\xBD" "b\xEF\xBF\xBD");
  EXPECT_EQ(j["flag"], true);
  EXPECT_NO_THROW(j.dump());
}

TEST(LcmSchemaDecode, FloatsAreTheirShortestDecimal) {
  // Oracle: std::to_chars(float) (shortest round trip) read back by
  // std::from_chars, over random bit patterns of every magnitude.
  const Registry r = test::registry_of({{"f.lcm", "struct floats_t { int32_t n; float v[n]; }"}});
  const StructType& floats = r.get("floats_t");
  std::mt19937_64 rng(99);
  std::vector<float> values;
  while (values.size() < 200000) {
    const auto bits = static_cast<uint32_t>(rng());
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (std::isfinite(f)) values.push_back(f);
  }
  values.insert(values.end(), {0.1f, 397605984.0f, 16777216.0f, 1e-45f, FLT_MAX, -0.0f, 1.0f});
  json j = {{"v", json::array()}};
  for (float f : values) j["v"].push_back(static_cast<double>(f));
  const json back = decode(floats, encode(floats, j));
  ASSERT_EQ(back["v"].size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    ASSERT_EQ(back["v"][i].get<double>(), test::shortest_float(values[i])) << values[i];
    ASSERT_EQ(static_cast<float>(back["v"][i].get<double>()), values[i]);
  }
  EXPECT_EQ(back["v"][values.size() - 7], 0.1);
}

TEST(LcmSchemaDecode, TruncatedAtEveryLength) {
  const std::vector<std::pair<const char*, std::vector<uint8_t>>> samples = {
      {"primitives_t", cpp_encode(test::some_primitives())},
      {"arrays_t", cpp_encode(test::some_arrays())},
      {"schematest.empty_t", cpp_encode(schematest::empty_t{})}};
  for (const auto& [name, bytes] : samples) {
    for (size_t n = 0; n < bytes.size(); ++n) {
      const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
      const std::string error = decode_error(name, cut);
      EXPECT_NE(error.find("truncated"), std::string::npos) << name << " cut at " << n << ": " << error;
    }
    EXPECT_NO_THROW(decode(type(name), bytes));
  }
  EXPECT_EQ(decode_error("primitives_t", {1, 2, 3}),
            "schematest.primitives_t: truncated at byte 0: the fingerprint needs 8 bytes, 3 left");
}

TEST(LcmSchemaDecode, WrongFingerprintAndTrailingBytes) {
  const auto bytes = cpp_encode(test::some_primitives());
  char expected[200];
  std::snprintf(expected, sizeof expected,
                "schematest.arrays_t: fingerprint 0x%016llx is not that of schematest.arrays_t "
                "(0x%016llx)",
                static_cast<unsigned long long>(schematest::primitives_t::getHash()),
                static_cast<unsigned long long>(schematest::arrays_t::getHash()));
  EXPECT_EQ(decode_error("arrays_t", bytes), expected);
  auto longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(decode_error("primitives_t", longer),
            "schematest.primitives_t: 1 bytes left after the end of the message (" +
                std::to_string(bytes.size()) + " bytes): not a schematest.primitives_t");
  DecodeOptions lenient;
  lenient.allow_trailing_bytes = true;
  EXPECT_EQ(decode(type("primitives_t"), longer, lenient), test::kSomePrimitives);
}

void put_int32(std::vector<uint8_t>& bytes, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + static_cast<size_t>(i)] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

TEST(LcmSchemaDecode, BadSizesAndStrings) {
  auto arrays = cpp_encode(schematest::arrays_t{});  // n is the first member, at byte 8
  put_int32(arrays, 8, 0xFFFFFFFF);
  EXPECT_EQ(decode_error("arrays_t", arrays), "var_n: negative array size n = -1");
  put_int32(arrays, 8, 0x7FFFFFFF);
  EXPECT_EQ(decode_error("arrays_t", arrays),
            "var_n: truncated at byte " + std::to_string(8 + 4 + 2 + 2 + 1 + 8 + 24 + 24) +
                ": 2147483647 elements of at least 4 bytes, " +
                std::to_string(arrays.size() - (8 + 4 + 2 + 2 + 1 + 8 + 24 + 24)) + " bytes left");

  arrays = cpp_encode(schematest::arrays_t{});  // no rows, so table[rows][cols] never reads cols
  arrays[14] = arrays[15] = 0xFF;                // cols = -1
  EXPECT_EQ(decode_error("arrays_t", arrays), "table: negative array size cols = -1");

  const size_t text_at = 8 + 1 + 2 + 4 + 8 + 4 + 8;  // the string length of primitives_t.text
  auto prims = cpp_encode(test::some_primitives());
  put_int32(prims, text_at, 0);
  EXPECT_EQ(decode_error("primitives_t", prims),
            "text: string length 0 at byte 35: it counts the final NUL, so it is at least 1");
  put_int32(prims, text_at, 0x7FFFFFF0);
  EXPECT_NE(decode_error("primitives_t", prims).find("text: truncated at byte 39: the string needs"),
            std::string::npos);
  prims = cpp_encode(test::some_primitives());
  const size_t length = test::some_primitives().text.size() + 1;
  prims[text_at + 4 + length - 1] = 'x';  // the NUL
  EXPECT_EQ(decode_error("primitives_t", prims),
            "text: string at byte 39 does not end with a NUL");
}

TEST(LcmSchemaDecode, ElementsThatTakeNoBytesAreCapped) {
  const Registry r = test::registry_of({{"many.lcm", "struct many_t { int32_t n; empty_t e[n]; }"},
                   {"empty.lcm", "struct empty_t { }"}});
  const StructType& many = r.get("many_t");
  std::vector<uint8_t> bytes(12, 0);
  for (int i = 0; i < 8; ++i) bytes[static_cast<size_t>(i)] = static_cast<uint8_t>(static_cast<uint64_t>(many.fingerprint) >> (56 - 8 * i));
  put_int32(bytes, 8, 1000);
  EXPECT_EQ(decode(many, bytes)["e"].size(), 1000u);
  put_int32(bytes, 8, 1 << 30);
  try {
    decode(many, bytes);
    FAIL();
  } catch (const DecodeError& e) {
    EXPECT_STREQ(e.what(), "e: more than 65536 array elements that take no bytes: not a sensible message");
  }
}

TEST(LcmSchemaDecode, DeepRecursionIsRefusedNotAStackOverflow) {
  // tree_t: double value; int16_t nchildren; tree_t children[nchildren]; point_t where.
  const auto node = [](int depth) {
    std::vector<uint8_t> body;
    for (int d = depth; d >= 0; --d) {
      body.insert(body.end(), 8, 0);
      body.push_back(0);
      body.push_back(d > 0 ? 1 : 0);
    }
    for (int d = 0; d <= depth; ++d) body.insert(body.end(), 20, 0);
    std::vector<uint8_t> bytes(8);
    const auto fp = static_cast<uint64_t>(schematest::tree_t::getHash());
    for (int i = 0; i < 8; ++i) bytes[static_cast<size_t>(i)] = static_cast<uint8_t>(fp >> (56 - 8 * i));
    bytes.insert(bytes.end(), body.begin(), body.end());
    return bytes;
  };
  const auto ten = node(10);
  schematest::tree_t cpp;
  EXPECT_EQ(cpp.decode(ten.data(), 0, static_cast<int>(ten.size())), static_cast<int>(ten.size()));
  EXPECT_EQ(decode(type("tree_t"), ten)["children"][0]["children"].size(), 1u);
  EXPECT_NE(decode_error("tree_t", node(5000)).find("nested deeper than 100 structs"), std::string::npos);
}

TEST(LcmSchemaDecode, AnyTypeByFingerprint) {
  const Registry& r = test::test_registry();
  const auto bytes = cpp_encode(test::some_primitives());
  const Decoded d = decode_any(r, bytes.data(), bytes.size());
  EXPECT_EQ(d.type, &r.get("schematest.primitives_t"));
  EXPECT_TRUE(d.same_fingerprint.empty());
  EXPECT_EQ(d.value, test::kSomePrimitives);
  auto unknown = bytes;
  unknown[0] ^= 0x80;
  try {
    decode_any(r, unknown.data(), unknown.size());
    FAIL();
  } catch (const DecodeError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("unknown fingerprint 0x", 0), 0u) << e.what();
  }
  EXPECT_THROW(decode_any(r, bytes.data(), 7), DecodeError);
  EXPECT_EQ(read_fingerprint(bytes.data(), bytes.size()), schematest::primitives_t::getHash());
}

TEST(LcmSchemaDecode, SameFingerprintTakesTheFirstByNameAndListsTheOthers) {
  const Registry r = test::registry_of({{"twins.lcm", "struct b_t { int8_t x; } struct a_t { int8_t x; }"}});
  const std::vector<uint8_t> bytes = {0, 0, 0, 0, 0, 0, 0, 0, 5};
  std::vector<uint8_t> msg = bytes;
  const auto fp = static_cast<uint64_t>(r.get("a_t").fingerprint);
  for (int i = 0; i < 8; ++i) msg[static_cast<size_t>(i)] = static_cast<uint8_t>(fp >> (56 - 8 * i));
  const Decoded d = decode_any(r, msg.data(), msg.size());
  EXPECT_EQ(d.type->name, "a_t");
  ASSERT_EQ(d.same_fingerprint.size(), 1u);
  EXPECT_EQ(d.same_fingerprint[0]->name, "b_t");
  EXPECT_EQ(d.value, (json{{"x", 5}}));
}

}  // namespace
}  // namespace hibre::lcmschema
