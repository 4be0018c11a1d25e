// The registry: hibre's types by full and short name and by fingerprint,
// linking across sources, and errors that say where and what.
#include "hibre/lcmschema/registry.hpp"

#include <gtest/gtest.h>

#include "hibre/lcmschema/error.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

std::string schema_error(const std::vector<lcmdefs::Source>& sources) {
  try {
    Registry r(sources);
  } catch (const SchemaError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LcmSchemaRegistry, HoldsEveryLcmtypesFile) {
  const Registry r = Registry::hibre();
  size_t hibre_types = 0;
  for (const StructType* t : r.types()) hibre_types += t->package == "hibre";
  EXPECT_EQ(hibre_types, r.types().size());
  EXPECT_GE(hibre_types, lcmdefs::all().size());  // at least one struct per file
  for (const auto& source : lcmdefs::all()) {
    bool declared_here = false;
    for (const StructType* t : r.types()) declared_here = declared_here || t->file == source.file;
    EXPECT_TRUE(declared_here) << source.file;
  }
}

TEST(LcmSchemaRegistry, FindsByFullOrShortNameAndByFingerprint) {
  const Registry& r = test::test_registry();
  const StructType& request = r.get("hibre.request_t");
  EXPECT_EQ(&r.get("request_t"), &request);
  EXPECT_EQ(request.member("header")->struct_type, &r.get("hibre.request_header_t"));
  EXPECT_EQ(r.find("hibre.nothing_t"), nullptr);
  const auto found = r.by_fingerprint(request.fingerprint);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], &request);
  EXPECT_TRUE(r.by_fingerprint(request.fingerprint ^ 1).empty());
  EXPECT_EQ(r.get("point_t").full_name, "schematest.geo.point_t");
  EXPECT_EQ(r.get("nopkg_t").full_name, "nopkg_t");
}

TEST(LcmSchemaRegistry, UnknownOrAmbiguousNamesAreLookupErrors) {
  const Registry r = test::registry_of({{"a.lcm", "package a; struct x_t { } struct request_x_t { }"},
                    {"b.lcm", "package b; struct x_t { }"}});
  try {
    r.get("x_t");
    FAIL();
  } catch (const LookupError& e) {
    EXPECT_NE(std::string(e.what()).find("'x_t' is ambiguous: a.x_t, b.x_t"), std::string::npos)
        << e.what();
  }
  try {
    r.get("request");
    FAIL();
  } catch (const LookupError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean a.request_x_t?"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(r.get("a.x_t").package, "a");
}

TEST(LcmSchemaRegistry, LinksTypesAcrossSourcesInAnyOrder) {
  const Registry r = test::registry_of({{"user.lcm", "package p; struct user_t { q.used_t u; used_here_t h; }"},
                    {"used.lcm", "package q; struct used_t { int8_t x; }"},
                    {"here.lcm", "package p; struct used_here_t { double y; }"}});
  EXPECT_EQ(r.get("p.user_t").members[0].struct_type, &r.get("q.used_t"));
  EXPECT_EQ(r.get("p.user_t").members[1].struct_type, &r.get("p.used_here_t"));
  EXPECT_EQ(r.get("p.user_t").min_encoded_size, 1 + 8);
}

TEST(LcmSchemaRegistry, RejectsWithFileAndLine) {
  EXPECT_EQ(schema_error({{"a.lcm", "package p;\nstruct a_t {\n  b_t b;\n}"}}),
            "a.lcm:3: unknown type 'p.b_t' of member a_t.b");
  EXPECT_EQ(schema_error({{"a.lcm", "struct a_t {\n  int x;\n}"}}),
            "a.lcm:2: unknown type 'int' of member a_t.x (did you mean int32_t?)");
  EXPECT_EQ(schema_error({{"a.lcm", "package p; struct a_t { point_t b; }"},
                          {"b.lcm", "package q; struct point_t { }"}}),
            "a.lcm:1: unknown type 'p.point_t' of member a_t.b (did you mean q.point_t?)");
  EXPECT_EQ(schema_error({{"a.lcm", "package p; struct a_t { }"},
                          {"b.lcm", "package p;\n\nstruct a_t { }"}}),
            "b.lcm:3: struct p.a_t already declared at a.lcm:1");
  EXPECT_EQ(schema_error({{"a.lcm", "struct a_t { int8_t n; b_t b[2]; }\nstruct b_t { a_t a; }"}}),
            "a.lcm:2: a_t contains itself with no variable-size array on the way "
            "(a_t.b -> b_t.a): its size would be infinite");
  EXPECT_EQ(schema_error({{"a.lcm", "struct a_t {\n a_t self;\n}"}}),
            "a.lcm:2: a_t contains itself with no variable-size array on the way (a_t.self): "
            "its size would be infinite");
  EXPECT_NE(schema_error({{"bad.lcm", "struct a_t { int32_t x }"}}).find("bad.lcm:1: expected ';'"),
            std::string::npos);
}

TEST(LcmSchemaRegistry, DescribeWritesTheDeclarationBack) {
  const Registry r = test::registry_of({{"d.lcm", R"(package p;
struct d_t {
  const int8_t A = 1, B = 0x2;
  int32_t n;  // comments are not kept
  q.other_t things[n][3];
  string names[n];
}
)"},
                                        {"o.lcm", "package q; struct other_t { }"}});
  EXPECT_EQ(describe(r.get("p.d_t")),
            "struct p.d_t\n{\n  const int8_t A = 1;\n  const int8_t B = 0x2;\n  int32_t n;\n"
            "  q.other_t things[n][3];\n  string names[n];\n}\n");
  // What it writes parses to the same type.
  const Registry again = test::registry_of(
      {{"again.lcm", describe(r.get("p.d_t"))}, {"o.lcm", "package q; struct other_t { }"}});
  EXPECT_EQ(again.get("p.d_t").fingerprint, r.get("p.d_t").fingerprint);
}

TEST(LcmSchemaRegistry, MinimumEncodedSizes) {
  const Registry r = test::registry_of({{"a.lcm", R"(
struct a_t { int8_t a; int16_t b; int32_t c; int64_t d; float e; double f; boolean g; byte h; }
struct b_t { string s; a_t x[2][3]; int32_t n; a_t y[n]; double z[2][n]; }
struct c_t { int32_t n; c_t kids[n]; }
)"}});
  EXPECT_EQ(r.get("a_t").min_encoded_size, 1 + 2 + 4 + 8 + 4 + 8 + 1 + 1);
  EXPECT_EQ(r.get("b_t").min_encoded_size, 5 + 6 * 29 + 4);
  EXPECT_EQ(r.get("c_t").min_encoded_size, 4);
}

}  // namespace
}  // namespace hibre::lcmschema
