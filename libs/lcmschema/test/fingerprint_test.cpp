// Fingerprints against lcm-gen: T::getHash() of its C++ output for every
// type in lcmtypes/ and test/lcm/, and the base hash it writes into
// _computeHash; recursion against the formula of LCM's type reference.
#include "hibre/lcmschema/fingerprint.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "hibre/lcmschema/parser.hpp"
#include "hibre/lcmschema/registry.hpp"
#include "test_registry.hpp"
#include "type_table.hpp"

namespace hibre::lcmschema {
namespace {

struct Generated {
  std::string name;
  int64_t hash;
};

std::vector<Generated> generated_types() {
  std::vector<Generated> all;
#define HIBRE_ENTRY(T, NAME) all.push_back({NAME, T::getHash()});
  HIBRE_SCHEMA_TEST_TYPES(HIBRE_ENTRY)
#undef HIBRE_ENTRY
  return all;
}

// The base hash lcm-gen computed, as it writes it into the generated header:
// `uint64_t hash = 0x...LL`.
std::optional<uint64_t> base_hash_in_header(const std::string& full_name) {
  std::string rel = full_name;
  std::replace(rel.begin(), rel.end(), '.', '/');
  std::istringstream dirs(HIBRE_SCHEMA_TEST_GEN_DIRS);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::string text;
    try {
      text = test::read_file(dir + "/" + rel + ".hpp");
    } catch (const std::runtime_error&) {
      continue;
    }
    // (Not std::regex: GCC 12 warns inside it in sanitizer builds.)
    const std::string marker = "uint64_t hash = 0x";
    const size_t at = text.find(marker);
    if (at != std::string::npos && text.compare(at + marker.size() + 16, 2, "LL") == 0)
      return std::stoull(text.substr(at + marker.size(), 16), nullptr, 16);
  }
  return std::nullopt;
}

TEST(LcmSchemaFingerprint, EqualsGetHashOfLcmGenCppForEveryType) {
  const Registry& registry = test::test_registry();
  const auto generated = generated_types();
  ASSERT_EQ(generated.size(), static_cast<size_t>(HIBRE_SCHEMA_TEST_TYPE_COUNT));
  std::set<std::string> seen;
  for (const auto& g : generated) {
    SCOPED_TRACE(g.name);
    const StructType* t = registry.find(g.name);
    ASSERT_NE(t, nullptr) << "lcm-gen generated a type the registry does not know";
    EXPECT_EQ(t->fingerprint, g.hash);
    const auto header_base = base_hash_in_header(g.name);
    ASSERT_TRUE(header_base.has_value());
    EXPECT_EQ(static_cast<uint64_t>(t->base_hash), *header_base);
    seen.insert(g.name);
  }
  // And the other way: the registry invents no type lcm-gen did not generate.
  for (const StructType* t : registry.types()) EXPECT_EQ(seen.count(t->full_name), 1u) << t->full_name;
  EXPECT_GE(seen.count("hibre.request_t"), 1u);
  EXPECT_GE(seen.count("schematest.tree_t"), 1u);  // recursive: the guard of _computeHash
}

TEST(LcmSchemaFingerprint, NamesOfStructsDoNotCountButMemberNamesAndShapesDo) {
  const Registry r = test::registry_of({{"a.lcm", R"(
package p;
struct one_t { int32_t n; double v[n]; }
struct two_t { int32_t n; double v[n]; }          // same shape, other name
struct three_t { int32_t n; double w[n]; }        // other member name
struct four_t { int32_t n; float v[n]; }          // other primitive
struct five_t { int32_t n; double v[n][1]; }      // other dimensions
struct six_t { const int32_t N = 3; int32_t n; double v[n]; }  // constants do not count
struct hold_one_t { one_t x; }
struct hold_two_t { two_t x; }
)"}});
  const auto fp = [&](const char* name) { return r.get(name).fingerprint; };
  EXPECT_EQ(fp("one_t"), fp("two_t"));
  EXPECT_EQ(fp("one_t"), fp("six_t"));
  EXPECT_NE(fp("one_t"), fp("three_t"));
  EXPECT_NE(fp("one_t"), fp("four_t"));
  EXPECT_NE(fp("one_t"), fp("five_t"));
  EXPECT_EQ(fp("hold_one_t"), fp("hold_two_t"));
  EXPECT_EQ(r.by_fingerprint(fp("one_t")).size(), 3u);
}

TEST(LcmSchemaFingerprint, ConstArraySizeHashesAsItsValueText) {
  // lcm-gen 1.5 accepts a const as array size and hashes its value text.
  const auto with_const = parse_lcm("struct a_t { const int32_t N = 0x4; double v[N]; }", "a.lcm");
  const auto with_literal = parse_lcm("struct a_t { double v[0x4]; }", "b.lcm");
  const auto with_decimal = parse_lcm("struct a_t { double v[4]; }", "c.lcm");
  EXPECT_EQ(with_const[0].base_hash, with_literal[0].base_hash);
  EXPECT_NE(with_literal[0].base_hash, with_decimal[0].base_hash);  // the text, not the value
}

uint64_t rotate(uint64_t v) { return (v << 1) + ((v >> 63) & 1); }

TEST(LcmSchemaFingerprint, MutualRecursionFollowsTheTypeReferenceFormula) {
  // LCM's type reference: A contains B and C, B contains A, C contains B;
  // A() = R(K_A + R(K_B) + R(K_C + R(K_B))) where a type already on the path
  // counts 0. Variable arrays keep the sizes finite; they change only K.
  const Registry r = test::registry_of({{"abc.lcm", R"(
struct a_t { int32_t nb; b_t b[nb]; c_t c; }
struct b_t { int32_t na; a_t a[na]; }
struct c_t { b_t b; }
)"}});
  const auto K = [&](const char* name) { return static_cast<uint64_t>(r.get(name).base_hash); };
  const uint64_t A = rotate(K("a_t") + rotate(K("b_t")) + rotate(K("c_t") + rotate(K("b_t"))));
  const uint64_t B = rotate(K("b_t") + rotate(K("a_t") + rotate(K("c_t"))));
  const uint64_t C = rotate(K("c_t") + rotate(K("b_t") + rotate(K("a_t"))));
  EXPECT_EQ(static_cast<uint64_t>(r.get("a_t").fingerprint), A);
  EXPECT_EQ(static_cast<uint64_t>(r.get("b_t").fingerprint), B);
  EXPECT_EQ(static_cast<uint64_t>(r.get("c_t").fingerprint), C);
  EXPECT_NE(B, C);  // what the rotation is for
}

TEST(LcmSchemaFingerprint, BaseHashOfAnEmptyStructIsTheSeed) {
  // lcm_struct_hash starts from 0x12345678 and folds in members only.
  EXPECT_EQ(parse_lcm("struct e_t { }", "e.lcm")[0].base_hash, 0x12345678);
}

}  // namespace
}  // namespace hibre::lcmschema
