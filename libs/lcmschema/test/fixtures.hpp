#pragma once
// Values set by hand in lcm-gen's classes, and the same values as JSON: the
// independent side of the encode and decode tests.
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "type_table.hpp"

namespace hibre::lcmschema::test {

template <class T>
std::vector<uint8_t> cpp_encode(const T& msg) {
  std::vector<uint8_t> out(static_cast<size_t>(msg.getEncodedSize()));
  EXPECT_EQ(msg.encode(out.data(), 0, static_cast<int>(out.size())), static_cast<int>(out.size()));
  return out;
}

schematest::primitives_t some_primitives();
extern const nlohmann::json kSomePrimitives;  // every member

schematest::arrays_t some_arrays();
nlohmann::json some_arrays_json();  // every member but the size members (n, rows, cols, nb, nstr)

}  // namespace hibre::lcmschema::test
