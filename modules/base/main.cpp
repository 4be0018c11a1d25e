// hibre-base. The command line is module_main's (--help, --interface, --name,
// --clock, --lcm-url, --param, --params, --remap); the main is not the usual
// three lines only because the motor commands go out on the hardware's channel
// (HIBRE_HW/motors), not as a poster, and the runtime has no declared outputs
// yet: this main owns the Bus so that it can hand it to the module. When
// ModuleSpec gains outputs, this becomes `return rt::module_main(spec, argc, argv);`.
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "base/base_module.hpp"
#include "module.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace hibre;
  rt::ModuleSpec spec = base::make_spec();
  CLI::App app{spec.doc(), "hibre-base"};
  std::string name = spec.name(), clock = "wall", url, params_json;
  std::vector<std::string> params, remaps;
  bool print_interface = false;
  app.add_option("--name", name, "instance name (channels HIBRE/<name>/...)");
  app.add_option("--clock", clock, "wall: real time; sim: lockstep on HIBRE/clock/tick")
      ->check(CLI::IsMember({"wall", "sim"}));
  app.add_option("--lcm-url", url, "LCM URL (default: $HIBRE_LCM_URL or " + rt::default_lcm_url() + ")");
  app.add_option("--param", params, "set a parameter: NAME=JSON (repeatable)");
  app.add_option("--params", params_json, "set parameters from a JSON object");
  app.add_option("--remap", remaps, "read an input from another channel: NAME=CHANNEL");
  app.add_flag("--interface", print_interface, "print the module's interface as JSON and exit");
  app.footer("\n" + spec.interface_text(spec.name()));
  CLI11_PARSE(app, argc, argv);
  if (print_interface) {
    std::cout << spec.interface_json(name).dump(2) << "\n";
    return 0;
  }
  try {
    auto set = [&](const std::string& key, const nlohmann::json& value) {
      if (auto err = spec.params().set(key, value)) throw std::runtime_error("parameter " + *err);
    };
    if (!params_json.empty()) {
      auto j = nlohmann::json::parse(params_json, nullptr, false);
      if (j.is_discarded() || !j.is_object())
        throw std::runtime_error("--params is not a JSON object: " + params_json);
      for (auto& [k, v] : j.items()) set(k, v);
    }
    for (const auto& p : params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0) throw std::runtime_error("'" + p + "' is not NAME=VALUE");
      auto v = nlohmann::json::parse(p.substr(eq + 1), nullptr, false);
      set(p.substr(0, eq), v.is_discarded() ? nlohmann::json(p.substr(eq + 1)) : v);
    }
    rt::ModuleOptions options;
    options.name = name;
    options.clock = clock == "sim" ? rt::ClockMode::Sim : rt::ClockMode::Wall;
    for (const auto& r : remaps) {
      const auto eq = r.find('=');
      if (eq == std::string::npos) throw std::runtime_error("--remap '" + r + "' is not NAME=CHANNEL");
      options.remap[r.substr(0, eq)] = r.substr(eq + 1);
    }
    rt::Bus bus(url);
    base::attach_motors_bus(spec, bus);
    rt::Module module(spec, bus, options);
    rt::Module::install_signal_handlers();
    std::fprintf(stderr, "hibre-base: running as '%s' (%s clock, period %.3g s) on %s\n", name.c_str(),
                 clock.c_str(), spec.period_s(), bus.url().c_str());
    module.run();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hibre-base: %s\n", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // e.g. the default robot preset cannot be read
    std::fprintf(stderr, "hibre-base: %s\n", e.what());
    return 2;
  }
}
