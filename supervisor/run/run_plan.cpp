#include "run/run_plan.hpp"
#include "safe_text/safe_text.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "mission/mission_error.hpp"
#include "run/summary.hpp"

namespace hibre::supervisor {
namespace {

namespace fs = std::filesystem;
using mission::MissionError;

bool is_executable_file(const fs::path& p) {
  struct stat st{};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

std::string join(const std::vector<std::string>& names, const char* sep) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : sep) + n;
  return out;
}

std::string module_key(const mission::Mission& m, const mission::ModuleSpec& spec) {
  for (size_t i = 0; i < m.modules.size(); ++i)
    if (&m.modules[i] == &spec) return "modules[" + std::to_string(i) + "]";
  return "module '" + spec.name + "'";
}

}  // namespace

const ModuleLaunch* RunPlan::find(const std::string& name) const {
  for (const auto& m : modules)
    if (m.name == name) return &m;
  return nullptr;
}

std::optional<std::string> find_binary(const std::string& binary, const std::string& base_dir,
                                       const std::string& bin_dir, const std::string& path_env) {
  if (binary.empty()) return std::nullopt;
  if (binary.find('/') != std::string::npos) {
    fs::path p(binary);
    if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
    if (is_executable_file(p)) return fs::absolute(p).lexically_normal().string();
    return std::nullopt;
  }
  std::vector<std::string> dirs;
  if (!bin_dir.empty()) dirs.push_back(bin_dir);
  std::stringstream path(path_env);
  for (std::string dir; std::getline(path, dir, ':');) dirs.push_back(dir.empty() ? "." : dir);
  for (const auto& dir : dirs) {
    const fs::path p = fs::path(dir) / binary;
    if (is_executable_file(p)) return fs::absolute(p).lexically_normal().string();
  }
  return std::nullopt;
}

launcher::RestartPolicy to_launcher_policy(const mission::RestartSpec& r) {
  launcher::RestartPolicy p;
  switch (r.when) {
    case mission::RestartSpec::When::never:
      p.when = launcher::RestartPolicy::When::never;
      break;
    case mission::RestartSpec::When::on_failure:
      p.when = launcher::RestartPolicy::When::on_failure;
      break;
    case mission::RestartSpec::When::always:
      p.when = launcher::RestartPolicy::When::always;
      break;
  }
  p.max_restarts = r.max_restarts;
  auto ms = [](double s) { return std::chrono::milliseconds(static_cast<long long>(s * 1000.0 + 0.5)); };
  p.initial_delay = ms(r.initial_delay_s);
  p.max_delay = ms(r.max_delay_s);
  p.factor = r.factor;
  return p;
}

RunPlan plan_run(const mission::Mission& m, const RunSettings& settings) {
  const bool lockstep = settings.clock == mission::ClockMode::sim;
  const char* clock = lockstep ? "sim" : "wall";
  const std::string base_dir = fs::path(m.file).parent_path().string();
  const mission::ModuleSpec* sim = m.module(kSimModule);
  if (lockstep && sim == nullptr)
    throw MissionError(m.clock_where,
                       "clock: sim (lockstep) needs a module named 'sim' (binary hibre-sim) to be "
                       "the clock source; add it, or use clock: wall");

  RunPlan plan;
  plan.lockstep = lockstep;
  std::vector<std::string> members;
  for (const auto& spec : m.modules) {
    const std::string key = module_key(m, spec);
    if (spec.name == kSupervisorName)
      throw MissionError(spec.where, key + ".name: 'supervisor' is the supervisor's own name (it "
                                           "takes part in the lockstep); choose another");
    const bool is_sim = spec.name == kSimModule;
    if (is_sim && spec.restart.when != mission::RestartSpec::When::never)
      throw MissionError(spec.where, key + ".restart: the simulator cannot be restarted (the "
                                           "world's state would be lost); remove `restart`");
    auto exe = find_binary(spec.binary, base_dir, settings.bin_dir, settings.path_env);
    if (!exe) {
      std::string where = spec.binary.find('/') != std::string::npos
                              ? "no executable file " + (fs::path(base_dir) / spec.binary).string()
                              : "not found in " + settings.bin_dir + " nor in PATH";
      throw MissionError(spec.where, key + ".binary: '" + spec.binary + "': " + where);
    }
    ModuleLaunch launch;
    launch.name = spec.name;
    launch.is_sim = is_sim;
    launch.lockstep = lockstep && !is_sim;
    launcher::ProcessSpec& p = launch.process;
    p.name = spec.name;
    p.argv = {*exe};
    p.output_path = (fs::path(settings.out_dir) / (spec.name + ".log")).string();
    p.restart = to_launcher_policy(spec.restart);
    // Marks every process of the run (children's children too), so that
    // tools and tests can find what belongs to it.
    p.env["HIBRE_RUN_DIR"] = settings.out_dir;
    if (launch.lockstep) members.push_back(spec.name);
    if (!is_sim) {
      p.argv.insert(p.argv.end(), {"--name", spec.name, "--clock", clock});
      if (!spec.parameters.empty()) p.argv.insert(p.argv.end(), {"--params", safe_text::dump_json(spec.parameters)});
    }
    plan.modules.push_back(std::move(launch));
  }
  if (lockstep) members.push_back(kSupervisorName);
  plan.lockstep_members = members;

  // The sim last: in lockstep it waits for the others anyway, and started
  // last it finds them subscribed to its ticks.
  for (auto it = plan.modules.begin(); it != plan.modules.end(); ++it) {
    if (!it->is_sim) continue;
    ModuleLaunch launch = std::move(*it);
    plan.modules.erase(it);
    nlohmann::json params = sim->parameters;
    if (settings.seed) {
      params["seed"] = *settings.seed;
    } else if (!params.contains("seed")) {
      params["seed"] = m.seed;
    }
    plan.seed = params["seed"].is_number_integer() ? params["seed"].get<int64_t>() : m.seed;
    auto& argv = launch.process.argv;
    argv.insert(argv.end(), {"--world", settings.world_file, "--clock", clock});
    if (lockstep) argv.insert(argv.end(), {"--modules", join(members, ",")});
    argv.insert(argv.end(), {"--params", safe_text::dump_json(params)});
    // Stopping the sim may wait for one lockstep step to time out.
    launch.process.stop_grace = std::chrono::milliseconds(4000);
    plan.modules.push_back(std::move(launch));
    break;
  }
  if (!sim) plan.seed = settings.seed.value_or(m.seed);
  return plan;
}

}  // namespace hibre::supervisor
