#pragma once
// Where in a message the codec is: `targets[2].pose.x`. A chain of nodes on
// the stack, turned into text only when an error is reported, so that the
// happy path builds no strings.
#include <cstdint>
#include <string>

namespace hibre::lcmschema::detail {

struct Path {
  const Path* parent = nullptr;
  const std::string* field = nullptr;  // a member name, or
  int64_t index = -1;                  // an array index (when field is null)

  Path child(const std::string& name) const { return Path{this, &name, -1}; }
  Path at(int64_t i) const { return Path{this, nullptr, i}; }

  // `root` names the message when the path is empty (the top-level value).
  std::string str(const std::string& root) const {
    std::string out;
    append(out);
    return out.empty() ? root : out;
  }

 private:
  void append(std::string& out) const {
    if (parent != nullptr) parent->append(out);
    if (field != nullptr) {
      if (!out.empty()) out += '.';
      out += *field;
    } else if (index >= 0) {
      out += '[' + std::to_string(index) + ']';
    }
  }
};

}  // namespace hibre::lcmschema::detail
