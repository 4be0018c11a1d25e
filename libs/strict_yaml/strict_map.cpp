#include "strict_yaml/strict_map.hpp"

#include "strict_yaml/fields.hpp"
#include "strict_yaml/load.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace hibre::strict_yaml {

namespace {

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

}  // namespace

int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark m = node.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return load_file(path);
  } catch (const Error& e) {
    throw FileError(path, e.where().line, e.message());
  }
}

StrictMap::StrictMap(const YAML::Node& node, std::string file, std::string where)
    : node_(node), file_(std::move(file)), where_(std::move(where)), line_(line_of(node)) {
  if (!node_.IsMap()) {
    throw FileError(file_, line_, "'" + where_ + "' must be a mapping (key: value), got " +
                                      type_name(node_));
  }
  // yaml-cpp keeps the first of duplicated keys silently; a duplicate is a typo.
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (!seen.insert(key).second) {
      throw FileError(file_, line_of(kv.first), "duplicate key '" + path_of(key) + "'");
    }
  }
}

std::string StrictMap::path_of(const std::string& key) const {
  return where_.empty() ? key : where_ + "." + key;
}

bool StrictMap::has(const std::string& key) const {
  read_.insert(key);
  return static_cast<bool>(node_[key]);
}

int StrictMap::key_line(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n ? line_of(n) : line_;
}

void StrictMap::fail(const std::string& key, const std::string& what) const {
  throw FileError(file_, key_line(key), "'" + path_of(key) + "' " + what);
}

void StrictMap::fail_here(const std::string& what) const {
  throw FileError(file_, line_, "'" + where_ + "' " + what);
}

YAML::Node StrictMap::required(const std::string& key) {
  read_.insert(key);
  // Const access: yaml-cpp's non-const operator[] may insert the missing key.
  const YAML::Node n = std::as_const(node_)[key];
  if (!n) throw FileError(file_, line_, "'" + where_ + "' is missing the field '" + key + "'");
  return n;
}

double StrictMap::number_of(const YAML::Node& n, const std::string& file,
                            const std::string& what) {
  if (!n.IsScalar()) {
    throw FileError(file, line_of(n), "'" + what + "' must be a number, got " + type_name(n));
  }
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::BadConversion&) {
    throw FileError(file, line_of(n), "'" + what + "' must be a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) {
    throw FileError(file, line_of(n), "'" + what + "' must be finite, got '" + n.Scalar() + "'");
  }
  return v;
}

double StrictMap::number(const std::string& key) {
  return number_of(required(key), file_, path_of(key));
}

double StrictMap::number(const std::string& key, double fallback) {
  return has(key) ? number(key) : fallback;
}

double StrictMap::positive(const std::string& key) {
  const double v = number(key);
  if (!(v > 0)) fail(key, "must be > 0, got " + std::to_string(v));
  return v;
}

double StrictMap::positive(const std::string& key, double fallback) {
  return has(key) ? positive(key) : fallback;
}

double StrictMap::non_negative(const std::string& key) {
  const double v = number(key);
  if (v < 0) fail(key, "must be >= 0, got " + std::to_string(v));
  return v;
}

double StrictMap::non_negative(const std::string& key, double fallback) {
  return has(key) ? non_negative(key) : fallback;
}

int StrictMap::integer(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, std::string("must be an integer, got ") + type_name(n));
  try {
    return n.as<int>();
  } catch (const YAML::BadConversion&) {
    fail(key, "must be an integer, got '" + n.Scalar() + "'");
  }
}

int StrictMap::integer(const std::string& key, int fallback) {
  return has(key) ? integer(key) : fallback;
}

int StrictMap::integer_in(const std::string& key, int lo, int hi, int fallback) {
  const int v = integer(key, fallback);
  if (v < lo || v > hi) {
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  }
  return v;
}

bool StrictMap::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = required(key);
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::BadConversion&) {
  }
  fail(key, "must be true or false, got '" + (n.IsScalar() ? n.Scalar() : type_name(n)) + "'");
}

std::string StrictMap::text(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, std::string("must be a string, got ") + type_name(n));
  return n.Scalar();
}

std::string StrictMap::text(const std::string& key, const std::string& fallback) {
  return has(key) ? text(key) : fallback;
}

namespace {
template <int N>
Eigen::Matrix<double, N, 1> vector_of(const YAML::Node& n, const std::string& file,
                                      const std::string& what) {
  if (!n.IsSequence() || n.size() != N) {
    throw FileError(file, line_of(n),
                    "'" + what + "' must be a sequence of " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    v[i] = StrictMap::number_of(n[i], file, what + "[" + std::to_string(i) + "]");
  }
  return v;
}
}  // namespace

Eigen::Vector2d StrictMap::vec2(const std::string& key) {
  return vector_of<2>(required(key), file_, path_of(key));
}

Eigen::Vector3d StrictMap::vec3(const std::string& key) {
  return vector_of<3>(required(key), file_, path_of(key));
}

std::vector<Eigen::Vector2d> StrictMap::points(const std::string& key) {
  const YAML::Node n = sequence(key);
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(vector_of<2>(n[i], file_, path_of(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

YAML::Node StrictMap::node(const std::string& key) { return required(key); }

StrictMap StrictMap::map(const std::string& key) {
  return StrictMap(required(key), file_, path_of(key));
}

YAML::Node StrictMap::sequence(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, std::string("must be a sequence, got ") + type_name(n));
  return n;
}

void StrictMap::finish() const {
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (!read_.count(key)) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      const std::string hint = nearest(key, {read_.begin(), read_.end()});
      throw FileError(file_, line_of(kv.first),
                      "unknown key '" + path_of(key) + "'" +
                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                          " (known keys here: " + known + ")");
    }
  }
}

}  // namespace hibre::strict_yaml
