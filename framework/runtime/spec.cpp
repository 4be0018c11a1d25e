#include "runtime/spec.hpp"
#include "safe_text/safe_text.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <spdlog/spdlog.h>

namespace hibre::rt {

namespace {
// Services every module has; their names are reserved.
struct Builtin {
  const char* name;
  const char* input;
  const char* output;
  const char* doc;
};
const Builtin kBuiltins[] = {
    {"Interface", "hibre.empty_t", "hibre.text_t", "this module's interface, as JSON"},
    {"GetParameters", "hibre.empty_t", "hibre.text_t", "every parameter's value, as JSON"},
    {"SetParameter", "hibre.set_parameter_t", "hibre.empty_t",
     "set a parameter (validated; an invalid value is refused)"},
    {"Abort", "hibre.abort_t", "hibre.empty_t",
     "stop the running activity of a service (\"\" = all); it replies INTERRUPTED"},
};

[[noreturn]] void spec_bug(const std::string& module, const std::string& what) {
  spdlog::critical("module '{}' spec error: {}", module, what);
  std::abort();
}
}  // namespace

const ServiceSpec* ModuleSpec::find_service(const std::string& name) const {
  for (const auto& s : services_)
    if (s.name == name) return &s;
  return nullptr;
}

ServiceSpec& ModuleSpec::add_service(ServiceSpec s) {
  for (const auto& b : kBuiltins)
    if (s.name == b.name) spec_bug(name_, "service name '" + s.name + "' is reserved");
  if (find_service(s.name)) spec_bug(name_, "service '" + s.name + "' declared twice");
  services_.push_back(std::move(s));
  return services_.back();
}

void ModuleSpec::check_new_port(const std::string& name) const {
  if (name.empty() || name == "status" || name == "request" || name == "reply")
    spec_bug(name_, "poster, input or output name '" + name + "' is empty or reserved");
  auto named = [&](const auto& list) {
    return std::any_of(list.begin(), list.end(), [&](const auto& x) { return x.name == name; });
  };
  if (named(posters_) || named(inputs_) || named(outputs_))
    spec_bug(name_, "poster, input or output '" + name + "' declared twice");
}

void ModuleSpec::mark_trigger(const InputPortBase* port, const std::string& name) {
  for (auto& i : inputs_)
    if (i.port.get() == port) {
      i.triggers = true;
      return;
    }
  spec_bug(name_, "trigger '" + name + "' is not an input of this spec");
}

void ModuleSpec::check() const {
  if (!(period_s_ > 0)) spec_bug(name_, "period must be > 0");
  for (const auto& s : services_) {
    for (const auto& i : s.interrupt_list) {
      const ServiceSpec* t = find_service(i);
      if (!t) spec_bug(name_, s.name + " interrupts unknown service '" + i + "'");
      if (!t->is_activity) spec_bug(name_, s.name + " interrupts '" + i + "', not an activity");
    }
    for (const auto& e : s.exception_list) {
      const bool declared = std::any_of(exceptions_.begin(), exceptions_.end(),
                                        [&](const auto& x) { return x.first == e; });
      if (!declared) spec_bug(name_, s.name + " raises undeclared exception '" + e + "'");
    }
  }
}

nlohmann::json ModuleSpec::interface_json(const std::string& module_name) const {
  using nlohmann::json;
  json services = json::array();
  for (const auto& s : services_)
    services.push_back({{"name", s.name},
                        {"kind", s.is_activity ? "activity" : "function"},
                        {"doc", s.doc},
                        {"input", s.input_type},
                        {"output", s.output_type},
                        {"interrupts", s.interrupt_list},
                        {"raises", s.exception_list}});
  for (const auto& b : kBuiltins)
    services.push_back({{"name", b.name},
                        {"kind", "function"},
                        {"doc", b.doc},
                        {"input", b.input},
                        {"output", b.output},
                        {"interrupts", json::array()},
                        {"raises", json::array()},
                        {"builtin", true}});
  json posters = json::array();
  for (const auto& p : posters_)
    posters.push_back({{"name", p.name},
                       {"type", p.type},
                       {"channel", "HIBRE/" + module_name + "/" + p.name},
                       {"doc", p.doc}});
  posters.push_back({{"name", "status"},
                     {"type", "hibre.module_status_t"},
                     {"channel", "HIBRE/" + module_name + "/status"},
                     {"doc", "the module's activities, period, durations and counters"}});
  json inputs = json::array();
  for (const auto& i : inputs_)
    inputs.push_back({{"name", i.name},
                      {"type", i.type},
                      {"channel", i.default_channel},
                      {"triggers", i.triggers},
                      {"doc", i.doc}});
  json outputs = json::array();
  for (const auto& o : outputs_)
    outputs.push_back({{"name", o.name}, {"type", o.type}, {"channel", o.default_channel}, {"doc", o.doc}});
  json exceptions = json::array();
  for (const auto& [n, d] : exceptions_) exceptions.push_back({{"name", n}, {"doc", d}});
  for (const char* n : {exc::kUnknownService, exc::kBadPayload, exc::kInvalidArgument,
                        exc::kInternal})
    exceptions.push_back({{"name", n}, {"doc", "built in"}});
  return {{"module", module_name},     {"doc", doc_},         {"period_s", period_s_},
          {"parameters", params_->describe()}, {"services", services}, {"posters", posters},
          {"inputs", inputs},          {"outputs", outputs},  {"exceptions", exceptions}};
}

std::string ModuleSpec::interface_text(const std::string& module_name) const {
  std::ostringstream o;
  o << "module " << module_name << ": " << doc_ << "\n";
  o << "  task period: " << period_s_ << " s\n";
  o << "\nparameters (set with --param NAME=JSON or the SetParameter service):\n";
  for (const auto& [n, p] : params_->specs())
    o << "  " << n << " (" << to_string(p.type) << ", default " << safe_text::dump_json(p.default_value)
      << "): " << p.doc << "\n";
  o << "\nservices (request on HIBRE/" << module_name << "/request):\n";
  for (const auto& s : services_) {
    o << "  " << s.name << " [" << (s.is_activity ? "activity" : "function") << "] "
      << s.input_type << " -> " << s.output_type << "\n      " << s.doc << "\n";
    if (!s.interrupt_list.empty()) {
      o << "      interrupts:";
      for (const auto& i : s.interrupt_list) o << " " << i;
      o << "\n";
    }
    if (!s.exception_list.empty()) {
      o << "      raises:";
      for (const auto& e : s.exception_list) o << " " << e;
      o << "\n";
    }
  }
  for (const auto& b : kBuiltins)
    o << "  " << b.name << " [function] " << b.input << " -> " << b.output << "\n      " << b.doc
      << "\n";
  o << "\nposters:\n";
  for (const auto& p : posters_)
    o << "  HIBRE/" << module_name << "/" << p.name << " (" << p.type << "): " << p.doc << "\n";
  o << "  HIBRE/" << module_name << "/status (hibre.module_status_t)\n";
  if (!inputs_.empty()) {
    o << "\ninputs (remap with --remap NAME=CHANNEL):\n";
    for (const auto& i : inputs_)
      o << "  " << i.name << " <- " << i.default_channel << " (" << i.type << ")"
        << (i.triggers ? " [triggers the step]" : "") << ": " << i.doc << "\n";
  }
  if (!outputs_.empty()) {
    o << "\noutputs (remap with --remap NAME=CHANNEL):\n";
    for (const auto& x : outputs_)
      o << "  " << x.name << " -> " << x.default_channel << " (" << x.type << "): " << x.doc << "\n";
  }
  o << "\nexceptions:\n";
  for (const auto& [n, d] : exceptions_) o << "  " << n << ": " << d << "\n";
  return o.str();
}

}  // namespace hibre::rt
