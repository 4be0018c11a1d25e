#pragma once
// A mission file that cannot be run: what is wrong and where, as
// "file:line:column: message" (line and column 1-based, as editors count).
#include <stdexcept>
#include <string>

namespace hibre::mission {

struct SourceLocation {
  std::string file;
  int line = 0;  // 0: unknown (then only the file is printed)
  int column = 0;
  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

class MissionError : public std::runtime_error {
 public:
  MissionError(SourceLocation where, const std::string& message)
      : std::runtime_error(where.str() + ": " + message),
        where_(std::move(where)),
        message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }  // without the location

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace hibre::mission
