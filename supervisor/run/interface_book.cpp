#include "run/interface_book.hpp"
#include "safe_text/safe_text.hpp"

#include <stdexcept>

#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "mission/mission_error.hpp"
#include "strict_yaml/node.hpp"
#include "run/summary.hpp"

namespace hibre::supervisor {
namespace {

using mission::MissionError;
using nlohmann::json;

std::string names_of(const json& list) {
  std::string out;
  for (const auto& e : list)
    if (e.contains("name") && e["name"].is_string())
      out += (out.empty() ? "" : ", ") + e["name"].get<std::string>();
  return out;
}

std::vector<std::string> name_list(const json& list) {
  std::vector<std::string> out;
  for (const auto& e : list)
    if (e.contains("name") && e["name"].is_string()) out.push_back(e["name"]);
  return out;
}

// Whether a JSON value has a parameter's declared type (as the runtime's
// Parameters::set() checks it: an integral number is a valid `number`).
bool has_type(const json& v, const std::string& type) {
  if (type == "number") return v.is_number();
  if (type == "integer") return v.is_number_integer();
  if (type == "boolean") return v.is_boolean();
  if (type == "string") return v.is_string();
  return true;  // a type this supervisor does not know: the module decides
}

}  // namespace

void InterfaceBook::add(const std::string& module, const json& interface,
                        const mission::SourceLocation& where) {
  auto bad = [&](const std::string& why) {
    throw MissionError(where, "module '" + module + "': its --interface output " + why);
  };
  if (!interface.is_object()) bad("is not a JSON object");
  if (!interface.contains("services") || !interface["services"].is_array())
    bad("has no list of services");
  for (const auto& s : interface["services"]) {
    if (!s.is_object() || !s.contains("name") || !s["name"].is_string() || !s.contains("input") ||
        !s["input"].is_string() || !s.contains("output") || !s["output"].is_string())
      bad("has a service without name, input or output type");
  }
  if (interface.contains("parameters") && !interface["parameters"].is_array())
    bad("has parameters that are not a list");
  interfaces_[module] = interface;
}

const json* InterfaceBook::service(const std::string& module, const std::string& name) const {
  auto it = interfaces_.find(module);
  if (it == interfaces_.end()) return nullptr;
  for (const auto& s : it->second["services"])
    if (s["name"] == name) return &s;
  return nullptr;
}

void InterfaceBook::check_request(const mission::Request& r, const std::string& what,
                                  const mission::SourceLocation& where) const {
  auto it = interfaces_.find(r.module);
  if (it == interfaces_.end()) return;  // no interface to check against
  const json* svc = service(r.module, r.service);
  if (svc == nullptr) {
    std::string message = what + ".service: module '" + r.module + "' has no service '" +
                          r.service + "'";
    const std::string hint = strict_yaml::nearest(r.service, name_list(it->second["services"]));
    if (!hint.empty()) message += "; did you mean '" + hint + "'?";
    message += " (services: " + names_of(it->second["services"]) + ")";
    throw MissionError(where, message);
  }
  const std::string type = (*svc)["input"];
  try {
    lcmschema::encode(registry_, type, r.args);
  } catch (const std::exception& e) {
    throw MissionError(where, what + ".args: " + r.module + "." + r.service + " takes a " + type +
                                  ": " + e.what());
  }
}

void InterfaceBook::check_parameters(const mission::ModuleSpec& m, const std::string& what) const {
  auto it = interfaces_.find(m.name);
  if (it == interfaces_.end() || !it->second.contains("parameters")) return;
  const json& declared = it->second["parameters"];
  for (const auto& [name, value] : m.parameters.items()) {
    const json* spec = nullptr;
    for (const auto& p : declared)
      if (p.is_object() && p.value("name", "") == name) spec = &p;
    if (spec == nullptr) {
      std::string message = what + ".parameters: module '" + m.name + "' has no parameter '" +
                            name + "'";
      const std::string hint = strict_yaml::nearest(name, name_list(declared));
      if (!hint.empty()) message += "; did you mean '" + hint + "'?";
      message += " (parameters: " + names_of(declared) + ")";
      throw MissionError(m.where, message);
    }
    const std::string type = spec->value("type", "");
    if (!has_type(value, type))
      throw MissionError(m.where, what + ".parameters." + name + ": must be of type " + type +
                                      ", got " + safe_text::dump_json(value));
  }
}

void InterfaceBook::check(const mission::Mission& m) const {
  for (size_t i = 0; i < m.modules.size(); ++i)
    check_parameters(m.modules[i], "modules[" + std::to_string(i) + "]");
  for (size_t i = 0; i < m.tasks.size(); ++i)
    check_request(m.tasks[i].request, "tasks[" + std::to_string(i) + "]", m.tasks[i].where);
  if (m.stop) check_request(*m.stop, "stop", m.stop_where);
}

std::vector<uint8_t> InterfaceBook::encode(const mission::Request& r) const {
  const json* svc = service(r.module, r.service);
  if (svc == nullptr) throw std::out_of_range("no service " + r.module + "." + r.service);
  return lcmschema::encode(registry_, (*svc)["input"].get<std::string>(), r.args);
}

json InterfaceBook::decode_output(const std::string& module, const std::string& name,
                                  const std::vector<uint8_t>& payload) const {
  const json* svc = service(module, name);
  if (svc == nullptr) return nullptr;
  try {
    return lcmschema::decode(registry_.get((*svc)["output"].get<std::string>()), payload.data(),
                             payload.size());
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace hibre::supervisor
