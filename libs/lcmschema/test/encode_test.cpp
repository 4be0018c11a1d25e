// JSON -> bytes against lcm-gen's C++: the same values set by hand in the
// generated classes must encode to the same bytes. And every kind of bad JSON
// is refused with the field path in the message.
#include "hibre/lcmschema/encoder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hibre/lcmschema/error.hpp"
#include "fixtures.hpp"
#include "test_registry.hpp"
#include "type_table.hpp"

namespace hibre::lcmschema {
namespace {

using nlohmann::json;
using test::cpp_encode;
using test::kSomePrimitives;
using test::some_arrays;
using test::some_arrays_json;
using test::some_primitives;

std::vector<uint8_t> ours(const char* type, const json& value) {
  return encode(test::test_registry(), type, value);
}

TEST(LcmSchemaEncode, PrimitivesLikeGeneratedCpp) {
  EXPECT_EQ(ours("schematest.primitives_t", kSomePrimitives), cpp_encode(some_primitives()));
  // Integral floats are accepted for integers.
  json as_floats = kSomePrimitives;
  as_floats["i32"] = 70000.0;
  EXPECT_EQ(ours("primitives_t", as_floats), cpp_encode(some_primitives()));
}

TEST(LcmSchemaEncode, ExtremesAndNonFiniteValues) {
  schematest::primitives_t p{};
  p.i8 = INT8_MIN;
  p.i16 = INT16_MAX;
  p.i32 = INT32_MIN;
  p.i64 = INT64_MAX;
  p.f32 = -INFINITY;
  p.f64 = NAN;
  p.raw = 255;
  const json j = {{"i8", -128}, {"i16", 32767},  {"i32", INT32_MIN}, {"i64", INT64_MAX},
                  {"f32", "-inf"}, {"f64", "nan"}, {"raw", 255}};
  EXPECT_EQ(ours("primitives_t", j), cpp_encode(p));
  p.i64 = INT64_MIN;
  p.f32 = FLT_MAX;
  p.f64 = INFINITY;
  EXPECT_EQ(ours("primitives_t", json{{"i8", -128}, {"i16", 32767}, {"i32", INT32_MIN},
                                      {"i64", INT64_MIN}, {"f32", FLT_MAX}, {"f64", "inf"},
                                      {"raw", 255}}),
            cpp_encode(p));
}

TEST(LcmSchemaEncode, ArraysSetTheirSizeMembers) {
  const auto expected = cpp_encode(some_arrays());
  json j = some_arrays_json();  // no size member given: all come from the arrays
  EXPECT_EQ(ours("arrays_t", j), expected);
  j["n"] = 2, j["rows"] = 2, j["cols"] = 3, j["nb"] = 3, j["nstr"] = 2;  // given and agreeing
  EXPECT_EQ(ours("arrays_t", j), expected);
  j["blob"] = "AID/";  // base64 of 00 80 ff
  EXPECT_EQ(ours("arrays_t", j), expected);
}

TEST(LcmSchemaEncode, NestedStructsAndArraysOfStructs) {
  schematest::nested_t n{};
  n.utime = 42;
  n.origin.x = 1, n.origin.y = 2, n.origin.z = 3;
  n.prims = some_primitives();
  n.npoints = 2;
  n.path.resize(2);
  n.path[1].y = -1;
  n.corners[1][0].x = 5;
  n.arrays = some_arrays();
  n.nitems = 1;
  n.items.resize(1);
  n.items[0].name = "box";
  n.items[0].ncorners = 1;
  n.items[0].corners.resize(1);
  n.items[0].corners[0].z = 0.5f;
  n.last.prims.i8 = 1;
  const json j = {{"utime", 42},
                  {"origin", {{"x", 1}, {"y", 2}, {"z", 3}}},
                  {"prims", kSomePrimitives},
                  {"path", {json::object(), {{"y", -1}}}},
                  {"corners", {{json::object(), json::object()}, {{{"x", 5}}, json::object()}}},
                  {"arrays", some_arrays_json()},
                  {"items", {{{"name", "box"}, {"corners", {{{"z", 0.5}}}}}}},
                  {"last", {{"prims", {{"i8", 1}}}}}};
  EXPECT_EQ(ours("nested_t", j), cpp_encode(n));
}

TEST(LcmSchemaEncode, MissingMembersAreZeroAndListed) {
  EXPECT_EQ(ours("nested_t", json::object()), cpp_encode(schematest::nested_t{}));
  EXPECT_EQ(ours("nested_t", nullptr), cpp_encode(schematest::nested_t{}));
  schematest::item_t item{};
  item.prims.i16 = 3;
  std::vector<std::string> defaulted;
  const json j = {{"name", nullptr}, {"prims", {{"i16", 3}}}};
  EXPECT_EQ(encode(test::test_registry().get("item_t"), j, &defaulted), cpp_encode(item));
  const std::vector<std::string> expected = {"name",     "ncorners",  "corners",  "prims.i8",
                                             "prims.i32", "prims.i64", "prims.f32", "prims.f64",
                                             "prims.text", "prims.flag", "prims.raw"};
  EXPECT_EQ(defaulted, expected);
}

TEST(LcmSchemaEncode, HibreRequestWithPayload) {
  hibre::request_t r{};
  r.header.client = "cli";
  r.header.request_id = 7;
  r.service = "Move";
  r.payload = {1, 2, 3, 4};
  r.payload_size = 4;
  const json j = {{"header", {{"client", "cli"}, {"request_id", 7}}},
                  {"service", "Move"},
                  {"payload", {1, 2, 3, 4}}};
  EXPECT_EQ(encode(Registry::hibre(), "hibre.request_t", j), cpp_encode(r));
}

struct BadJson {
  const char* type;
  const char* json_text;
  const char* message;
};

class LcmSchemaEncodeRejects : public ::testing::TestWithParam<BadJson> {};

TEST_P(LcmSchemaEncodeRejects, WithTheFieldPath) {
  const BadJson& c = GetParam();
  try {
    ours(c.type, json::parse(c.json_text));
    FAIL() << "accepted " << c.json_text;
  } catch (const EncodeError& e) {
    EXPECT_EQ(std::string(e.what()), c.message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LcmSchemaEncodeRejects,
    ::testing::Values(
        BadJson{"nested_t", R"({"items":[{"corners":[{"x":"abc"}]}]})",
                R"(items[0].corners[0].x: expected a number (double), got "abc")"},
        BadJson{"nested_t", R"({"utime":1.5})", "utime: expected an integer (int64_t), got 1.5"},
        BadJson{"nested_t", R"({"utime":"1"})", R"(utime: expected an integer (int64_t), got "1")"},
        BadJson{"item_t", R"({"zzz":1})",
                "zzz: unknown field (schematest.item_t has name, ncorners, corners, prims)"},
        BadJson{"schematest.empty_t", R"({"a":1})", "a: unknown field (schematest.empty_t has no fields)"},
        BadJson{"nested_t", R"({"prims":{"i8":128}})",
                "prims.i8: 128 is out of range for int8_t (-128..127)"},
        BadJson{"primitives_t", R"({"raw":-1})", "raw: -1 is out of range for byte (0..255)"},
        BadJson{"primitives_t", R"({"i16":-32769})",
                "i16: -32769 is out of range for int16_t (-32768..32767)"},
        BadJson{"primitives_t", R"({"i64":9223372036854775808})",
                "i64: 9223372036854775808 is out of range for int64_t "
                "(-9223372036854775808..9223372036854775807)"},
        BadJson{"primitives_t", R"({"i64":9.3e18})",
                "i64: 9.3e+18 is out of range for int64_t "
                "(-9223372036854775808..9223372036854775807)"},
        BadJson{"primitives_t", R"({"flag":1})", "flag: expected true or false, got 1"},
        BadJson{"primitives_t", R"({"text":5})", "text: expected a string, got 5"},
        BadJson{"primitives_t", R"({"text":"a\u0000b"})",
                "text: LCM strings cannot hold NUL characters (the encoding ends at the first)"},
        BadJson{"primitives_t", R"({"f32":1e39})", "f32: 1e+39 is out of range for float"},
        BadJson{"primitives_t", R"({"f64":"fast"})", R"(f64: expected a number (double), got "fast")"},
        BadJson{"primitives_t", R"({"f64":[1]})", "f64: expected a number (double), got [1]"},
        BadJson{"nested_t", R"({"prims":3})",
                "prims: expected an object (schematest.primitives_t), got 3"},
        BadJson{"nested_t", "[]",
                "schematest.nested_t: expected an object (schematest.nested_t), got []"},
        BadJson{"nested_t", R"({"npoints":2,"path":[{}]})",
                "npoints: 2 disagrees with the 1 elements of path"},
        BadJson{"nested_t", R"({"npoints":2})",
                "path: missing, but its size says it has elements (npoints = 2); give the array "
                "or leave its size out"},
        BadJson{"nested_t", R"({"npoints":-1})", "npoints: an array size must be >= 0, got -1"},
        BadJson{"nested_t", R"({"path":[{}, null]})",
                "path[1]: expected an object (schematest.geo.point_t), got null"},
        BadJson{"arrays_t", R"({"var_n":[1],"m":[[1,2],[3],[4]]})",
                "m[0]: 2 elements, but var_n has 1 (both sized by n)"},
        BadJson{"arrays_t", R"({"var_n":[1,2],"also_n":[1]})",
                "also_n: 1 elements, but var_n has 2 (both sized by n)"},
        BadJson{"arrays_t", R"({"fixed3":[1,2]})", "fixed3: expected 3 elements, got 2"},
        BadJson{"arrays_t", R"({"grid":[[1,2,3],[1,2]]})", "grid[1]: expected 3 elements, got 2"},
        BadJson{"arrays_t", R"({"grid":[1,2]})", "grid[0]: expected an array of 3, got 1"},
        BadJson{"arrays_t", R"({"m":[[1],[2]]})", "m: expected 3 elements, got 2"},
        BadJson{"arrays_t", R"({"blob":"!!!"})",
                "blob: expected an array of bytes or a base64 string, got a string that is not "
                "base64"},
        BadJson{"arrays_t", R"({"blob":[1,null]})", "blob[1]: expected an integer (byte), got null"},
        BadJson{"arrays_t", R"({"blob":{"a":1}})",
                R"(blob: expected an array (sized by nb) or a base64 string, got {"a":1})"},
        BadJson{"arrays_t", R"({"names":"x"})", R"(names: expected an array (sized by nstr), got "x")"},
        BadJson{"arrays_t", R"({"table":[[1,2],[1,2,3]]})",
                "table[1]: 3 elements, but table has 2 (both sized by cols)"},
        BadJson{"arrays_t", R"({"image":"AAAA"})",
                R"(image: expected an array (sized by rows), got "AAAA")"}));

TEST(LcmSchemaEncode, SizeMemberRangeIsChecked) {
  try {
    ours("arrays_t", json{{"blob", std::vector<int>(128, 0)}});
    FAIL();
  } catch (const EncodeError& e) {
    EXPECT_STREQ(e.what(), "blob: 128 elements do not fit in its size member nb (int8_t)");
  }
  EXPECT_NO_THROW(ours("arrays_t", json{{"blob", std::vector<int>(127, 0)}}));
}

TEST(LcmSchemaEncode, UnknownTypeIsALookupError) {
  EXPECT_THROW(ours("nothing_here_t", json::object()), LookupError);
}

}  // namespace
}  // namespace hibre::lcmschema
