#pragma once
// Parser of the LCM type language (what lcm-gen reads): `package`, `struct`
// with members of primitive or struct types, fixed and variable-size
// multi-dimensional arrays, `const` declarations, // and /* */ comments.
#include <string>
#include <string_view>
#include <vector>

#include "hibre/lcmschema/schema.hpp"

namespace hibre::lcmschema {

// Every struct declared in `text`, in order, with base_hash computed. Member
// struct types are named (Member::type_name, fully qualified the way lcm-gen
// qualifies them) but not linked: a Registry links them and computes the
// fingerprints. Throws SchemaError "file:line: what" on anything lcm-gen
// would reject within one file. `enum` declarations are refused: lcm-gen
// emits no C++ for them.
//
// Beyond lcm-gen 1.3.1 (and like lcm-gen 1.5) an array size may name an
// integer const of the struct: `const int32_t N = 4; double v[N];`.
std::vector<StructType> parse_lcm(std::string_view text, const std::string& file);

}  // namespace hibre::lcmschema
