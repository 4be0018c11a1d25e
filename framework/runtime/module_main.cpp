#include "runtime/module_main.hpp"

#include <exception>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "runtime/logging.hpp"
#include "runtime/module.hpp"
#include "safe_text/safe_text.hpp"

namespace hibre::rt {

namespace {
// "name=value" -> (name, value), value parsed as JSON, or taken as a string
// when it is not JSON (so that --param mode=fast works without quotes).
std::pair<std::string, nlohmann::json> parse_assignment(const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::runtime_error("'" + a + "' is not NAME=VALUE");
  const std::string value = a.substr(eq + 1);
  nlohmann::json v = nlohmann::json::parse(value, nullptr, false);
  if (v.is_discarded()) v = value;
  return {a.substr(0, eq), v};
}
}  // namespace

void apply_parameters(Parameters& params, const std::vector<std::string>& assignments,
                      const std::string& json_object) {
  if (!json_object.empty()) {
    auto j = nlohmann::json::parse(json_object, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw std::runtime_error("--params is not a JSON object: " + json_object);
    for (auto& [k, v] : j.items())
      if (auto err = params.set(k, v)) throw std::runtime_error("parameter " + *err);
  }
  for (const auto& p : assignments) {
    auto [k, v] = parse_assignment(p);
    if (auto err = params.set(k, v)) throw std::runtime_error("parameter " + *err);
  }
}

int module_main(ModuleSpec& spec, int argc, char** argv) { return module_main(spec, argc, argv, {}); }

int module_main(ModuleSpec& spec, int argc, char** argv, const MainExtension& extension) {
  CLI::App app{spec.doc(), "hibre-" + spec.name()};
  std::string name = spec.name();
  std::string clock = extension.default_clock;
  std::string url;
  std::string params_json;
  std::vector<std::string> params;
  std::vector<std::string> remaps;
  bool print_interface = false;
  std::string log_level = "info";
  app.add_option("--name", name, "instance name (channels HIBRE/<name>/...)");
  app.add_option("--clock", clock, "wall: real time; sim: lockstep on HIBRE/clock/tick")
      ->check(CLI::IsMember({"wall", "sim"}));
  app.add_option("--lcm-url", url, "LCM URL (default: $HIBRE_LCM_URL or " + default_lcm_url() + ")");
  app.add_option("--param", params, "set a parameter: NAME=JSON (repeatable)");
  app.add_option("--params", params_json, "set parameters from a JSON object");
  app.add_option("--remap", remaps, "read an input from another channel: NAME=CHANNEL");
  std::vector<std::string> levels;
  for (const char* const* l = log_level_names(); *l; ++l) levels.emplace_back(*l);
  app.add_option("--log-level", log_level, "least level logged on stderr")
      ->check(CLI::IsMember(levels))
      ->capture_default_str();
  app.add_flag("--interface", print_interface, "print the module's interface as JSON and exit");
  app.footer("\n" + spec.interface_text(spec.name()));
  if (extension.add_options) extension.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (print_interface) {
    std::cout << safe_text::dump_json(spec.interface_json(name), 2) << "\n";
    return 0;
  }
  init_logging(name, log_level);
  try {
    apply_parameters(spec.params(), params, params_json);
    if (extension.prepare) extension.prepare(spec);
    ModuleOptions options;
    options.name = name;
    options.clock = clock == "sim" ? ClockMode::Sim : ClockMode::Wall;
    for (const auto& r : remaps) {
      const auto eq = r.find('=');
      if (eq == std::string::npos) throw std::runtime_error("--remap '" + r + "' is not NAME=CHANNEL");
      options.remap[r.substr(0, eq)] = r.substr(eq + 1);
    }
    Bus bus(url);
    std::optional<Module> module;  // an extension's run makes its own
    if (!extension.run) module.emplace(spec, bus, options);
    Module::install_signal_handlers();
    spdlog::info("hibre-{}: running as '{}' ({} clock, period {:.3g} s) on {}", spec.name(), name,
                 clock, spec.period_s(), bus.url());
    if (extension.run) return extension.run(spec, bus, options);
    module->run();
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("hibre-{}: {}", spec.name(), e.what());
    return 2;
  }
}

}  // namespace hibre::rt
