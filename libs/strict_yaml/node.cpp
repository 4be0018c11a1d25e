#include "strict_yaml/node.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace hibre::strict_yaml {
namespace {

// A plain scalar (not quoted): numbers and booleans are written plain.
const std::string& plain_scalar(const YAML::Node& node, const std::string& file,
                                const std::string& path, const char* expected) {
  if (!node.IsScalar())
    fail(node, file, path, std::string("expected ") + expected + ", got " + type_name(node));
  if (node.Tag() != "?")
    fail(node, file, path,
         std::string("expected ") + expected + ", got the string \"" + node.Scalar() + "\" (quoted)");
  return node.Scalar();
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

const char* type_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "?";
}

std::string at_path(const std::string& path, const std::string& what) {
  return path.empty() ? what : path + ": " + what;
}

void fail(const YAML::Node& node, const std::string& file, const std::string& path,
          const std::string& what) {
  throw Error(mark_of(node, file), at_path(path, what));
}

std::string as_string(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (!node.IsScalar()) fail(node, file, path, std::string("expected a string, got ") + type_name(node));
  return node.Scalar();
}

double as_number(const YAML::Node& node, const std::string& file, const std::string& path) {
  const std::string& s = plain_scalar(node, file, path, "a number");
  // .inf, -.inf, .nan: YAML's spellings, which strtod does not know.
  if (s.size() > 1 && (s[0] == '.' || s[1] == '.') && s.find_first_of("iInN") != std::string::npos)
    fail(node, file, path, "must be finite, got " + s);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())
    fail(node, file, path, "expected a number, got \"" + s + "\"");
  if (errno == ERANGE && std::abs(v) > 1) fail(node, file, path, "is out of range, got " + s);
  if (!std::isfinite(v)) fail(node, file, path, "must be finite, got " + s);
  return v;
}

int64_t as_integer(const YAML::Node& node, const std::string& file, const std::string& path) {
  const std::string& s = plain_scalar(node, file, path, "an integer");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size())
    fail(node, file, path, "expected an integer, got \"" + s + "\"");
  if (errno == ERANGE) fail(node, file, path, "does not fit in 64 bits, got " + s);
  return v;
}

bool as_bool(const YAML::Node& node, const std::string& file, const std::string& path) {
  const std::string& s = plain_scalar(node, file, path, "true or false");
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  fail(node, file, path, "expected true or false, got \"" + s + "\"");
}

std::string nearest(const std::string& word, const std::vector<std::string>& known) {
  // A shortened key ("param" for "parameters") is as likely as a typo.
  if (word.size() >= 3) {
    for (const auto& k : known)
      if (k.size() > word.size() && k.compare(0, word.size(), word) == 0) return k;
  }
  std::string best;
  size_t best_distance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& k : known) {
    const size_t d = edit_distance(word, k);
    if (d < best_distance) {
      best = k;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& known) {
  const std::string hint = nearest(word, known);
  return hint.empty() ? "" : " (did you mean '" + hint + "'?)";
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace hibre::strict_yaml
