#include "hibre/lcmschema/fingerprint.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <vector>

namespace hibre::lcmschema {

namespace {

// lcmgen.c hash_update: v = ((v << 8) ^ (v >> 55)) + c, on int64_t with an
// arithmetic right shift and c a (signed) char. Done on uint64_t where C
// relies on wrap-around, so that no signed overflow happens here.
int64_t hash_update(int64_t v, char c) {
  const uint64_t shifted_left = static_cast<uint64_t>(v) << 8;
  const uint64_t shifted_right = static_cast<uint64_t>(v >> 55);  // arithmetic, as in lcm-gen
  const uint64_t sum =
      (shifted_left ^ shifted_right) + static_cast<uint64_t>(static_cast<int64_t>(c));
  return static_cast<int64_t>(sum);
}

// lcmgen.c hash_string_update: the length (as a char), then each character.
int64_t hash_string_update(int64_t v, const std::string& s) {
  v = hash_update(v, static_cast<char>(s.size()));
  for (char c : s) v = hash_update(v, c);
  return v;
}

// lcmgen.h: typedef enum { LCM_CONST, LCM_VAR } lcm_dimension_mode_t;
constexpr char kModeConst = 0;
constexpr char kModeVar = 1;

uint64_t compute_hash(const StructType& type, std::vector<const StructType*>& path) {
  if (std::find(path.begin(), path.end(), &type) != path.end()) return 0;
  path.push_back(&type);
  uint64_t hash = static_cast<uint64_t>(type.base_hash);
  for (const auto& m : type.members) {
    if (m.kind != Kind::Struct) continue;
    assert(m.struct_type != nullptr && "fingerprint() needs linked struct types");
    hash += compute_hash(*m.struct_type, path);
  }
  path.pop_back();
  return (hash << 1) + ((hash >> 63) & 1);
}

}  // namespace

int64_t base_hash(const StructType& type) {
  int64_t v = 0x12345678;
  for (const auto& m : type.members) {
    v = hash_string_update(v, m.name);
    if (m.kind != Kind::Struct) v = hash_string_update(v, m.type_name);
    v = hash_update(v, static_cast<char>(m.dims.size()));
    for (const auto& d : m.dims) {
      v = hash_update(v, d.variable ? kModeVar : kModeConst);
      v = hash_string_update(v, d.size_text);
    }
  }
  return v;
}

int64_t fingerprint(const StructType& type) {
  // Cost: the size of the type's expanded member tree, like the generated
  // code's; fine for any real message set.
  std::vector<const StructType*> path;
  return static_cast<int64_t>(compute_hash(type, path));
}

}  // namespace hibre::lcmschema
