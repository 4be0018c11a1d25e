#pragma once
// Module parameters (GenoM attributes): typed, documented, validated. Values
// are JSON so that they come as they are from mission files and the CLI.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace hibre::rt {

enum class ParamType { Number, Integer, Boolean, String };
const char* to_string(ParamType t);

// Returns an error message, or nothing when the value is acceptable.
using Validator = std::function<std::optional<std::string>(const nlohmann::json&)>;

struct ParamSpec {
  std::string name;
  ParamType type;
  nlohmann::json default_value;
  std::string doc;
  Validator validator;  // may be empty
};

namespace validators {
Validator in_range(double lo, double hi);  // lo <= v <= hi
Validator positive();                      // v > 0
Validator one_of(std::vector<std::string> choices);
}  // namespace validators

class Parameters {
 public:
  void declare(ParamSpec spec);  // aborts on a duplicate or an invalid default: a spec bug
  // Sets a value after checking its type and validator. Returns an error
  // message naming the parameter, or nothing on success.
  std::optional<std::string> set(const std::string& name, const nlohmann::json& value);
  const nlohmann::json& get(const std::string& name) const;  // aborts if undeclared
  double number(const std::string& name) const { return get(name).get<double>(); }
  int64_t integer(const std::string& name) const { return get(name).get<int64_t>(); }
  bool boolean(const std::string& name) const { return get(name).get<bool>(); }
  std::string string(const std::string& name) const { return get(name).get<std::string>(); }

  nlohmann::json values() const;     // {name: value}
  nlohmann::json describe() const;   // [{name, type, default, doc}]
  const std::map<std::string, ParamSpec>& specs() const { return specs_; }
  // Grows at every change of a value: the Module runs the spec's
  // on_parameters codel when it differs from the one it saw last.
  uint64_t version() const { return version_; }

 private:
  std::map<std::string, ParamSpec> specs_;
  std::map<std::string, nlohmann::json> values_;
  uint64_t version_ = 0;
};

}  // namespace hibre::rt
