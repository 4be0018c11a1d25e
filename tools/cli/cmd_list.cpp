// hibre list MODULE: the module's services with their input and output fields,
// its posters, inputs, parameters and exceptions, from its Interface service.
#include <cstdio>

#include "cli/cli_common.hpp"
#include "safe_text/safe_text.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/schema.hpp"

namespace hibre::cli {

namespace {

std::string fields(const std::string& type_name) {
  const auto* t = registry().find(type_name);
  if (!t) return "    (type " + type_name + " unknown to this CLI)\n";
  if (t->members.empty()) return "";
  std::string out;
  for (const auto& m : t->members) {
    std::string dims;
    for (const auto& d : m.dims) dims += "[" + d.size_text + "]";
    out += "      " + m.type_name + " " + m.name + dims + "\n";
  }
  return out;
}

int run(const std::string& url, const std::string& module, double timeout, bool json) {
  rt::Bus bus(url);
  rt::Client client(bus, "hibre-list");
  auto iface = fetch_interface(client, module, timeout);
  if (!iface) {
    std::fprintf(stderr, "hibre list: no answer from module '%s' within %.1f s (is it running?)\n",
                 module.c_str(), timeout);
    return kTimeout;
  }
  if (json) {
    std::printf("%s\n", safe_text::dump_json(*iface, 2).c_str());
    return kOk;
  }
  const auto& j = *iface;
  std::printf("module %s: %s\n  period %g s\n\nservices:\n", module.c_str(),
              j["doc"].get<std::string>().c_str(), j["period_s"].get<double>());
  for (const auto& s : j["services"]) {
    std::printf("  %s [%s]%s\n    %s\n", s["name"].get<std::string>().c_str(),
                s["kind"].get<std::string>().c_str(), s.contains("builtin") ? " (built in)" : "",
                s["doc"].get<std::string>().c_str());
    std::printf("    input %s\n%s", s["input"].get<std::string>().c_str(),
                fields(s["input"]).c_str());
    std::printf("    output %s\n%s", s["output"].get<std::string>().c_str(),
                fields(s["output"]).c_str());
    if (!s["interrupts"].empty()) std::printf("    interrupts %s\n", safe_text::dump_json(s["interrupts"]).c_str());
    if (!s["raises"].empty()) std::printf("    raises %s\n", safe_text::dump_json(s["raises"]).c_str());
  }
  std::printf("\nposters:\n");
  for (const auto& p : j["posters"])
    std::printf("  %s (%s): %s\n", p["channel"].get<std::string>().c_str(),
                p["type"].get<std::string>().c_str(), p["doc"].get<std::string>().c_str());
  if (!j["inputs"].empty()) {
    std::printf("\ninputs:\n");
    for (const auto& p : j["inputs"])
      std::printf("  %s <- %s (%s)\n", p["name"].get<std::string>().c_str(),
                  p["channel"].get<std::string>().c_str(), p["type"].get<std::string>().c_str());
  }
  std::printf("\nparameters:\n");
  for (const auto& p : j["parameters"])
    std::printf("  %s = %s (%s): %s\n", p["name"].get<std::string>().c_str(),
                safe_text::dump_json(p["value"]).c_str(), p["type"].get<std::string>().c_str(),
                p["doc"].get<std::string>().c_str());
  std::printf("\nexceptions:\n");
  for (const auto& e : j["exceptions"])
    std::printf("  %s: %s\n", e["name"].get<std::string>().c_str(),
                e["doc"].get<std::string>().c_str());
  return kOk;
}

}  // namespace

void add_list(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand("list", "a module's services (input and output fields), posters, "
                                         "parameters and exceptions");
  auto module = std::make_shared<std::string>();
  auto url = std::make_shared<std::string>();
  auto timeout = std::make_shared<double>(3.0);
  auto json = std::make_shared<bool>(false);
  sub->add_option("MODULE", *module, "module name")->required();
  sub->add_option("--timeout", *timeout, "seconds to wait for the module")->capture_default_str();
  sub->add_flag("--json", *json, "print the interface as JSON");
  sub->add_option("--lcm-url", *url, "LCM URL (default: $HIBRE_LCM_URL or hibre's)");
  sub->callback([&result, module, url, timeout, json] {
    result = run(*url, *module, *timeout, *json);
  });
}

}  // namespace hibre::cli
