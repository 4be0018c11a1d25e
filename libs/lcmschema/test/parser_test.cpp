// The parser against the LCM type language: what it accepts, what it builds,
// and that every rejection names the file, the line and the problem.
#include "hibre/lcmschema/parser.hpp"

#include <gtest/gtest.h>

#include "hibre/lcmschema/error.hpp"

namespace hibre::lcmschema {
namespace {

StructType parse_one(const std::string& text) {
  auto all = parse_lcm(text, "t.lcm");
  EXPECT_EQ(all.size(), 1u);
  return all.at(0);
}

TEST(LcmSchemaParser, PrimitivesConstantsAndComments) {
  const auto s = parse_one(R"(// file comment
package demo.sub;
/* struct comment
 * on two lines */
struct thing_t
{
  const int8_t  LOW = -128, HIGH = 0x7f;   // two on a line, hex
  const float   RATE = 2.5e-3;
  const double  BIG = -1.5E2;
  int8_t a; int16_t b; int32_t c; int64_t d;
  float e; double /* inline */ f;
  string g; boolean h; byte i;
}
)");
  EXPECT_EQ(s.package, "demo.sub");
  EXPECT_EQ(s.name, "thing_t");
  EXPECT_EQ(s.full_name, "demo.sub.thing_t");
  EXPECT_EQ(s.line, 5);
  ASSERT_EQ(s.constants.size(), 4u);
  EXPECT_EQ(std::get<int64_t>(s.constants[0].value), -128);
  EXPECT_EQ(std::get<int64_t>(s.constants[1].value), 127);
  EXPECT_EQ(s.constants[1].text, "0x7f");
  EXPECT_EQ(s.constants[2].kind, Kind::Float);
  EXPECT_DOUBLE_EQ(std::get<double>(s.constants[2].value), 2.5e-3);
  EXPECT_DOUBLE_EQ(std::get<double>(s.constants[3].value), -150.0);
  const Kind kinds[] = {Kind::Int8,  Kind::Int16,  Kind::Int32,   Kind::Int64, Kind::Float,
                        Kind::Double, Kind::String, Kind::Boolean, Kind::Byte};
  ASSERT_EQ(s.members.size(), 9u);
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(s.members[i].kind, kinds[i]) << i;
    EXPECT_EQ(s.members[i].type_name, kind_name(kinds[i]));
    EXPECT_EQ(s.members[i].name, std::string(1, static_cast<char>('a' + i)));
    EXPECT_TRUE(s.members[i].dims.empty());
  }
  EXPECT_EQ(s.members[0].line, 10);
  EXPECT_EQ(s.members[8].line, 12);
}

TEST(LcmSchemaParser, ArraysOfEveryShape) {
  const auto s = parse_one(R"(package p;
struct a_t {
  const int16_t N = 4;
  int32_t n;
  int8_t k, row[k];          // a size member used on its own line
  double m[3][n], v[0x10];
  float  w[N];
  point_t pts[n][2];
  other.point_t q;
})");
  const Member& row = *s.member("row");
  ASSERT_EQ(row.dims.size(), 1u);
  EXPECT_TRUE(row.dims[0].variable);
  EXPECT_EQ(row.dims[0].size_member, s.member_index("k"));
  EXPECT_EQ(row.dims[0].size_text, "k");
  const Member& m = *s.member("m");
  ASSERT_EQ(m.dims.size(), 2u);
  EXPECT_FALSE(m.dims[0].variable);
  EXPECT_EQ(m.dims[0].fixed_size, 3);
  EXPECT_TRUE(m.dims[1].variable);
  EXPECT_EQ(m.dims[1].size_member, 0);
  EXPECT_EQ(s.member("v")->dims[0].fixed_size, 16);
  EXPECT_EQ(s.member("v")->dims[0].size_text, "0x10");  // hashed as written
  const Member& w = *s.member("w");
  EXPECT_FALSE(w.dims[0].variable);
  EXPECT_EQ(w.dims[0].fixed_size, 4);
  EXPECT_EQ(w.dims[0].size_text, "4");  // a const size hashes as its value text
  EXPECT_EQ(s.member("pts")->kind, Kind::Struct);
  EXPECT_EQ(s.member("pts")->type_name, "p.point_t");  // short name: this package
  EXPECT_EQ(s.member("q")->type_name, "other.point_t");
}

TEST(LcmSchemaParser, PackagesAndQualifiedStructNames) {
  const auto all = parse_lcm(R"(
struct none_t { point_t p; }
package one;
struct a_t { }
struct two.b_t { point_t p; }
package three;
struct c_t { }
)",
                             "t.lcm");
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].full_name, "none_t");
  EXPECT_EQ(all[0].members[0].type_name, "point_t");
  EXPECT_EQ(all[1].full_name, "one.a_t");
  EXPECT_EQ(all[2].full_name, "two.b_t");
  EXPECT_EQ(all[2].package, "two");
  EXPECT_EQ(all[2].members[0].type_name, "one.point_t");  // lcm-gen uses the package directive
  EXPECT_EQ(all[3].full_name, "three.c_t");
}

struct BadCase {
  const char* text;
  int line;
  const char* message;
};

class LcmSchemaParserRejects : public ::testing::TestWithParam<BadCase> {};

TEST_P(LcmSchemaParserRejects, NamingFileLineAndProblem) {
  const BadCase& c = GetParam();
  try {
    parse_lcm(c.text, "bad.lcm");
    FAIL() << "accepted: " << c.text;
  } catch (const SchemaError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.lcm:" + std::to_string(c.line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LcmSchemaParserRejects,
    ::testing::Values(
        BadCase{"struct a_t {\n int32_t x\n}", 3, "expected ';' after a member declaration, got '}'"},
        BadCase{"struct a_t { double v[n]; int32_t n; }", 1, "unknown array size 'n'"},
        BadCase{"struct a_t { double n; int32_t v[n]; }", 1, "must be a scalar integer member"},
        BadCase{"struct a_t { int32_t n[2]; int32_t v[n]; }", 1, "must be a scalar integer"},
        BadCase{"struct a_t { int32_t v[0]; }", 1, "must be in 1..2^31-1"},
        BadCase{"struct a_t { int32_t v[-1]; }", 1, "must be in 1..2^31-1"},
        BadCase{"struct a_t { int32_t v[2.5]; }", 1, "is not an integer"},
        BadCase{"struct a_t { int32_t v[]; }", 1, "expected an array size for array v, got ']'"},
        BadCase{"struct a_t { int32_t v[3; }", 1, "expected ']'"},
        BadCase{"struct a_t {\n int32_t x,\n x; }", 3, "duplicate name 'x'"},
        BadCase{"struct a_t { const int32_t X = 1; int32_t X; }", 1, "duplicate name 'X'"},
        BadCase{"struct a_t { const string S = 1; }", 1, "invalid type for const: 'string'"},
        BadCase{"struct a_t { const int8_t X = 128; }", 1, "out of range for constant X (int8_t)"},
        BadCase{"struct a_t { const int64_t X = 9223372036854775808; }", 1, "expected an integer"},
        BadCase{"struct a_t { const int32_t X = 1.5; }", 1, "expected an integer value"},
        BadCase{"struct a_t { const float X = 1e39; }", 1, "out of range for constant X (float)"},
        BadCase{"struct a_t { const double X = abc; }", 1, "expected a number"},
        BadCase{"struct a_t { const double X 1; }", 1, "expected '=' after constant X"},
        BadCase{"struct a_t { const int32_t N = 0; double v[N]; }", 1, "must be in 1..2^31-1"},
        BadCase{"struct a_t { const double N = 2; double v[N]; }", 1, "must be an integer const"},
        BadCase{"package p;\n\nenum e_t { A, B }", 3, "enum declarations are not supported"},
        BadCase{"package ;", 1, "expected a package name"},
        BadCase{"package a..b;", 1, "expected a package name"},
        BadCase{"struct { }", 1, "expected a struct name"},
        BadCase{"struct a_t int32_t x; }", 1, "expected '{'"},
        BadCase{"struct a_t {\n int32_t x;\n", 3, "end of file inside struct a_t"},
        BadCase{"struct a_t {\n /* never closed\n\n", 2, "unterminated /* comment"},
        BadCase{"struct a_t { int32_t x; } ;", 1, "expected 'package' or 'struct', got ';'"},
        BadCase{"int32_t x;", 1, "expected 'package' or 'struct', got 'int32_t'"},
        BadCase{"struct a_t { int32_t 9x; }", 1, "expected a member name, got '9x'"},
        BadCase{"struct a_t { int32_t a.b; }", 1, "expected a member name, got 'a.b'"},
        BadCase{"struct a_t { int32_t x @; }", 1, "unexpected character '@'"},
        BadCase{"struct a_t { int32_t x; }\n struct a_t { }", 2, "already declared at line 1"},
        BadCase{"struct a_t { struct b_t { } }", 1, "nested struct declarations"},
        BadCase{"struct a_t { 3 x; }", 1, "expected a member type"},
        BadCase{"struct a_t { pkg..t x; }", 1, "invalid type name 'pkg..t'"}));

}  // namespace
}  // namespace hibre::lcmschema
