// Round trips through lcm-gen's C++ for every type it generated (hibre's
// lcmtypes and the test types): random JSON -> our bytes -> C++ decode -> C++
// encode must give the same bytes, and our decode of those must give the JSON.
#include <gtest/gtest.h>

#include <functional>
#include <optional>

#include "fixtures.hpp"
#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "random_value.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

using nlohmann::json;
using Bytes = std::vector<uint8_t>;

// C++ decode then encode; nullopt when the C++ decoder refuses the bytes or
// does not read all of them.
template <class T>
std::optional<Bytes> cpp_reencode(const Bytes& in) {
  T msg{};
  if (msg.decode(in.data(), 0, static_cast<int>(in.size())) != static_cast<int>(in.size()))
    return std::nullopt;
  return test::cpp_encode(msg);
}

struct CppType {
  const char* name;
  std::function<std::optional<Bytes>(const Bytes&)> reencode;
};

std::vector<CppType> cpp_types() {
  std::vector<CppType> all;
#define HIBRE_ENTRY(T, NAME) all.push_back({NAME, &cpp_reencode<T>});
  HIBRE_SCHEMA_TEST_TYPES(HIBRE_ENTRY)
#undef HIBRE_ENTRY
  return all;
}

// The value without the size members the encoder can derive: those that
// size the first dimension of an array. (An inner one, like `cols` of
// `table[rows][cols]`, cannot be seen when there are no rows.)
json without_size_members(const StructType& t, json value) {
  for (const auto& m : t.members) {
    if (!m.dims.empty() && m.dims[0].variable)
      value.erase(t.members[static_cast<size_t>(m.dims[0].size_member)].name);
  }
  return value;
}

TEST(LcmSchemaRoundTrip, RandomValuesOfEveryGeneratedTypeThroughCpp) {
  const Registry& registry = test::test_registry();
  DecodeOptions integers;  // compare byte arrays as the generator makes them
  integers.base64_from = SIZE_MAX;
  std::mt19937_64 rng(20261212);
  size_t checked = 0;
  for (const auto& cpp : cpp_types()) {
    SCOPED_TRACE(cpp.name);
    const StructType& type = registry.get(cpp.name);
    for (int i = 0; i < 40; ++i) {
      const json value = test::random_value(type, rng);
      SCOPED_TRACE(value.dump());
      const Bytes ours = encode(type, value);
      const auto theirs = cpp.reencode(ours);
      ASSERT_TRUE(theirs.has_value()) << "lcm-gen's decoder refused our encoding";
      ASSERT_EQ(*theirs, ours);
      EXPECT_EQ(decode(type, *theirs, integers), value);
      EXPECT_EQ(encode(type, without_size_members(type, value)), ours);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 40u * HIBRE_SCHEMA_TEST_TYPE_COUNT);
}

TEST(LcmSchemaRoundTrip, ZeroValueIsWhatCppDefaultConstructs) {
  const Registry& registry = test::test_registry();
  for (const auto& cpp : cpp_types()) {
    const StructType& type = registry.get(cpp.name);
    const Bytes zeros = encode(type, zero_value(type));
    const auto theirs = cpp.reencode(zeros);
    ASSERT_TRUE(theirs.has_value()) << cpp.name;
    EXPECT_EQ(*theirs, zeros) << cpp.name;
  }
  EXPECT_EQ(zero_value(registry.get("schematest.geo.point_t")),
            (json{{"x", 0.0}, {"y", 0.0}, {"z", 0.0}}));
}

TEST(LcmSchemaRoundTrip, LongByteArraysAsBase64) {
  const Registry& registry = test::test_registry();
  const StructType& request = registry.get("hibre.request_t");
  Bytes payload(1000);
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<uint8_t>(i * 7);
  json value = {{"service", "Move"}, {"payload", payload}};
  const Bytes bytes = encode(request, value);
  const json decoded = decode(request, bytes);  // 1000 >= the default base64_from
  ASSERT_TRUE(decoded["payload"].is_string());
  EXPECT_EQ(decoded["payload_size"], 1000);
  EXPECT_EQ(encode(request, decoded), bytes);
  hibre::request_t cpp;
  ASSERT_EQ(cpp.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  EXPECT_EQ(cpp.payload, payload);
}

}  // namespace
}  // namespace hibre::lcmschema
