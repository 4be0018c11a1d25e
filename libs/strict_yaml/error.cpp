#include "strict_yaml/error.hpp"

#include "safe_text/safe_text.hpp"

namespace hibre::strict_yaml {

std::string Mark::str() const {
  if (line <= 0) return file;
  if (column <= 0) return file + ":" + std::to_string(line);
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

Mark mark_of(const YAML::Mark& m, const std::string& file) {
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

Mark mark_of(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined()) return {file, 0, 0};
  return mark_of(node.Mark(), file);
}

Error::Error(Mark where, const std::string& message)
    // what() is a C string: a NUL quoted from the file would end it there,
    // so the bytes that are not printable are written escaped.
    : std::runtime_error(safe_text::printable(where.str() + ": " + message)),
      where_(std::move(where)),
      message_(message) {}

}  // namespace hibre::strict_yaml
