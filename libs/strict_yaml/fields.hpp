#pragma once
// Strict reading of a YAML map: every key must be known, none may repeat,
// values must have the right type. Every error is an Error at the
// offending node's line (yaml-cpp marks), so that a wrong mission file is
// refused with the file, the line and what is wrong.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "strict_yaml/error.hpp"

namespace hibre::strict_yaml {

// Where a node is in `file` (yaml-cpp counts from 0; this from 1).
Mark location(const YAML::Node& node, const std::string& file);

// Scalar conversions with messages that say what was expected. `what`
// names the value in the message, e.g. "tasks[2].timeout_s".
std::string as_string(const YAML::Node& node, const std::string& file, const std::string& what);
double as_number(const YAML::Node& node, const std::string& file, const std::string& what);
int64_t as_integer(const YAML::Node& node, const std::string& file, const std::string& what);
bool as_bool(const YAML::Node& node, const std::string& file, const std::string& what);

class YamlFields {
 public:
  // Throws when `map` is not a map, when a key repeats, or when a key is not
  // in `known` (suggesting the nearest known key). `what` names the map in
  // messages ("the mission", "module 'base'", "tasks[3]").
  YamlFields(const YAML::Node& map, std::string file, std::string what,
             std::vector<std::string> known);

  bool has(const std::string& key) const;
  // The value of a key that must be there (and not null).
  YAML::Node required(const std::string& key) const;
  // The value, or an undefined node when absent or null.
  YAML::Node get(const std::string& key) const;

  std::string string(const std::string& key) const;
  std::optional<std::string> optional_string(const std::string& key) const;
  double number(const std::string& key) const;
  std::optional<double> optional_number(const std::string& key) const;
  std::optional<int64_t> optional_integer(const std::string& key) const;
  // A finite number > 0.
  double positive(const std::string& key) const;
  std::optional<double> optional_positive(const std::string& key) const;

  // The location of a key's value (of the map itself when the key is absent).
  Mark where(const std::string& key) const;
  Mark where() const { return location(map_, file_); }
  const std::string& file() const { return file_; }
  std::string name(const std::string& key) const;  // "tasks[3].timeout_s"
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node map_;
  std::string file_;
  std::string what_;
};

// The known word closest to `word` by edit distance, if close enough to be a
// likely typo; empty otherwise.
std::string nearest(const std::string& word, const std::vector<std::string>& known);

}  // namespace hibre::strict_yaml
