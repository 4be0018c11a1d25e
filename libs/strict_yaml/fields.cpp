#include "strict_yaml/fields.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

namespace hibre::strict_yaml {
namespace {

const char* type_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "?";
}

[[noreturn]] void fail_at(const YAML::Node& node, const std::string& file,
                          const std::string& message) {
  throw Error(location(node, file), message);
}

// A plain scalar (not quoted): numbers and booleans are written plain.
const std::string& plain_scalar(const YAML::Node& node, const std::string& file,
                                const std::string& what, const char* expected) {
  if (!node.IsScalar())
    fail_at(node, file, what + ": expected " + expected + ", got " + type_name(node));
  if (node.Tag() != "?")
    fail_at(
        node, file,
        what + ": expected " + expected + ", got the string \"" + node.Scalar() + "\" (quoted)");
  return node.Scalar();
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

Mark location(const YAML::Node& node, const std::string& file) { return mark_of(node, file); }

std::string as_string(const YAML::Node& node, const std::string& file, const std::string& what) {
  if (!node.IsScalar()) fail_at(node, file, what + ": expected a string, got " + type_name(node));
  return node.Scalar();
}

double as_number(const YAML::Node& node, const std::string& file, const std::string& what) {
  const std::string& s = plain_scalar(node, file, what, "a number");
  if (s.size() > 1 && (s[0] == '.' || s[1] == '.') && s.find_first_of("iInN") != std::string::npos)
    fail_at(node, file, what + ": must be a finite number, got " + s);  // .inf, -.inf, .nan
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    fail_at(node, file, what + ": expected a number, got \"" + s + "\"");
  if (!std::isfinite(v)) fail_at(node, file, what + ": must be a finite number, got " + s);
  return v;
}

int64_t as_integer(const YAML::Node& node, const std::string& file, const std::string& what) {
  const std::string& s = plain_scalar(node, file, what, "an integer");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    fail_at(node, file, what + ": expected an integer, got \"" + s + "\"");
  return v;
}

bool as_bool(const YAML::Node& node, const std::string& file, const std::string& what) {
  const std::string& s = plain_scalar(node, file, what, "true or false");
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  fail_at(node, file, what + ": expected true or false, got \"" + s + "\"");
}

std::string nearest(const std::string& word, const std::vector<std::string>& known) {
  // A shortened key ("param" for "parameters") is as likely as a typo.
  if (word.size() >= 3) {
    for (const auto& k : known)
      if (k.size() > word.size() && k.compare(0, word.size(), word) == 0) return k;
  }
  std::string best;
  size_t best_distance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& k : known) {
    const size_t d = edit_distance(word, k);
    if (d < best_distance) {
      best = k;
      best_distance = d;
    }
  }
  return best;
}

YamlFields::YamlFields(const YAML::Node& map, std::string file, std::string what,
                       std::vector<std::string> known)
    : map_(map), file_(std::move(file)), what_(std::move(what)) {
  if (!map_.IsMap())
    fail_at(map_, file_, what_ + ": expected a map (key: value lines), got " + type_name(map_));
  std::set<std::string> seen;
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    if (!it->first.IsScalar()) fail_at(it->first, file_, what_ + ": keys must be plain words");
    const std::string key = it->first.Scalar();
    if (!seen.insert(key).second)
      fail_at(it->first, file_, what_ + ": key '" + key + "' appears twice");
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string message = what_ + ": unknown key '" + key + "'";
      const std::string hint = nearest(key, known);
      if (!hint.empty()) message += " (did you mean '" + hint + "'?)";
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail_at(it->first, file_, message + "; known keys: " + list);
    }
  }
}

bool YamlFields::has(const std::string& key) const {
  const YAML::Node v = map_[key];
  return v.IsDefined() && !v.IsNull();
}

YAML::Node YamlFields::get(const std::string& key) const {
  if (!has(key)) return YAML::Node(YAML::NodeType::Undefined);
  return map_[key];
}

YAML::Node YamlFields::required(const std::string& key) const {
  const YAML::Node v = map_[key];
  if (!v.IsDefined()) fail(key, what_ + ": missing required key '" + key + "'");
  if (v.IsNull()) fail(key, name(key) + ": has no value");
  return v;
}

std::string YamlFields::name(const std::string& key) const { return what_ + "." + key; }

Mark YamlFields::where(const std::string& key) const {
  // A null value's own mark points past it; its key's mark is where it was written.
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    if (it->first.Scalar() != key) continue;
    return location(it->second.IsNull() ? it->first : it->second, file_);
  }
  return where();
}

void YamlFields::fail(const std::string& key, const std::string& message) const {
  throw Error(where(key), message);
}

std::string YamlFields::string(const std::string& key) const {
  const std::string s = as_string(required(key), file_, name(key));
  if (s.empty()) fail(key, name(key) + ": must not be empty");
  return s;
}

std::optional<std::string> YamlFields::optional_string(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return string(key);
}

double YamlFields::number(const std::string& key) const {
  return as_number(required(key), file_, name(key));
}

std::optional<double> YamlFields::optional_number(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

std::optional<int64_t> YamlFields::optional_integer(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return as_integer(required(key), file_, name(key));
}

double YamlFields::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, name(key) + ": must be > 0, got " + required(key).Scalar());
  return v;
}

std::optional<double> YamlFields::optional_positive(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return positive(key);
}

}  // namespace hibre::strict_yaml
