#pragma once
// Strict reading of a YAML map, the one reader of every hibre file format
// (robot presets, world files, missions).
//
// A typo in a file must not silently fall back to a default, and a wrong
// value must be reported where the user can fix it. So a map is read
// against the list of its keys, given up front: an unknown key (with the
// nearest known one: "did you mean 'radius'?") and a repeated one are
// refused when the map is opened, before any value is read, so that a
// misspelt required key says so rather than "missing". Every read checks
// the type and the range; a key written without a value is refused ("has
// no value"), whether it is required or not. Every error is an Error
// "file:line:col: path: what" at the offending value (node.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "strict_yaml/error.hpp"

namespace hibre::strict_yaml {

class Map {
 public:
  // `path` names the map in messages ("" for the document, "tasks[3]",
  // "robot.start"); `known` lists its keys. Throws when `node` is not a
  // map, when a key repeats or is not known.
  Map(const YAML::Node& node, std::string file, std::string path, std::vector<std::string> known);

  // Whether the key is written (with a value or not). Reading a key that is
  // not in `known` is a bug of the reader: std::logic_error.
  bool has(const std::string& key) const;
  // The value of a key that must be written, with a value.
  YAML::Node node(const std::string& key) const;
  // The value as written (null when written empty), undefined when absent.
  YAML::Node get(const std::string& key) const;
  // A required map, read against its own keys.
  Map map(const std::string& key, std::vector<std::string> known) const;
  // A required list.
  YAML::Node list(const std::string& key) const;

  // Each read: required (throws when absent), or optional (nothing when
  // absent; `.value_or(default)` for a default).
  std::string text(const std::string& key) const;  // a non-empty string
  std::optional<std::string> optional_text(const std::string& key) const;
  double number(const std::string& key) const;  // finite
  std::optional<double> optional_number(const std::string& key) const;
  double positive(const std::string& key) const;  // finite, > 0
  std::optional<double> optional_positive(const std::string& key) const;
  double non_negative(const std::string& key) const;  // finite, >= 0
  std::optional<double> optional_non_negative(const std::string& key) const;
  int64_t integer(const std::string& key) const;
  std::optional<int64_t> optional_integer(const std::string& key) const;
  // An integer in [lo, hi].
  int64_t integer_in(const std::string& key, int64_t lo, int64_t hi) const;
  std::optional<int64_t> optional_integer_in(const std::string& key, int64_t lo, int64_t hi) const;
  std::optional<bool> optional_boolean(const std::string& key) const;
  // A list of N finite numbers, e.g. [1.0, 2.0].
  Eigen::Vector2d vec2(const std::string& key) const;
  Eigen::Vector3d vec3(const std::string& key) const;
  // A list of [x, y] points.
  std::vector<Eigen::Vector2d> points(const std::string& key) const;

  // Where a key's value is (its key when written empty; the map when absent).
  Mark where(const std::string& key) const;
  Mark where() const { return mark_of(node_, file_); }
  // "tasks[3].timeout_s" ("timeout_s" at the top).
  std::string path(const std::string& key) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  // Throws "path.key: what" at the key's value.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // Throws "path: what" at the map.
  [[noreturn]] void fail_here(const std::string& what) const;

 private:
  // The value of a known key; nothing when absent; "has no value" when null.
  std::optional<YAML::Node> value(const std::string& key) const;
  YAML::Node required(const std::string& key) const;
  template <class T, class Read>
  std::optional<T> optional(const std::string& key, Read read) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> known_;
};

// A list of N finite numbers at `node` ("path: expected a list of 2 numbers").
Eigen::VectorXd numbers(const YAML::Node& node, const std::string& file, const std::string& path,
                        int n);

}  // namespace hibre::strict_yaml
