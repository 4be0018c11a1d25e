#pragma once
// LCM fingerprints, computed exactly as lcm-gen and its generated code do.
#include <cstdint>

#include "hibre/lcmschema/schema.hpp"

namespace hibre::lcmschema {

// lcm-gen's lcm_struct_hash: from 0x12345678, folds in each member's name,
// its type name when primitive (never a struct's name, so that renaming a
// type keeps its fingerprint), and its dimensions (mode and size text).
int64_t base_hash(const StructType& type);

// What the generated T::getHash() returns: T::_computeHash(NULL), which adds
// to the base hash the _computeHash of every struct member (once per member,
// in order), a type already on the recursion path counting 0, and rotates
// left by one bit at every level. Needs Member::struct_type linked.
int64_t fingerprint(const StructType& type);

}  // namespace hibre::lcmschema
