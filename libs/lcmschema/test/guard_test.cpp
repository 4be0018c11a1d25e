// The guard in front of lcm-gen's decoder, on the messages of issue 9 and on
// the edges of its rules: sizes, strings, depth, empty elements, limits.
#include "hibre/lcmschema/guard.hpp"

#include <gtest/gtest.h>

#include <climits>

#include "fixtures.hpp"
#include "guard_cases.hpp"
#include "hostile_packets.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

using test::Bytes;
using test::cpp_encode;
using test::put_be;

const StructType& type(const char* name) { return test::test_registry().get(name); }

TEST(LcmGuard, TheDenialOfServicePacketsAreRefused) {
  Bytes request = test::dos_request();
  EXPECT_EQ(request.size(), 44u);
  const Guard guard(type("hibre.request_t"));
  EXPECT_FALSE(guard.accepts(request.data(), request.size()));
  EXPECT_EQ(guard.explain(request.data(), request.size()),
            "hibre.request_t.payload: 2147483647 elements of at least 1 bytes at byte 44, 0 bytes left");

  Bytes frame = test::dos_image();
  const Guard images(type("hibre.image_t"));
  EXPECT_FALSE(images.accepts(frame.data(), frame.size()));
  EXPECT_NE(images.explain(frame.data(), frame.size()).find("hibre.image_t.data: 2147483647 elements"), std::string::npos);

  // The same messages told the truth: accepted, and lcm-gen reads them whole.
  put_be(frame, frame.size() - 4, 4, 0);
  EXPECT_TRUE(images.accepts(frame.data(), frame.size())) << images.explain(frame.data(), frame.size());
  put_be(request, request.size() - 4, 4, 0);
  EXPECT_TRUE(guard.accepts(request.data(), request.size()));
  EXPECT_TRUE(test::cpp_decode<hibre::request_t>(request).whole(request.size()));
}

TEST(LcmGuard, AFullCameraFrameIsOneBoundsCheck) {
  hibre::image_t image{};
  image.width = 640;
  image.height = 480;
  image.format = "gray8";  // its length and bytes: 4 + 6
  image.size = 640 * 480;
  image.data.assign(640 * 480, 77);
  Bytes frame = cpp_encode(image);
  const Guard guard(type("hibre.image_t"));
  EXPECT_TRUE(guard.accepts(frame.data(), frame.size()));
  put_be(frame, 8 + 8 + 4 + 4 + 10, 4, 640 * 480 + 1);  // one pixel more than sent
  EXPECT_EQ(guard.explain(frame.data(), frame.size()),
            "hibre.image_t.data: 307201 elements of at least 1 bytes at byte 38, 307200 bytes left");
  put_be(frame, 8 + 8 + 4 + 4 + 10, 4, 640 * 480 - 1);  // one fewer: a byte left over
  EXPECT_EQ(guard.explain(frame.data(), frame.size()),
            "hibre.image_t: 1 bytes after the end of the message (307237 bytes)");
}

TEST(LcmGuard, StringLengthsBelowOneOrPastTheEnd) {
  // primitives_t: int8 i8, int16 i16, int32 i32, int64 i64, float, double, then text.
  const size_t text_at = 8 + 1 + 2 + 4 + 8 + 4 + 8;
  Bytes prims = cpp_encode(test::some_primitives());
  const Guard guard(type("primitives_t"));
  ASSERT_TRUE(guard.accepts(prims.data(), prims.size()));
  for (const int64_t bad : {int64_t{0}, int64_t{-1}, int64_t{INT32_MIN}}) {
    put_be(prims, text_at, 4, bad);
    EXPECT_EQ(guard.explain(prims.data(), prims.size()),
              "schematest.primitives_t.text: string length " + std::to_string(bad) +
                  " at byte 35 (it counts the final NUL: at least 1)");
    // lcm-gen's own decoder throws on 0 and -1 (it assigns length - 1
    // characters); on INT32_MIN, length - 1 wraps to INT32_MAX and it reads
    // 2 GB past the buffer: not run here.
    if (bad != INT32_MIN) {
      EXPECT_TRUE(test::cpp_decode<schematest::primitives_t>(prims).threw);
    }
  }
  put_be(prims, text_at, 4, INT32_MAX);
  EXPECT_NE(guard.explain(prims.data(), prims.size()).find("schematest.primitives_t.text: string of 2147483647 bytes at byte 39"),
            std::string::npos);
  // A string without its NUL: lcm-gen reads it (it drops the last byte), so
  // the guard does too; the JSON decoder, stricter, refuses it.
  prims = cpp_encode(test::some_primitives());
  prims[text_at + 4 + test::some_primitives().text.size()] = 'x';
  EXPECT_TRUE(guard.accepts(prims.data(), prims.size()));
}

TEST(LcmGuard, NegativeSizesEvenWhereNoElementIsRead) {
  Bytes arrays = cpp_encode(schematest::arrays_t{});  // n at byte 8, rows at 12, cols at 14
  const Guard guard(type("arrays_t"));
  ASSERT_TRUE(guard.accepts(arrays.data(), arrays.size()));
  put_be(arrays, 14, 2, -1);  // no rows: lcm-gen never reads cols, but no encoder writes -1
  EXPECT_EQ(guard.explain(arrays.data(), arrays.size()), "schematest.arrays_t.table: negative array size cols = -1");
  EXPECT_TRUE(test::cpp_decode<schematest::arrays_t>(arrays).whole(arrays.size()));
  put_be(arrays, 14, 2, 0x7fff);  // a huge cols with no rows allocates nothing: accepted
  EXPECT_TRUE(guard.accepts(arrays.data(), arrays.size()));
  put_be(arrays, 8, 4, -5);
  EXPECT_EQ(guard.explain(arrays.data(), arrays.size()), "schematest.arrays_t.var_n: negative array size n = -5");
}

TEST(LcmGuard, ElementsThatTakeNoBytesAreCapped) {
  const Registry r = test::registry_of({{"many.lcm", "struct many_t { int32_t n; empty_t e[n]; }"},
                                         {"empty.lcm", "struct empty_t { }"}});
  const Guard guard(r.get("many_t"));
  Bytes bytes(12, 0);
  put_be(bytes, 0, 8, r.get("many_t").fingerprint);
  put_be(bytes, 8, 4, 65536);
  EXPECT_TRUE(guard.accepts(bytes.data(), bytes.size()));
  put_be(bytes, 8, 4, 65537);
  EXPECT_EQ(guard.explain(bytes.data(), bytes.size()), "many_t.e: more than 65536 array elements that take no bytes");
}

TEST(LcmGuard, DeepRecursionIsRefused) {
  // tree_t: double value; int16_t nchildren; tree_t children[nchildren]; point_t where.
  const auto chain = [](int depth) {
    schematest::tree_t root{};
    schematest::tree_t* node = &root;
    for (int d = 0; d < depth; ++d) {
      node->nchildren = 1;
      node->children.resize(1);
      node = &node->children[0];
    }
    return cpp_encode(root);
  };
  const Guard guard(type("tree_t"));
  // The deepest tree_t's `where` is the 100th nested struct.
  const Bytes hundred = chain(99), deeper = chain(100);
  EXPECT_TRUE(guard.accepts(hundred.data(), hundred.size()));
  EXPECT_NE(guard.explain(deeper.data(), deeper.size()).find("nested deeper than 100 structs"),
            std::string::npos);
}

TEST(LcmGuard, FingerprintTruncationTrailingBytesAndTheSizeLimit) {
  hibre::hw_motors_t m{};
  Bytes b = cpp_encode(m);
  const Guard guard(type("hibre.hw_motors_t"), b.size());
  EXPECT_TRUE(guard.accepts(b.data(), b.size()));
  EXPECT_EQ(guard.explain(b.data(), 7), "hibre.hw_motors_t: message of 7 bytes: no fingerprint");
  EXPECT_NE(guard.explain(b.data(), b.size() - 1).find("double needs 8 bytes at byte 32, 7 left"),
            std::string::npos);
  EXPECT_FALSE(guard.accepts(nullptr, 40));
  b.push_back(0);
  EXPECT_EQ(guard.explain(b.data(), b.size()),
            "hibre.hw_motors_t: message of 41 bytes, more than the 40 a hibre.hw_motors_t may take here");
  const Guard unlimited(type("hibre.hw_motors_t"));
  EXPECT_EQ(unlimited.explain(b.data(), b.size()),
            "hibre.hw_motors_t: 1 bytes after the end of the message (40 bytes)");
  b.pop_back();
  b[0] ^= 1;
  EXPECT_EQ(unlimited.explain(b.data(), b.size()).rfind("hibre.hw_motors_t: fingerprint 0x", 0), 0u);
}

TEST(LcmGuard, LengthFieldsInWireOrder) {
  hibre::request_t r{};
  r.header.client = "cli";
  r.service = "Go";
  r.payload = {1, 2, 3};
  r.payload_size = 3;
  const Bytes b = cpp_encode(r);
  const auto fields = length_fields(type("hibre.request_t"), b.data(), b.size());
  ASSERT_EQ(fields.size(), 3u);
  EXPECT_EQ(fields[0].path, "header.client");
  EXPECT_EQ(fields[0].offset, 8u);
  EXPECT_EQ(fields[0].value, 4);
  EXPECT_TRUE(fields[0].is_string);
  EXPECT_EQ(fields[1].path, "service");
  EXPECT_EQ(fields[1].offset, 8u + 4 + 4 + 8);
  EXPECT_EQ(fields[2].path, "payload_size");
  EXPECT_EQ(fields[2].offset, 8u + 8 + 8 + 7);
  EXPECT_EQ(fields[2].width, 4);
  EXPECT_FALSE(fields[2].is_string);
  EXPECT_TRUE(length_fields(type("hibre.request_t"), b.data(), b.size() - 1).empty());
}

TEST(LcmGuard, LargestEncodings) {
  EXPECT_EQ(max_encoded_size(type("hibre.hw_motors_t")),
            static_cast<size_t>(hibre::hw_motors_t{}.getEncodedSize()));
  // int16_t n: at most 32767 floats.
  EXPECT_EQ(max_encoded_size(type("hibre.hw_laser_t")), size_t{8 + 8 + 3 * 4 + 2 + 32767 * 4});
  EXPECT_EQ(max_encoded_size(type("hibre.request_t")), std::nullopt);  // strings, an int32_t size
  EXPECT_EQ(max_encoded_size(type("tree_t")), std::nullopt);           // recursive
  EXPECT_EQ(max_encoded_size(type("schematest.empty_t")), size_t{8});
}

}  // namespace
}  // namespace hibre::lcmschema
