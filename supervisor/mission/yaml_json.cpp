#include "mission/yaml_json.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <set>

#include "strict_yaml/node.hpp"

namespace hibre::mission {

using strict_yaml::fail;
namespace {

const std::regex& integer_pattern() {
  static const std::regex re("[-+]?[0-9]+");
  return re;
}
const std::regex& decimal_pattern() {
  static const std::regex re(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  return re;
}
const std::regex& special_float_pattern() {
  static const std::regex re(R"([-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
  return re;
}

nlohmann::json plain_scalar(const YAML::Node& node, const std::string& file,
                            const std::string& what) {
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (s == "null" || s == "Null" || s == "NULL" || s == "~") return nullptr;
  if (std::regex_match(s, integer_pattern())) {
    errno = 0;
    const long long v = std::strtoll(s.c_str(), nullptr, 10);
    if (errno == ERANGE)
      fail(node, file, what, "integer " + s + " does not fit in 64 bits");
    return static_cast<int64_t>(v);
  }
  if (std::regex_match(s, decimal_pattern())) {
    const double v = std::strtod(s.c_str(), nullptr);
    if (!std::isfinite(v))
      fail(node, file, what, "number " + s + " is out of range");
    return v;
  }
  if (std::regex_match(s, special_float_pattern()))
    fail(node, file, what, s + " cannot be written in JSON");
  return s;
}

}  // namespace

nlohmann::json yaml_to_json(const YAML::Node& node, const std::string& file,
                            const std::string& what) {
  const std::string& tag = node.Tag();
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return nullptr;
    case YAML::NodeType::Scalar:
      if (tag == "!" || tag == "tag:yaml.org,2002:str") return node.Scalar();
      if (tag != "?")
        fail(node, file, what, "YAML tag " + tag + " is not supported");
      return plain_scalar(node, file, what);
    case YAML::NodeType::Sequence: {
      nlohmann::json out = nlohmann::json::array();
      size_t i = 0;
      for (const auto& item : node)
        out.push_back(yaml_to_json(item, file, what + "[" + std::to_string(i++) + "]"));
      return out;
    }
    case YAML::NodeType::Map: {
      nlohmann::json out = nlohmann::json::object();
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (!it->first.IsScalar())
          fail(it->first, file, what, "keys must be plain words");
        const std::string key = it->first.Scalar();
        if (out.contains(key))
          fail(it->first, file, what, "key '" + key + "' appears twice");
        out[key] = yaml_to_json(it->second, file, what + "." + key);
      }
      return out;
    }
  }
  return nullptr;
}

}  // namespace hibre::mission
