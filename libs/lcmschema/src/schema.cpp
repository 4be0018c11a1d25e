#include "hibre/lcmschema/schema.hpp"

#include <array>
#include <sstream>

namespace hibre::lcmschema {

namespace {
struct KindInfo {
  Kind kind;
  const char* name;
  int wire_size;
};
constexpr std::array<KindInfo, 10> kKinds = {{
    {Kind::Int8, "int8_t", 1},
    {Kind::Int16, "int16_t", 2},
    {Kind::Int32, "int32_t", 4},
    {Kind::Int64, "int64_t", 8},
    {Kind::Float, "float", 4},
    {Kind::Double, "double", 8},
    {Kind::String, "string", 0},
    {Kind::Boolean, "boolean", 1},
    {Kind::Byte, "byte", 1},
    {Kind::Struct, "struct", 0},
}};
}  // namespace

const char* kind_name(Kind kind) { return kKinds[static_cast<size_t>(kind)].name; }

int wire_size(Kind kind) { return kKinds[static_cast<size_t>(kind)].wire_size; }

std::optional<Kind> primitive_kind(std::string_view name) {
  for (const auto& k : kKinds) {
    if (k.kind != Kind::Struct && name == k.name) return k.kind;
  }
  return std::nullopt;
}

bool is_integer(Kind kind) {
  return kind == Kind::Int8 || kind == Kind::Int16 || kind == Kind::Int32 || kind == Kind::Int64;
}

const Member* StructType::member(std::string_view member_name) const {
  const int i = member_index(member_name);
  return i < 0 ? nullptr : &members[static_cast<size_t>(i)];
}

int StructType::member_index(std::string_view member_name) const {
  for (size_t i = 0; i < members.size(); ++i) {
    if (members[i].name == member_name) return static_cast<int>(i);
  }
  return -1;
}

const Constant* StructType::constant(std::string_view constant_name) const {
  for (const auto& c : constants) {
    if (c.name == constant_name) return &c;
  }
  return nullptr;
}

std::string describe(const StructType& type) {
  std::ostringstream out;
  out << "struct " << type.full_name << "\n{\n";
  for (const auto& c : type.constants) {
    out << "  const " << kind_name(c.kind) << " " << c.name << " = " << c.text << ";\n";
  }
  for (const auto& m : type.members) {
    out << "  " << m.type_name << " " << m.name;
    for (const auto& d : m.dims) out << "[" << d.size_text << "]";
    out << ";\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace hibre::lcmschema
