#pragma once
// The data model of an LCM type definition, as the parser produces it and the
// codec walks it. Plain data: a Registry fills in the links between types
// (Member::struct_type) and the fingerprints.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hibre::lcmschema {

// The primitive types of the LCM type language, plus Struct for a member whose
// type is another struct.
enum class Kind : uint8_t { Int8, Int16, Int32, Int64, Float, Double, String, Boolean, Byte, Struct };

// "int8_t", "double", ... ("struct" for Kind::Struct).
const char* kind_name(Kind kind);
// The primitive kind named `name`, or nullopt when it is not a primitive.
std::optional<Kind> primitive_kind(std::string_view name);
bool is_integer(Kind kind);  // int8_t .. int64_t: the types allowed as array sizes
// Bytes on the wire of a primitive of fixed size (0 for String and Struct).
int wire_size(Kind kind);

struct StructType;

// One dimension of an array member: `[3]`, `[N]` with N a const, or `[n]`
// with n an earlier integer member.
struct Dimension {
  bool variable = false;
  int64_t fixed_size = 0;     // when !variable
  int size_member = -1;       // when variable: index of the size member in StructType::members
  // As lcm-gen hashes it: the literal as written ("3", "0x10"), the const's
  // value text for a const name, or the size member's name.
  std::string size_text;
};

struct Member {
  std::string name;
  Kind kind = Kind::Int32;
  // For Kind::Struct: the fully qualified name ("pkg.name_t", or "name_t" in
  // no package) as lcm-gen resolves it; for a primitive, its name.
  std::string type_name;
  const StructType* struct_type = nullptr;  // for Kind::Struct, set by Registry
  std::vector<Dimension> dims;              // empty: a scalar
  int line = 0;
};

struct Constant {
  std::string name;
  Kind kind = Kind::Int32;             // an integer kind, Float or Double
  std::string text;                    // the value as written
  std::variant<int64_t, double> value;
  int line = 0;
};

struct StructType {
  std::string package;    // "" when the file has no package directive
  std::string name;       // short name, e.g. "request_t"
  std::string full_name;  // "hibre.request_t"
  std::string file;       // where it was declared, for messages
  int line = 0;
  std::vector<Member> members;
  std::vector<Constant> constants;
  int64_t base_hash = 0;    // lcm-gen's lcm_struct_hash (names, primitive types, dimensions)
  int64_t fingerprint = 0;  // T::getHash(): base hashes of the nested types folded in (Registry)
  // Fewest bytes an encoding can take (fingerprint excluded); lets the decoder
  // refuse an array size larger than what is left before allocating it.
  int64_t min_encoded_size = 0;  // set by Registry

  const Member* member(std::string_view member_name) const;
  int member_index(std::string_view member_name) const;  // -1 when absent
  const Constant* constant(std::string_view constant_name) const;
};

// The declaration as LCM text ("struct hibre.x_t { ... }"), for `hibre list`
// and error messages.
std::string describe(const StructType& type);

}  // namespace hibre::lcmschema
