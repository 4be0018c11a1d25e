#pragma once
// The one error of a file that cannot be read: what is wrong and where, as
// "file:line:col: what" (line and column 1-based, as editors count; a
// position that is not known is left out, e.g. "file: what"). what() has
// the bytes that are not printable escaped (strict_yaml::printable: a NUL
// in a quoted value would otherwise cut the message short); message() is
// the text as given.
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

namespace hibre::strict_yaml {

struct Mark {
  std::string file;
  int line = 0;    // 0: unknown
  int column = 0;  // 0: unknown
  // "file:line:col", "file:line" or "file".
  std::string str() const;
};

// Where a node is in `file` (yaml-cpp counts from 0; this from 1).
Mark mark_of(const YAML::Node& node, const std::string& file);
Mark mark_of(const YAML::Mark& mark, const std::string& file);

class Error : public std::runtime_error {
 public:
  Error(Mark where, const std::string& message);
  const Mark& where() const { return where_; }
  const std::string& message() const { return message_; }  // without the location

 private:
  Mark where_;
  std::string message_;
};

}  // namespace hibre::strict_yaml
