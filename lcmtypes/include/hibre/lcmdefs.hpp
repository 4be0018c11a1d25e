#pragma once
// The text of every lcmtypes/*.lcm file, compiled in at build time.
#include <string>
#include <vector>

namespace hibre::lcmdefs {
struct Source {
  std::string file;  // e.g. "request_t.lcm"
  std::string text;
};
const std::vector<Source>& all();
}  // namespace hibre::lcmdefs
