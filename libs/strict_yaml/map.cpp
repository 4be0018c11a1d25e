#include "strict_yaml/map.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

#include "strict_yaml/node.hpp"

namespace hibre::strict_yaml {

Map::Map(const YAML::Node& node, std::string file, std::string path, std::vector<std::string> known)
    : node_(node), file_(std::move(file)), path_(std::move(path)), known_(std::move(known)) {
  if (!node_.IsMap())
    strict_yaml::fail(node_, file_, path_,
                      std::string("expected a map (key: value lines), got ") + type_name(node_));
  // yaml-cpp keeps the first of repeated keys silently; a repeat is a typo.
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) strict_yaml::fail(it->first, file_, path_, "keys must be plain words");
    const std::string key = it->first.Scalar();
    if (!seen.insert(key).second)
      strict_yaml::fail(it->first, file_, path_, "key '" + key + "' appears twice");
    if (std::find(known_.begin(), known_.end(), key) == known_.end())
      strict_yaml::fail(it->first, file_, path_,
                        "unknown key '" + key + "'" + did_you_mean(key, known_) +
                            "; known keys: " + joined(known_));
  }
}

std::string Map::path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

YAML::Node Map::get(const std::string& key) const {
  if (std::find(known_.begin(), known_.end(), key) == known_.end())
    throw std::logic_error("strict_yaml: '" + key + "' is read but not listed among the keys of '" +
                           path_ + "'");
  // Const access: yaml-cpp's non-const operator[] inserts a missing key.
  const YAML::Node v = std::as_const(node_)[key];
  // A missing key's node is yaml-cpp's "invalid" one, which throws when
  // asked its type: an undefined node instead says "absent" safely.
  return v.IsDefined() ? v : YAML::Node(YAML::NodeType::Undefined);
}

std::optional<YAML::Node> Map::value(const std::string& key) const {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) return std::nullopt;
  if (v.IsNull()) fail(key, "has no value");
  return v;
}

bool Map::has(const std::string& key) const { return get(key).IsDefined(); }

YAML::Node Map::required(const std::string& key) const {
  if (auto v = value(key)) return *v;
  fail_here("missing required key '" + key + "'");
}

YAML::Node Map::node(const std::string& key) const { return required(key); }

Map Map::map(const std::string& key, std::vector<std::string> known) const {
  return Map(required(key), file_, path(key), std::move(known));
}

YAML::Node Map::list(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, std::string("expected a list, got ") + type_name(n));
  return n;
}

Mark Map::where(const std::string& key) const {
  // A null value's own mark points past it; its key's mark is where it was written.
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar() != key) continue;
    return mark_of(it->second.IsNull() ? it->first : it->second, file_);
  }
  return where();
}

void Map::fail(const std::string& key, const std::string& what) const {
  throw Error(where(key), at_path(path(key), what));
}

void Map::fail_here(const std::string& what) const { throw Error(where(), at_path(path_, what)); }

template <class T, class Read>
std::optional<T> Map::optional(const std::string& key, Read read) const {
  if (!has(key)) return std::nullopt;
  return (this->*read)(key);
}

std::string Map::text(const std::string& key) const {
  const std::string s = as_string(required(key), file_, path(key));
  if (s.empty()) fail(key, "must not be empty");
  return s;
}

double Map::number(const std::string& key) const { return as_number(required(key), file_, path(key)); }

double Map::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, "must be > 0, got " + required(key).Scalar());
  return v;
}

double Map::non_negative(const std::string& key) const {
  const double v = number(key);
  if (v < 0) fail(key, "must be >= 0, got " + required(key).Scalar());
  return v;
}

int64_t Map::integer(const std::string& key) const { return as_integer(required(key), file_, path(key)); }

int64_t Map::integer_in(const std::string& key, int64_t lo, int64_t hi) const {
  const int64_t v = integer(key);
  if (v < lo || v > hi)
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  return v;
}

std::optional<std::string> Map::optional_text(const std::string& key) const {
  return optional<std::string>(key, &Map::text);
}
std::optional<double> Map::optional_number(const std::string& key) const {
  return optional<double>(key, &Map::number);
}
std::optional<double> Map::optional_positive(const std::string& key) const {
  return optional<double>(key, &Map::positive);
}
std::optional<double> Map::optional_non_negative(const std::string& key) const {
  return optional<double>(key, &Map::non_negative);
}
std::optional<int64_t> Map::optional_integer(const std::string& key) const {
  return optional<int64_t>(key, &Map::integer);
}
std::optional<int64_t> Map::optional_integer_in(const std::string& key, int64_t lo, int64_t hi) const {
  if (!has(key)) return std::nullopt;
  return integer_in(key, lo, hi);
}
std::optional<bool> Map::optional_boolean(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return as_bool(required(key), file_, path(key));
}

Eigen::VectorXd numbers(const YAML::Node& node, const std::string& file, const std::string& path,
                        int n) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != n)
    fail(node, file, path, "expected a list of " + std::to_string(n) + " numbers");
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = as_number(node[i], file, path + "[" + std::to_string(i) + "]");
  return v;
}

Eigen::Vector2d Map::vec2(const std::string& key) const {
  return numbers(required(key), file_, path(key), 2);
}

Eigen::Vector3d Map::vec3(const std::string& key) const {
  return numbers(required(key), file_, path(key), 3);
}

std::vector<Eigen::Vector2d> Map::points(const std::string& key) const {
  const YAML::Node n = list(key);
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(numbers(n[i], file_, path(key) + "[" + std::to_string(i) + "]", 2));
  return out;
}

}  // namespace hibre::strict_yaml
