#pragma once
// Random JSON values of a schema type, for round trips through lcm-gen's C++.
#include <random>

#include <nlohmann/json.hpp>

#include "hibre/lcmschema/schema.hpp"

namespace hibre::lcmschema::test {

// A complete value (every member, size members consistent with their arrays)
// with values across each type's whole range: extremes, NaN and infinities
// (as "nan", "inf", "-inf"), floats as their shortest decimal, multi-byte
// UTF-8 strings. Variable arrays get 0..3 elements (0 below `depth` 4, so that
// recursive types end).
nlohmann::json random_value(const StructType& type, std::mt19937_64& rng, int depth = 0);

// The shortest decimal that reads back as f, as a double (what the decoder
// prints for a float).
double shortest_float(float f);

}  // namespace hibre::lcmschema::test
