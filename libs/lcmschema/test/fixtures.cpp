#include "fixtures.hpp"

namespace hibre::lcmschema::test {

using nlohmann::json;

schematest::primitives_t some_primitives() {
  schematest::primitives_t p{};
  p.i8 = -5;
  p.i16 = -300;
  p.i32 = 70000;
  p.i64 = -(int64_t{1} << 40);
  p.f32 = 0.1f;
  p.f64 = -2.5e-300;
  p.text = "h\xC3\xA9llo \"q\"";
  p.flag = 1;
  p.raw = 200;
  return p;
}

const json kSomePrimitives = {{"i8", -5},           {"i16", -300},
                              {"i32", 70000},       {"i64", -(int64_t{1} << 40)},
                              {"f32", 0.1},         {"f64", -2.5e-300},
                              {"text", "h\xC3\xA9llo \"q\""}, {"flag", true},
                              {"raw", 200}};

schematest::arrays_t some_arrays() {
  schematest::arrays_t a{};
  a.n = 2;
  a.rows = 2;
  a.cols = 3;
  a.nb = 3;
  a.nstr = 2;
  a.fixed3[0] = 1.5;
  a.fixed3[1] = -2;
  a.fixed3[2] = 1e300;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) a.grid[i][j] = static_cast<float>(i * 3 + j) / 4;
  a.var_n = {7, -7};
  a.m = {{1, 2}, {3, 4}, {5, 6}};
  a.table = {{1, 2, 3}, {-1, -2, -3}};
  a.blob = {0, 128, 255};
  a.image = {{1, 2, 3}, {4, 5, 6}};
  a.names = {"", "two"};
  a.flags[1] = 1;
  a.flags[3] = 1;
  a.cube = {{{1, 2}, {3, 4}}, {{5, 6}, {7, INT64_MIN}}};
  a.also_n = {0.25, -0.5};
  a.fixed_too[0] = 9;
  a.fixed_too[1] = 10;
  return a;
}

json some_arrays_json() {
  return {{"fixed3", {1.5, -2, 1e300}},
          {"grid", {{0, 0.25, 0.5}, {0.75, 1, 1.25}}},
          {"var_n", {7, -7}},
          {"m", {{1, 2}, {3, 4}, {5, 6}}},
          {"table", {{1, 2, 3}, {-1, -2, -3}}},
          {"blob", {0, 128, 255}},
          {"image", {{1, 2, 3}, {4, 5, 6}}},
          {"names", json::array({"", "two"})},
          {"flags", {false, true, false, true}},
          {"cube", {{{1, 2}, {3, 4}}, {{5, 6}, {7, INT64_MIN}}}},
          {"also_n", {0.25, -0.5}},
          {"fixed_too", {9, 10}}};
}

}  // namespace hibre::lcmschema::test
