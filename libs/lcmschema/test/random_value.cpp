#include "random_value.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace hibre::lcmschema::test {

namespace {

using nlohmann::json;

template <class T>
T random_integer(std::mt19937_64& rng) {
  // Extremes and small values are where encoders go wrong; mix them in.
  switch (rng() % 4) {
    case 0: return std::numeric_limits<T>::min();
    case 1: return std::numeric_limits<T>::max();
    case 2: return static_cast<T>(static_cast<int64_t>(rng() % 7) - 3);
    default: return static_cast<T>(rng());
  }
}

json random_real(Kind kind, std::mt19937_64& rng) {
  switch (rng() % 10) {
    case 0: return "nan";
    case 1: return rng() % 2 ? "inf" : "-inf";
    case 2: return 0.0;
    default: break;
  }
  if (kind == Kind::Float) {
    float f;
    do {
      const auto bits = static_cast<uint32_t>(rng());
      std::memcpy(&f, &bits, sizeof f);
    } while (!std::isfinite(f));
    return shortest_float(f);
  }
  double d;
  do {
    const uint64_t bits = rng();
    std::memcpy(&d, &bits, sizeof d);
  } while (!std::isfinite(d));
  return d;
}

std::string random_string(std::mt19937_64& rng) {
  static const char* const pieces[] = {"a", "Z", " ", "\"", "\\", "\n", "\xC3\xA9" /* é */,
                                       "\xE2\x82\xAC" /* € */, "\xF0\x9F\xA4\x96" /* robot */};
  std::string s;
  const size_t n = rng() % 6;
  for (size_t i = 0; i < n; ++i) s += pieces[rng() % (sizeof pieces / sizeof *pieces)];
  return s;
}

json random_primitive(Kind kind, std::mt19937_64& rng) {
  switch (kind) {
    case Kind::Int8: return random_integer<int8_t>(rng);
    case Kind::Int16: return random_integer<int16_t>(rng);
    case Kind::Int32: return random_integer<int32_t>(rng);
    case Kind::Int64: return random_integer<int64_t>(rng);
    case Kind::Byte: return random_integer<uint8_t>(rng);
    case Kind::Boolean: return rng() % 2 == 0;
    case Kind::Float:
    case Kind::Double: return random_real(kind, rng);
    case Kind::String: return random_string(rng);
    case Kind::Struct: break;
  }
  return nullptr;
}

json random_array(const Member& m, size_t d, const std::vector<int64_t>& sizes, std::mt19937_64& rng,
                  int depth) {
  const Dimension& dim = m.dims[d];
  const int64_t n = dim.variable ? sizes[static_cast<size_t>(dim.size_member)] : dim.fixed_size;
  json arr = json::array();
  for (int64_t i = 0; i < n; ++i) {
    if (d + 1 < m.dims.size()) {
      arr.push_back(random_array(m, d + 1, sizes, rng, depth));
    } else if (m.kind == Kind::Struct) {
      arr.push_back(random_value(*m.struct_type, rng, depth + 1));
    } else {
      arr.push_back(random_primitive(m.kind, rng));
    }
  }
  return arr;
}

}  // namespace

double shortest_float(float f) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
  double d = 0;
  std::from_chars(buf, end, d);
  return d;
}

json random_value(const StructType& type, std::mt19937_64& rng, int depth) {
  // Sizes first: a size member is declared before its arrays, and every array
  // it sizes must agree with it.
  std::vector<int64_t> sizes(type.members.size(), -1);
  for (const auto& m : type.members) {
    for (const auto& dim : m.dims) {
      if (dim.variable && sizes[static_cast<size_t>(dim.size_member)] < 0)
        sizes[static_cast<size_t>(dim.size_member)] = depth < 4 ? static_cast<int64_t>(rng() % 4) : 0;
    }
  }
  json obj = json::object();
  for (size_t i = 0; i < type.members.size(); ++i) {
    const Member& m = type.members[i];
    if (!m.dims.empty()) {
      obj[m.name] = random_array(m, 0, sizes, rng, depth);
    } else if (m.kind == Kind::Struct) {
      obj[m.name] = random_value(*m.struct_type, rng, depth + 1);
    } else if (sizes[i] >= 0) {
      obj[m.name] = sizes[i];
    } else {
      obj[m.name] = random_primitive(m.kind, rng);
    }
  }
  return obj;
}

}  // namespace hibre::lcmschema::test
