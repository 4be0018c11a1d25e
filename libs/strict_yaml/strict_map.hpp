#pragma once
// Strict reading of YAML parameter files key by key (robot presets, world
// files; the missions read theirs with YamlFields, fields.hpp).
//
// A typo in a parameter file must not silently fall back to a default, and a
// wrong value must be reported where the user can fix it. So every mapping is
// read through a StrictMap: each read checks the type and the range, every key
// must be read (an unknown key is an error), and every error is a FileError
// whose message starts with "file:line:" (1-based line from yaml-cpp's marks).
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "strict_yaml/error.hpp"

namespace hibre::strict_yaml {

// A malformed file where only the line is known: what() is
// "<file>:<line>: <message>" ("<file>: <message>" when the line is unknown).
// An Error, so that whoever reads a world, a preset or a mission catches
// one type.
class FileError : public Error {
 public:
  FileError(const std::string& file, int line, const std::string& message)
      : Error({file, line, 0}, message) {}
  const std::string& file() const { return where().file; }
  int line() const { return where().line; }
};

// Parses a YAML file, bounded in size and alias expansion (load_file());
// I/O and syntax errors become FileError.
YAML::Node load_yaml_file(const std::string& path);

// 1-based line of a node, 0 when yaml-cpp has no mark (e.g. a missing node).
int line_of(const YAML::Node& node);

// One YAML mapping read strictly. `where` names it in messages ("robot", "walls[2]").
class StrictMap {
 public:
  StrictMap(const YAML::Node& node, std::string file, std::string where);

  // Whether the key is present; asking also makes it a known key, listed
  // in the unknown-key message.
  bool has(const std::string& key) const;

  // Numbers: finite (no NaN, no inf). The range-checked forms say which range was violated.
  double number(const std::string& key);
  double number(const std::string& key, double fallback);
  double positive(const std::string& key);
  double positive(const std::string& key, double fallback);
  double non_negative(const std::string& key);
  double non_negative(const std::string& key, double fallback);
  int integer(const std::string& key);
  int integer(const std::string& key, int fallback);
  int integer_in(const std::string& key, int lo, int hi, int fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key);
  std::string text(const std::string& key, const std::string& fallback);
  // A flow sequence of N finite numbers, e.g. [1.0, 2.0].
  Eigen::Vector2d vec2(const std::string& key);
  Eigen::Vector3d vec3(const std::string& key);
  // A sequence of [x, y] points.
  std::vector<Eigen::Vector2d> points(const std::string& key);

  // Raw access for nested structures (marks the key as read). Required.
  YAML::Node node(const std::string& key);
  StrictMap map(const std::string& key);
  // A sequence node (required unless a fallback empty sequence is wanted: use has()).
  YAML::Node sequence(const std::string& key);

  // Throws for the first key that was never read, naming it and the file line.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  int line() const { return line_; }
  int key_line(const std::string& key) const;  // line of key's value, else of this mapping
  std::string path_of(const std::string& key) const;  // "where.key"

  // Reads a finite number from any node (used for sequence elements too).
  static double number_of(const YAML::Node& n, const std::string& file, const std::string& what);

 private:
  YAML::Node required(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string where_;
  int line_;
  mutable std::set<std::string> read_;  // keys read or asked for
};

}  // namespace hibre::strict_yaml
