#include "hibre/lcmschema/decoder.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

#include "base64.hpp"
#include "hibre/lcmschema/error.hpp"
#include "text_util.hpp"
#include "layout.hpp"
#include "path.hpp"
#include "wire.hpp"

namespace hibre::lcmschema {

namespace {

using detail::Path;
using nlohmann::json;

using detail::element_min_size;
using detail::hex;
using detail::kMaxDepth;
using detail::kMaxEmptyElements;

json non_finite(double x) {
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

// The shortest decimal that reads back as `f`, held as a double: JSON shows
// 0.1 for 0.1f, and the encoder's (float) cast gives back f exactly.
json float_value(float f) {
  if (!std::isfinite(f)) return non_finite(f);
  char buf[32];
  const char* end = std::to_chars(buf, buf + sizeof buf, f, std::chars_format::scientific).ptr;
  // The value of std::to_chars(f) (shortest round trip) read as a double,
  // without strtod: buf is "[-]d[.ddd]e[+-]xx", at most 9 digits. Clinger's fast path:
  // digits and a power of ten up to 1e22 are exact doubles, so one multiply
  // or divide rounds correctly, like strtod, at a fraction of its cost.
  int64_t digits = 0;
  int count = 0;
  const char* p = buf;
  const bool negative = *p == '-';
  if (negative) ++p;
  for (; p < end && *p != 'e'; ++p) {
    if (*p == '.') continue;
    digits = digits * 10 + (*p - '0');
    ++count;
  }
  int exponent = 0;
  if (p < end) std::from_chars(p + 1 + (p[1] == '+'), end, exponent);
  const int power = exponent - (count - 1);
  // Where the plain shortest form would be fixed notation for an integer
  // (not longer than the scientific one), it is the exact value: 397605984,
  // not 397605980. Keep that choice, so the JSON reads like the number.
  if (power > 0 && exponent + 1 <= count + (count > 1 ? 1 : 0) + 4) return static_cast<double>(f);
  static constexpr double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  double d = 0;
  if (power >= 0 && power <= 22) {
    d = static_cast<double>(digits) * kPowers[power];
  } else if (power < 0 && power >= -22) {
    d = static_cast<double>(digits) / kPowers[-power];
  } else {
    std::from_chars(buf, end, d);  // rare: |f| beyond about 1e13 or below 1e-13
    return d;
  }
  return negative ? -d : d;
}

class Decoder {
 public:
  Decoder(const StructType& root, const uint8_t* data, size_t size, const DecodeOptions& options)
      : root_(root), data_(data), size_(size), options_(options) {}

  json run() {
    const Path top;
    need(8, top, "the fingerprint");
    const auto fp = static_cast<int64_t>(detail::get_be(data_, 8));
    if (fp != root_.fingerprint)
      fail(top, "fingerprint " + hex(fp) + " is not that of " + root_.full_name + " (" +
                    hex(root_.fingerprint) + ")");
    pos_ = 8;
    json value = decode_struct(root_, top, 0);
    if (pos_ != size_ && !options_.allow_trailing_bytes)
      fail(top, std::to_string(size_ - pos_) + " bytes left after the end of the message (" +
                    std::to_string(pos_) + " bytes): not a " + root_.full_name);
    return value;
  }

 private:
  [[noreturn]] void fail(const Path& p, const std::string& what) const {
    throw DecodeError(p.str(root_.full_name) + ": " + what);
  }

  size_t left() const { return size_ - pos_; }

  void need(size_t bytes, const Path& p, const std::string& what) const {
    if (left() < bytes)
      fail(p, "truncated at byte " + std::to_string(pos_) + ": " + what + " needs " +
                  std::to_string(bytes) + " bytes, " + std::to_string(left()) + " left");
  }

  uint64_t take(int bytes) {
    const uint64_t v = detail::get_be(data_ + pos_, bytes);
    pos_ += static_cast<size_t>(bytes);
    return v;
  }

  json decode_struct(const StructType& t, const Path& path, int depth) {
    if (depth > kMaxDepth) fail(path, "nested deeper than " + std::to_string(kMaxDepth) + " structs");
    json obj = json::object();
    auto& members = obj.get_ref<json::object_t&>();
    for (const auto& m : t.members) {
      const Path p = path.child(m.name);
      json v;
      if (!m.dims.empty()) {
        v = decode_array(t, m, 0, members, p, depth);
      } else if (m.kind == Kind::Struct) {
        v = decode_struct(*m.struct_type, p, depth + 1);
      } else {
        v = decode_primitive(m.kind, p);
      }
      members.emplace(m.name, std::move(v));
    }
    return obj;
  }

  void check_count(int64_t count, int64_t each, const Path& p) {
    if (each > 0) {
      if (static_cast<uint64_t>(count) > left() / static_cast<uint64_t>(each))
        fail(p, "truncated at byte " + std::to_string(pos_) + ": " + std::to_string(count) +
                    " elements of at least " + std::to_string(each) + " bytes, " +
                    std::to_string(left()) + " bytes left");
      return;
    }
    empty_budget_ -= count;
    if (empty_budget_ < 0)
      fail(p, "more than " + std::to_string(kMaxEmptyElements) +
                  " array elements that take no bytes: not a sensible message");
  }

  json decode_array(const StructType& t, const Member& m, size_t d, const json::object_t& done,
                    const Path& p, int depth) {
    const Dimension& dim = m.dims[d];
    // A size member comes earlier in the struct, so it is decoded already.
    const auto size_of = [&](const Dimension& v) {
      return done.at(t.members[static_cast<size_t>(v.size_member)].name).get<int64_t>();
    };
    if (d == 0) {  // all sizes, even those an empty outer dimension never reaches
      for (const auto& v : m.dims) {
        if (v.variable && size_of(v) < 0)
          fail(p, "negative array size " + v.size_text + " = " + std::to_string(size_of(v)));
      }
    }
    const int64_t count = dim.variable ? size_of(dim) : dim.fixed_size;
    check_count(count, element_min_size(m, d + 1), p);
    const bool last = d + 1 == m.dims.size();
    const auto n = static_cast<size_t>(count);
    if (last && m.kind != Kind::Struct && m.kind != Kind::String) {
      const int ws = wire_size(m.kind);
      need(n * static_cast<size_t>(ws), p, "the array");
      if (m.kind == Kind::Byte && n >= options_.base64_from) {
        json text = detail::base64_encode(data_ + pos_, n);
        pos_ += n;
        return text;
      }
      json arr = json::array();
      auto& items = arr.get_ref<json::array_t&>();
      items.reserve(n);
      for (size_t i = 0; i < n; ++i) items.push_back(decode_known_size(m.kind));
      return arr;
    }
    json arr = json::array();
    auto& items = arr.get_ref<json::array_t&>();
    items.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      const Path pi = p.at(static_cast<int64_t>(i));
      if (!last) {
        items.push_back(decode_array(t, m, d + 1, done, pi, depth));
      } else if (m.kind == Kind::Struct) {
        items.push_back(decode_struct(*m.struct_type, pi, depth + 1));
      } else {
        items.push_back(decode_primitive(m.kind, pi));
      }
    }
    return arr;
  }

  json decode_primitive(Kind kind, const Path& p) {
    if (kind == Kind::String) return decode_string(p);
    need(static_cast<size_t>(wire_size(kind)), p, kind_name(kind));
    return decode_known_size(kind);
  }

  // A fixed-size primitive whose bytes are known to be there.
  json decode_known_size(Kind kind) {
    switch (kind) {
      case Kind::Int8: return static_cast<int8_t>(take(1));
      case Kind::Int16: return static_cast<int16_t>(take(2));
      case Kind::Int32: return static_cast<int32_t>(take(4));
      case Kind::Int64: return static_cast<int64_t>(take(8));
      case Kind::Byte: return static_cast<uint8_t>(take(1));
      case Kind::Boolean: return take(1) != 0;
      case Kind::Float: return float_value(detail::bits_float(static_cast<uint32_t>(take(4))));
      case Kind::Double: {
        const double x = detail::bits_double(take(8));
        return std::isfinite(x) ? json(x) : non_finite(x);
      }
      default: break;
    }
    std::abort();  // callers pass fixed-size primitives only
  }

  json decode_string(const Path& p) {
    need(4, p, "the string length");
    const auto length = static_cast<int32_t>(take(4));
    if (length < 1)
      fail(p, "string length " + std::to_string(length) + " at byte " + std::to_string(pos_ - 4) +
                  ": it counts the final NUL, so it is at least 1");
    need(static_cast<size_t>(length), p, "the string");
    const auto* chars = reinterpret_cast<const char*>(data_ + pos_);
    if (chars[length - 1] != '\0')
      fail(p, "string at byte " + std::to_string(pos_) + " does not end with a NUL");
    pos_ += static_cast<size_t>(length);
    return detail::to_valid_utf8(std::string_view(chars, static_cast<size_t>(length - 1)));
  }

  const StructType& root_;
  const uint8_t* data_;
  size_t size_;
  const DecodeOptions& options_;
  size_t pos_ = 0;
  int64_t empty_budget_ = kMaxEmptyElements;
};

}  // namespace

int64_t read_fingerprint(const uint8_t* data, size_t size) {
  if (size < 8)
    throw DecodeError("message of " + std::to_string(size) +
                      " bytes: too short for an LCM fingerprint (8 bytes)");
  return static_cast<int64_t>(detail::get_be(data, 8));
}

json decode(const StructType& type, const uint8_t* data, size_t size,
            const DecodeOptions& options) {
  return Decoder(type, data, size, options).run();
}

Decoded decode_any(const Registry& registry, const uint8_t* data, size_t size,
                   const DecodeOptions& options) {
  const int64_t fp = read_fingerprint(data, size);
  const auto candidates = registry.by_fingerprint(fp);
  if (candidates.empty())
    throw DecodeError("unknown fingerprint " + hex(fp) + ": none of the " +
                      std::to_string(registry.types().size()) + " known LCM types");
  std::string first_error;
  for (const StructType* t : candidates) {
    try {
      Decoded d;
      d.type = t;
      d.value = decode(*t, data, size, options);
      for (const StructType* other : candidates) {
        if (other != t) d.same_fingerprint.push_back(other);
      }
      return d;
    } catch (const DecodeError& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  throw DecodeError(first_error);
}

}  // namespace hibre::lcmschema
