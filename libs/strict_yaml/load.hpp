#pragma once
// Bounded loading of YAML text. yaml-cpp shares an aliased node instead of
// copying it, so a "billion laughs" block (an anchor of ten aliases of an
// anchor of ten aliases...) parses small but expands to 10^9 nodes in
// whatever walks it: converted to JSON it took minutes and gigabytes before
// anything refused it. So the document's expanded size (every alias counted
// each time it is used), its depth and the file's size are bounded here,
// once, when a file is read, whatever reads it afterwards.
#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

#include "strict_yaml/error.hpp"

namespace hibre::strict_yaml {

struct Limits {
  std::size_t max_bytes = 8u << 20;    // the file (hibre's largest are a few kB)
  std::size_t max_nodes = 100000;      // nodes of the expanded document
  std::size_t max_scalar_bytes = 4u << 20;  // all scalars of the expanded document
  int max_depth = 64;                  // nesting of maps and lists
};

// Parses `text` (named `file` in messages). Throws Error for a syntax error
// ("not valid YAML: ...") and for a document over `limits`.
YAML::Node load_text(const std::string& text, const std::string& file, const Limits& limits = {});

// Reads a file's text: Error "cannot read the file" when it cannot be
// opened, "is larger than N bytes" (before reading it) for a huge one.
std::string read_file(const std::string& path, const Limits& limits = {});

// Reads and parses a file: Error "cannot read the file" when it cannot be
// opened, "is larger than N bytes" before reading a huge one.
YAML::Node load_file(const std::string& path, const Limits& limits = {});

// Throws Error when `node`, expanded, is over `limits` (what load_text()
// checks; for documents built otherwise). Stops walking at the limit, so a
// hostile document costs at most max_nodes steps.
void check_expansion(const YAML::Node& node, const std::string& file, const Limits& limits = {});

}  // namespace hibre::strict_yaml
