#pragma once
// The modules' interfaces, as their binaries print them with `--interface`
// (services with input and output types, parameters with their types), and
// what the supervisor does with them: check a mission before anything
// starts, encode a task's JSON arguments into the service's LCM input type,
// decode a DONE's output. Pure: the interfaces are handed in as JSON.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hibre/lcmschema/registry.hpp"
#include "mission/mission.hpp"

namespace hibre::supervisor {

class InterfaceBook {
 public:
  explicit InterfaceBook(const lcmschema::Registry& registry) : registry_(registry) {}

  // Throws MissionError at `where` when `interface` is not a module's
  // interface (no services list, a service without input type...).
  void add(const std::string& module, const nlohmann::json& interface,
           const mission::SourceLocation& where);
  bool has(const std::string& module) const { return interfaces_.count(module) != 0; }

  // The service's entry ({name, kind, input, output, ...}), or null.
  const nlohmann::json* service(const std::string& module, const std::string& service) const;

  // Checks what can be checked against the interfaces: each module's
  // parameters are declared by it and have the declared type; each task's
  // service (and the stop request's) exists and its args encode into the
  // service's input type. Throws MissionError at the line of the offending
  // module or task, e.g. "tasks[2].args: base.SetVelocity input
  // hibre.base_velocity_t: unknown member 'vv'".
  void check(const mission::Mission& mission) const;

  // The request's payload: args encoded into its service's input type.
  // Throws std::runtime_error (lcmschema's errors) when they do not fit,
  // std::out_of_range for an unknown module or service.
  std::vector<uint8_t> encode(const mission::Request& request) const;

  // A DONE's payload as JSON, by the service's output type; null when it does
  // not decode (the output is informative, never a reason to fail).
  nlohmann::json decode_output(const std::string& module, const std::string& service,
                               const std::vector<uint8_t>& payload) const;

 private:
  void check_request(const mission::Request& request, const std::string& what,
                     const mission::SourceLocation& where) const;
  void check_parameters(const mission::ModuleSpec& module, const std::string& what) const;

  const lcmschema::Registry& registry_;
  std::map<std::string, nlohmann::json> interfaces_;
};

}  // namespace hibre::supervisor
