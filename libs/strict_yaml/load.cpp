#include "strict_yaml/load.hpp"

#include <fstream>
#include <sstream>
#include <vector>
#include <sys/stat.h>

namespace hibre::strict_yaml {
namespace {

// Walks the expanded document, counting. An aliased node's mark is its
// anchor's, so errors are placed at the innermost key on the way there (the
// key that holds the block which expands) and name the path to it.
struct Walk {
  Walk(const std::string& f, const Limits& l) : file(f), limits(l) {}
  const std::string& file;
  const Limits& limits;
  std::size_t nodes = 0;
  std::size_t scalar_bytes = 0;
  std::vector<std::string> path;
  YAML::Mark key_mark = YAML::Mark::null_mark();

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    std::string at;
    for (const auto& p : path) at += (at.empty() || p[0] == '[' ? "" : ".") + p;
    throw Error(mark_of(key_mark.is_null() ? node.Mark() : key_mark, file),
                (at.empty() ? "" : at + ": ") + what);
  }

  void visit(const YAML::Node& node, int depth) {
    if (++nodes > limits.max_nodes)
      fail(node, "the document expands to more than " + std::to_string(limits.max_nodes) +
                     " nodes (aliases counted each time they are used)");
    if (depth > limits.max_depth)
      fail(node, "the document nests deeper than " + std::to_string(limits.max_depth) + " levels");
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        scalar_bytes += node.Scalar().size();
        if (scalar_bytes > limits.max_scalar_bytes)
          fail(node, "the document's text expands to more than " +
                         std::to_string(limits.max_scalar_bytes) + " bytes");
        return;
      case YAML::NodeType::Sequence: {
        std::size_t i = 0;
        for (const auto& item : node) {
          path.push_back("[" + std::to_string(i++) + "]");
          visit(item, depth + 1);
          path.pop_back();
        }
        return;
      }
      case YAML::NodeType::Map:
        for (auto it = node.begin(); it != node.end(); ++it) {
          visit(it->first, depth + 1);
          const YAML::Mark outer = key_mark;
          key_mark = it->first.Mark();
          path.push_back(it->first.IsScalar() ? it->first.Scalar() : "?");
          visit(it->second, depth + 1);
          path.pop_back();
          key_mark = outer;
        }
        return;
      default:
        return;
    }
  }
};

}  // namespace

void check_expansion(const YAML::Node& node, const std::string& file, const Limits& limits) {
  Walk(file, limits).visit(node, 0);
}

YAML::Node load_text(const std::string& text, const std::string& file, const Limits& limits) {
  if (text.size() > limits.max_bytes)
    throw Error({file, 0, 0}, "is larger than " + std::to_string(limits.max_bytes) + " bytes");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(mark_of(e.mark, file), "YAML syntax error: " + e.msg);
  }
  check_expansion(root, file, limits);
  return root;
}

std::string read_file(const std::string& path, const Limits& limits) {
  // The size first: a 100 MB "world" must not be read to be refused.
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::size_t>(st.st_size) > limits.max_bytes)
    throw Error({path, 0, 0}, "is larger than " + std::to_string(limits.max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path, 0, 0}, "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node load_file(const std::string& path, const Limits& limits) {
  return load_text(read_file(path, limits), path, limits);
}

}  // namespace hibre::strict_yaml
