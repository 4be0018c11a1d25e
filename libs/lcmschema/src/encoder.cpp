#include "hibre/lcmschema/encoder.hpp"

#include <cfloat>
#include <cmath>

#include "base64.hpp"
#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/error.hpp"
#include "layout.hpp"
#include "path.hpp"
#include "text_util.hpp"
#include "wire.hpp"

namespace hibre::lcmschema {

namespace {

using detail::Path;
using nlohmann::json;

using detail::kMaxDepth;  // deeper nesting only comes from recursive types

std::pair<int64_t, int64_t> integer_range(Kind kind) {
  switch (kind) {
    case Kind::Int8: return {INT8_MIN, INT8_MAX};
    case Kind::Int16: return {INT16_MIN, INT16_MAX};
    case Kind::Int32: return {INT32_MIN, INT32_MAX};
    case Kind::Byte: return {0, 255};
    default: return {INT64_MIN, INT64_MAX};
  }
}

// Per member of the struct being encoded: its JSON value (null when missing)
// and, for a size member, the size the arrays give it.
struct Slot {
  const json* value = nullptr;
  bool is_size = false;
  int64_t size = 0;
  const Member* sized_by = nullptr;  // the first array that set `size`
};

class Encoder {
 public:
  Encoder(const StructType& root, std::vector<std::string>* defaulted)
      : root_(root), defaulted_(defaulted) {}

  std::vector<uint8_t> run(const json& value) {
    detail::put_be(out_, static_cast<uint64_t>(root_.fingerprint), 8);
    encode_struct(root_, value.is_null() ? nullptr : &value, Path{}, 0);
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const Path& p, const std::string& what) const {
    throw EncodeError(p.str(root_.full_name) + ": " + what);
  }

  void encode_struct(const StructType& t, const json* v, const Path& path, int depth) {
    if (depth > kMaxDepth) fail(path, "nested deeper than " + std::to_string(kMaxDepth) + " structs");
    if (v != nullptr && !v->is_object())
      fail(path, "expected an object (" + t.full_name + "), got " + detail::show(*v));
    // Slots live on one stack shared by the recursion: indices, not pointers.
    const size_t base = slots_.size();
    slots_.resize(base + t.members.size());
    if (v != nullptr) collect_members(t, *v, path, base);
    for (size_t i = 0; i < t.members.size(); ++i) {
      const Member& m = t.members[i];
      const json* mv = slots_[base + i].value;
      if (mv != nullptr && !m.dims.empty() && has_variable_dim(m))
        measure(m, 0, *mv, path.child(m.name), base);
    }
    settle_sizes(t, path, base);
    for (size_t i = 0; i < t.members.size(); ++i) {
      const Member& m = t.members[i];
      const Path p = path.child(m.name);
      const Slot slot = slots_[base + i];
      if (!m.dims.empty()) {
        encode_array(m, 0, slot.value, p, base, depth);
      } else if (m.kind == Kind::Struct) {
        encode_struct(*m.struct_type, slot.value, p, depth + 1);
      } else if (slot.is_size) {
        detail::put_be(out_, static_cast<uint64_t>(slot.size), wire_size(m.kind));
      } else {
        encode_primitive(m.kind, slot.value, p);
      }
    }
    slots_.resize(base);
  }

  void collect_members(const StructType& t, const json& v, const Path& path, size_t base) {
    size_t known = 0;
    for (size_t i = 0; i < t.members.size(); ++i) {
      const auto it = v.find(t.members[i].name);
      if (it == v.end()) continue;
      ++known;
      if (!it->is_null()) slots_[base + i].value = &*it;
    }
    if (known < v.size()) {
      for (const auto& item : v.items()) {
        if (t.member(item.key()) != nullptr) continue;
        std::string names;
        for (const auto& m : t.members) names += (names.empty() ? "" : ", ") + m.name;
        fail(path.child(item.key()), "unknown field (" + t.full_name + " has " +
                                         (names.empty() ? "no fields" : names) + ")");
      }
    }
    if (defaulted_ != nullptr) {
      for (size_t i = 0; i < t.members.size(); ++i) {
        if (slots_[base + i].value == nullptr)
          defaulted_->push_back(path.child(t.members[i].name).str(root_.full_name));
      }
    }
  }

  static bool has_variable_dim(const Member& m) {
    for (const auto& d : m.dims) {
      if (d.variable) return true;
    }
    return false;
  }

  // Walks a JSON array to find the sizes its variable dimensions give their
  // size members, checking that all rows (and all arrays) agree.
  void measure(const Member& m, size_t d, const json& v, const Path& p, size_t base) {
    const Dimension& dim = m.dims[d];
    const bool last = d + 1 == m.dims.size();
    int64_t length = 0;
    if (v.is_array()) {
      length = static_cast<int64_t>(v.size());
    } else if (last && m.kind == Kind::Byte && v.is_string()) {
      const auto n = detail::base64_decoded_size(v.get_ref<const std::string&>());
      if (!n) fail(p, "expected an array of bytes or a base64 string, got a string that is not base64");
      length = static_cast<int64_t>(*n);
    } else {
      fail(p, "expected " + expected(m, d) + ", got " + detail::show(v));
    }
    if (!dim.variable) {
      if (length != dim.fixed_size)
        fail(p, "expected " + std::to_string(dim.fixed_size) + " elements, got " +
                    std::to_string(length));
    } else {
      Slot& slot = slots_[base + static_cast<size_t>(dim.size_member)];
      if (slot.sized_by == nullptr) {
        slot.sized_by = &m;
        slot.size = length;
      } else if (slot.size != length) {
        fail(p, std::to_string(length) + " elements, but " + slot.sized_by->name + " has " +
                    std::to_string(slot.size) + " (both sized by " + dim.size_text + ")");
      }
    }
    if (!last && v.is_array()) {
      for (size_t i = 0; i < v.size(); ++i) measure(m, d + 1, v[i], p.at(static_cast<int64_t>(i)), base);
    }
  }

  // Gives every size member its value (from the arrays, else as given, else
  // 0) and checks what can disagree.
  void settle_sizes(const StructType& t, const Path& path, size_t base) {
    for (const auto& m : t.members) {
      for (const auto& dim : m.dims) {
        if (!dim.variable || slots_[base + static_cast<size_t>(dim.size_member)].is_size) continue;
        const Member& sm = t.members[static_cast<size_t>(dim.size_member)];
        Slot& slot = slots_[base + static_cast<size_t>(dim.size_member)];
        slot.is_size = true;
        const Path sp = path.child(sm.name);
        const bool given = slot.value != nullptr;
        const int64_t given_size = given ? to_integer(sm.kind, slot.value, sp) : 0;
        if (slot.sized_by != nullptr) {
          if (given && given_size != slot.size)
            fail(sp, std::to_string(given_size) + " disagrees with the " +
                         std::to_string(slot.size) + " elements of " + slot.sized_by->name);
          if (slot.size > integer_range(sm.kind).second)
            fail(path.child(slot.sized_by->name),
                 std::to_string(slot.size) + " elements do not fit in its size member " + sm.name +
                     " (" + kind_name(sm.kind) + ")");
        } else {
          if (given_size < 0) fail(sp, "an array size must be >= 0, got " + std::to_string(given_size));
          slot.size = given_size;
        }
      }
    }
    for (size_t i = 0; i < t.members.size(); ++i) {
      const Member& m = t.members[i];
      if (slots_[base + i].value != nullptr || !has_variable_dim(m)) continue;
      bool has_elements = true;  // fixed sizes are > 0; a variable one may be 0
      std::string sizes;
      for (const auto& dim : m.dims) {
        if (!dim.variable) continue;
        const int64_t n = slots_[base + static_cast<size_t>(dim.size_member)].size;
        has_elements = has_elements && n != 0;
        sizes += (sizes.empty() ? "" : ", ") + dim.size_text + " = " + std::to_string(n);
      }
      if (has_elements)
        fail(path.child(m.name), "missing, but its size says it has elements (" + sizes +
                                     "); give the array or leave its size out");
    }
  }

  void encode_array(const Member& m, size_t d, const json* v, const Path& p, size_t base, int depth) {
    const Dimension& dim = m.dims[d];
    const int64_t count =
        dim.variable ? slots_[base + static_cast<size_t>(dim.size_member)].size : dim.fixed_size;
    const bool last = d + 1 == m.dims.size();
    if (v == nullptr) {  // zeros; settle_sizes made sure a variable dimension is 0 here
      if (last && m.kind != Kind::Struct && m.kind != Kind::String) {
        out_.resize(out_.size() + static_cast<size_t>(count * wire_size(m.kind)), 0);
        return;
      }
      for (int64_t i = 0; i < count; ++i) {
        if (last) {
          encode_leaf(m, nullptr, p, depth);
        } else {
          encode_array(m, d + 1, nullptr, p, base, depth);
        }
      }
      return;
    }
    if (last && m.kind == Kind::Byte && v->is_string()) {
      const size_t before = out_.size();
      if (!detail::base64_decode(v->get_ref<const std::string&>(), out_))
        fail(p, "expected an array of bytes or a base64 string, got a string that is not base64");
      const auto got = static_cast<int64_t>(out_.size() - before);
      if (got != count)
        fail(p, "expected " + std::to_string(count) + " bytes, got " + std::to_string(got));
      return;
    }
    if (!v->is_array()) fail(p, "expected " + expected(m, d) + ", got " + detail::show(*v));
    if (static_cast<int64_t>(v->size()) != count)
      fail(p, "expected " + std::to_string(count) + " elements, got " + std::to_string(v->size()));
    for (size_t i = 0; i < v->size(); ++i) {
      const json& e = (*v)[i];
      const Path pi = p.at(static_cast<int64_t>(i));
      if (e.is_null()) fail(pi, "expected " + expected(m, d + 1) + ", got null");
      if (last) {
        encode_leaf(m, &e, pi, depth);
      } else {
        encode_array(m, d + 1, &e, pi, base, depth);
      }
    }
  }

  void encode_leaf(const Member& m, const json* v, const Path& p, int depth) {
    if (m.kind == Kind::Struct) {
      encode_struct(*m.struct_type, v, p, depth + 1);
    } else {
      encode_primitive(m.kind, v, p);
    }
  }

  // What a value at depth d of member m should be, for messages.
  static std::string expected(const Member& m, size_t d) {
    if (d < m.dims.size()) {
      const Dimension& dim = m.dims[d];
      std::string what = dim.variable ? "an array (sized by " + dim.size_text + ")"
                                      : "an array of " + std::to_string(dim.fixed_size);
      if (d + 1 == m.dims.size() && m.kind == Kind::Byte) what += " or a base64 string";
      return what;
    }
    switch (m.kind) {
      case Kind::Struct: return "an object (" + m.type_name + ")";
      case Kind::String: return "a string";
      case Kind::Boolean: return "true or false";
      case Kind::Float:
      case Kind::Double: return std::string("a number (") + kind_name(m.kind) + ")";
      default: return std::string("an integer (") + kind_name(m.kind) + ")";
    }
  }

  int64_t to_integer(Kind kind, const json* v, const Path& p) const {
    if (v == nullptr) return 0;
    const auto [lo, hi] = integer_range(kind);
    const std::string type = kind_name(kind);
    const auto out_of_range = [&] {
      fail(p, detail::show(*v) + " is out of range for " + type + " (" + std::to_string(lo) +
                  ".." + std::to_string(hi) + ")");
    };
    if (v->is_number_unsigned()) {
      const auto u = v->get<uint64_t>();
      if (u > static_cast<uint64_t>(hi)) out_of_range();
      return static_cast<int64_t>(u);
    }
    if (v->is_number_integer()) {
      const auto i = v->get<int64_t>();
      if (i < lo || i > hi) out_of_range();
      return i;
    }
    if (v->is_number_float()) {
      const double x = v->get<double>();
      if (!std::isfinite(x) || x != std::floor(x))
        fail(p, "expected an integer (" + type + "), got " + detail::show(*v));
      // 2^63 is the first double beyond int64_t; compare before converting.
      if (x < static_cast<double>(lo) || x >= 9223372036854775808.0 || x > static_cast<double>(hi))
        out_of_range();
      return static_cast<int64_t>(x);
    }
    fail(p, "expected an integer (" + type + "), got " + detail::show(*v));
  }

  double to_real(Kind kind, const json* v, const Path& p) const {
    if (v == nullptr) return 0;
    if (v->is_number()) return v->get<double>();
    if (v->is_string()) {
      const auto& s = v->get_ref<const std::string&>();
      if (s == "nan" || s == "NaN") return NAN;
      if (s == "inf" || s == "+inf" || s == "Infinity" || s == "infinity") return INFINITY;
      if (s == "-inf" || s == "-Infinity" || s == "-infinity") return -INFINITY;
    }
    fail(p, std::string("expected a number (") + kind_name(kind) + "), got " + detail::show(*v));
  }

  void encode_primitive(Kind kind, const json* v, const Path& p) {
    switch (kind) {
      case Kind::Int8:
      case Kind::Int16:
      case Kind::Int32:
      case Kind::Int64:
      case Kind::Byte:
        detail::put_be(out_, static_cast<uint64_t>(to_integer(kind, v, p)), wire_size(kind));
        return;
      case Kind::Boolean:
        if (v != nullptr && !v->is_boolean())
          fail(p, "expected true or false, got " + detail::show(*v));
        out_.push_back(v != nullptr && v->get<bool>() ? 1 : 0);
        return;
      case Kind::Float: {
        const double x = to_real(kind, v, p);
        if (std::isfinite(x) && std::fabs(x) > FLT_MAX)
          fail(p, detail::show(*v) + " is out of range for float");
        detail::put_be(out_, detail::float_bits(static_cast<float>(x)), 4);
        return;
      }
      case Kind::Double:
        detail::put_be(out_, detail::double_bits(to_real(kind, v, p)), 8);
        return;
      case Kind::String: {
        if (v != nullptr && !v->is_string()) fail(p, "expected a string, got " + detail::show(*v));
        static const std::string kEmpty;
        const std::string& s = v != nullptr ? v->get_ref<const std::string&>() : kEmpty;
        if (s.find('\0') != std::string::npos)
          fail(p, "LCM strings cannot hold NUL characters (the encoding ends at the first)");
        if (s.size() >= static_cast<size_t>(INT32_MAX)) fail(p, "string longer than 2^31-2 bytes");
        detail::put_be(out_, s.size() + 1, 4);
        out_.insert(out_.end(), s.begin(), s.end());
        out_.push_back(0);
        return;
      }
      case Kind::Struct: break;
    }
    fail(p, "internal: a struct member reached encode_primitive");
  }

  const StructType& root_;
  std::vector<std::string>* defaulted_;
  std::vector<uint8_t> out_;
  std::vector<Slot> slots_;
};

}  // namespace

std::vector<uint8_t> encode(const StructType& type, const json& value,
                            std::vector<std::string>* defaulted) {
  return Encoder(type, defaulted).run(value);
}

std::vector<uint8_t> encode(const Registry& registry, std::string_view type_name,
                            const json& value, std::vector<std::string>* defaulted) {
  return encode(registry.get(type_name), value, defaulted);
}

json zero_value(const StructType& type) {
  const std::vector<uint8_t> bytes = encode(type, json::object());
  return decode(type, bytes.data(), bytes.size());
}

}  // namespace hibre::lcmschema
