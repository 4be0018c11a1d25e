#include "runtime/parameters.hpp"
#include "safe_text/safe_text.hpp"

#include <cmath>
#include <cstdlib>

#include <spdlog/spdlog.h>

namespace hibre::rt {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Number: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
  }
  return "?";
}

namespace validators {
Validator in_range(double lo, double hi) {
  return [lo, hi](const nlohmann::json& v) -> std::optional<std::string> {
    const double x = v.get<double>();
    if (x >= lo && x <= hi) return std::nullopt;
    return "must be in [" + safe_text::dump_json(lo) + ", " + safe_text::dump_json(hi) +
           "], got " + safe_text::dump_json(v);
  };
}
Validator positive() {
  return [](const nlohmann::json& v) -> std::optional<std::string> {
    if (v.get<double>() > 0) return std::nullopt;
    return "must be > 0, got " + safe_text::dump_json(v);
  };
}
Validator one_of(std::vector<std::string> choices) {
  return [choices](const nlohmann::json& v) -> std::optional<std::string> {
    const auto s = v.get<std::string>();
    for (const auto& c : choices)
      if (c == s) return std::nullopt;
    std::string all;
    for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
    return "must be one of {" + all + "}, got " + safe_text::dump_json(v);
  };
}
}  // namespace validators

static std::optional<std::string> check_type(ParamType t, const nlohmann::json& v) {
  switch (t) {
    case ParamType::Number:
      if (!v.is_number()) return "expected a number, got " + safe_text::dump_json(v);
      if (!std::isfinite(v.get<double>())) return "expected a finite number";
      return std::nullopt;
    case ParamType::Integer:
      if (!v.is_number_integer()) return "expected an integer, got " + safe_text::dump_json(v);
      return std::nullopt;
    case ParamType::Boolean:
      if (!v.is_boolean()) return "expected true or false, got " + safe_text::dump_json(v);
      return std::nullopt;
    case ParamType::String:
      if (!v.is_string()) return "expected a string, got " + safe_text::dump_json(v);
      return std::nullopt;
  }
  return "unknown type";
}

void Parameters::declare(ParamSpec spec) {
  if (specs_.count(spec.name)) {
    spdlog::critical("parameter '{}' declared twice", spec.name);
    std::abort();
  }
  const std::string name = spec.name;
  nlohmann::json def = spec.default_value;
  specs_.emplace(name, std::move(spec));
  if (auto err = set(name, def)) {
    spdlog::critical("default of parameter {}", *err);
    std::abort();
  }
}

std::optional<std::string> Parameters::set(const std::string& name, const nlohmann::json& value) {
  auto it = specs_.find(name);
  if (it == specs_.end()) return "unknown parameter '" + name + "'";
  nlohmann::json v = value;
  // An integer is an acceptable number; store it as a double.
  if (it->second.type == ParamType::Number && v.is_number()) v = v.get<double>();
  if (auto err = check_type(it->second.type, v)) return "'" + name + "': " + *err;
  if (it->second.validator) {
    if (auto err = it->second.validator(v)) return "'" + name + "': " + *err;
  }
  auto old = values_.find(name);
  if (old == values_.end() || old->second != v) ++version_;
  values_[name] = std::move(v);
  return std::nullopt;
}

const nlohmann::json& Parameters::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    spdlog::critical("parameter '{}' read but never declared", name);
    std::abort();
  }
  return it->second;
}

nlohmann::json Parameters::values() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : values_) j[k] = v;
  return j;
}

nlohmann::json Parameters::describe() const {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [k, s] : specs_)
    j.push_back({{"name", k}, {"type", to_string(s.type)}, {"default", s.default_value},
                 {"value", values_.at(k)}, {"doc", s.doc}});
  return j;
}

}  // namespace hibre::rt
