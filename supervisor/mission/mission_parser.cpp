#include "mission/mission_parser.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "mission/yaml_json.hpp"
#include "strict_yaml/load.hpp"
#include "strict_yaml/map.hpp"
#include "strict_yaml/node.hpp"

namespace hibre::mission {

using strict_yaml::Map;
using strict_yaml::as_integer;
using strict_yaml::as_string;

namespace {

namespace fs = std::filesystem;

const std::regex kModuleName("[A-Za-z][A-Za-z0-9_-]*");  // also an LCM channel part
const std::regex kServiceName("[A-Za-z][A-Za-z0-9_]*");
const std::regex kTaskName("[A-Za-z0-9][A-Za-z0-9_.-]*");
const std::regex kExceptionName("[A-Za-z_][A-Za-z0-9_]*");

void require_name(const Map& f, const std::string& key, const std::string& value,
                  const std::regex& pattern, const char* rule) {
  if (!std::regex_match(value, pattern))
    f.fail(key, "'" + value + "' is not a valid name (" + rule + ")");
}

ExceptionPolicy::Action parse_action(const YAML::Node& node, const std::string& file,
                                     const std::string& what, bool allow_retry) {
  const std::string s = as_string(node, file, what);
  if (s == "abort") return ExceptionPolicy::Action::abort;
  if (s == "skip") return ExceptionPolicy::Action::skip;
  if (s == "retry" && allow_retry) strict_yaml::fail(node, file, what, "retry needs a count: {retry: N}");
  strict_yaml::fail(node, file, what,
                    std::string("expected ") +
                        (allow_retry ? "abort, skip or {retry: N}" : "abort or skip") + ", got '" + s +
                        "'");
}

ExceptionPolicy parse_policy(const YAML::Node& node, const std::string& file,
                             const std::string& what) {
  ExceptionPolicy p;
  if (!node.IsMap()) {
    p.action = parse_action(node, file, what, true);
    return p;
  }
  const Map f(node, file, what, {"retry", "then"});
  const int64_t n = f.integer("retry");
  if (n < 1 || n > 1000) f.fail("retry", "must be between 1 and 1000");
  p.action = ExceptionPolicy::Action::retry;
  p.retries = static_cast<int>(n);
  if (f.has("then")) p.then = parse_action(f.node("then"), file, f.path("then"), false);
  return p;
}

PolicyTable parse_policy_table(const YAML::Node& node, const std::string& file,
                               const std::string& what) {
  PolicyTable table;
  if (!node.IsDefined() || node.IsNull()) return table;
  if (!node.IsMap()) strict_yaml::fail(node, file, what, "expected a map of exception: policy");
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = as_string(it->first, file, what + " key");
    if (!seen.insert(name).second) strict_yaml::fail(it->first, file, what, "key '" + name + "' appears twice");
    if (!std::regex_match(name, kExceptionName))
      strict_yaml::fail(it->first, file, what,
                        "'" + name + "' is not an exception name (letters, digits, _)");
    const ExceptionPolicy p = parse_policy(it->second, file, what + "." + name);
    if (name == "default") {
      table.fallback = p;
    } else {
      table.by_exception[name] = p;
    }
  }
  return table;
}

RestartSpec parse_restart(const YAML::Node& node, const std::string& file,
                          const std::string& what) {
  RestartSpec r;
  auto when = [&](const YAML::Node& n, const std::string& w) {
    const std::string s = as_string(n, file, w);
    if (s == "never") return RestartSpec::When::never;
    if (s == "on_failure") return RestartSpec::When::on_failure;
    if (s == "always") return RestartSpec::When::always;
    strict_yaml::fail(n, file, w, "expected never, on_failure or always, got '" + s + "'");
  };
  if (!node.IsMap()) {  // the short form: `restart: on_failure`
    r.when = when(node, what);
    return r;
  }
  const Map f(node, file, what, {"when", "max_restarts", "initial_delay_s", "max_delay_s", "factor"});
  r.when = when(f.node("when"), f.path("when"));
  if (auto n = f.optional_integer("max_restarts")) {
    if (*n < 0 || *n > 1000) f.fail("max_restarts", "must be 0..1000");
    r.max_restarts = static_cast<int>(*n);
  }
  if (auto d = f.optional_non_negative("initial_delay_s")) r.initial_delay_s = *d;
  if (auto d = f.optional_positive("max_delay_s")) r.max_delay_s = *d;
  if (r.max_delay_s < r.initial_delay_s)
    f.fail(f.has("max_delay_s") ? "max_delay_s" : "initial_delay_s",
           "max_delay_s is less than initial_delay_s");
  if (auto x = f.optional_number("factor")) {
    if (*x < 1) f.fail("factor", "must be >= 1");
    r.factor = *x;
  }
  return r;
}

nlohmann::json parse_object(const Map& f, const std::string& key) {
  if (!f.has(key)) return nlohmann::json::object();
  const YAML::Node node = f.node(key);
  if (!node.IsMap()) f.fail(key, "expected a map of name: value");
  return yaml_to_json(node, f.file(), f.path(key));
}

ModuleSpec parse_module(const YAML::Node& node, const std::string& file, size_t index) {
  const Map f(node, file, "modules[" + std::to_string(index) + "]",
              {"name", "binary", "parameters", "restart"});
  ModuleSpec m;
  m.where = f.where();
  m.name = f.text("name");
  require_name(f, "name", m.name, kModuleName, "a letter, then letters, digits, _ or -");
  m.binary = f.text("binary");
  m.parameters = parse_object(f, "parameters");
  if (f.has("restart")) m.restart = parse_restart(f.node("restart"), file, f.path("restart"));
  return m;
}

Request parse_request(const Map& f, const std::vector<ModuleSpec>& modules) {
  Request r;
  r.module = f.text("module");
  bool known = false;
  std::vector<std::string> names;
  for (const auto& m : modules) {
    known = known || m.name == r.module;
    names.push_back(m.name);
  }
  if (!known) {
    std::string message = "'" + r.module + "' is not in the module list (" + strict_yaml::joined(names) + ")";
    const std::string hint = strict_yaml::nearest(r.module, names);
    if (!hint.empty()) message += "; did you mean '" + hint + "'?";
    f.fail("module", message);
  }
  r.service = f.text("service");
  require_name(f, "service", r.service, kServiceName, "a letter, then letters, digits or _");
  r.args = parse_object(f, "args");
  return r;
}

TaskSpec parse_task(const YAML::Node& node, const std::string& file, size_t index,
                    const std::vector<ModuleSpec>& modules) {
  const Map f(node, file, "tasks[" + std::to_string(index) + "]",
              {"name", "module", "service", "args", "timeout_s", "on_exception"});
  TaskSpec t;
  t.where = f.where();
  t.request = parse_request(f, modules);
  if (auto name = f.optional_text("name")) {
    t.name = *name;
    require_name(f, "name", t.name, kTaskName, "letters, digits, _, . or -");
  }
  t.timeout_s = f.positive("timeout_s");
  t.on_exception = parse_policy_table(f.get("on_exception"), file, f.path("on_exception"));
  return t;
}

// Tasks without a name are called module.service, numbered when repeated
// (base.SetVelocity, base.SetVelocity-2, ...). Written names must be unique.
void name_tasks(std::vector<TaskSpec>& tasks) {
  std::map<std::string, const TaskSpec*> written;
  for (const auto& t : tasks) {
    if (t.name.empty()) continue;
    auto [it, fresh] = written.emplace(t.name, &t);
    if (!fresh)
      throw MissionError(t.where, "task name '" + t.name +
                                      "' is already used by the task at line " +
                                      std::to_string(it->second->where.line));
  }
  std::map<std::string, int> uses;
  for (auto& t : tasks) {
    if (!t.name.empty()) continue;
    const std::string base = t.request.module + "." + t.request.service;
    std::string name;
    do {
      const int n = ++uses[base];
      name = n == 1 ? base : base + "-" + std::to_string(n);
    } while (written.count(name) != 0);
    t.name = name;
    written.emplace(name, &t);
  }
}

SuccessCriteria parse_success(const YAML::Node& node, const std::string& file) {
  SuccessCriteria s;
  if (!node.IsDefined() || node.IsNull()) return s;
  const Map f(node, file, "success",
              {"outcome", "max_collisions", "min_clearance_m", "max_final_feature_error_px",
               "max_features_out_of_view_frames", "max_sim_time_s", "max_final_distance_from_start_m"});
  if (auto o = f.optional_text("outcome")) {
    require_name(f, "outcome", *o, kExceptionName, "letters, digits, _");
    s.outcome = *o;
  }
  auto count = [&](const char* key) {
    auto v = f.optional_integer(key);
    if (v && *v < 0) f.fail(key, "must be >= 0, got " + std::to_string(*v));
    return v;
  };
  if (auto c = count("max_collisions")) s.max_collisions = *c;
  s.min_clearance_m = f.optional_non_negative("min_clearance_m");
  s.max_final_feature_error_px = f.optional_non_negative("max_final_feature_error_px");
  s.max_features_out_of_view_frames = count("max_features_out_of_view_frames");
  s.max_sim_time_s = f.optional_positive("max_sim_time_s");
  s.max_final_distance_from_start_m = f.optional_non_negative("max_final_distance_from_start_m");
  return s;
}

std::vector<YAML::Node> list(const Map& f, const std::string& key) {
  const YAML::Node node = f.node(key);
  if (!node.IsSequence()) f.fail(key, "expected a list (lines starting with -)");
  if (node.size() == 0) f.fail(key, "must not be empty");
  return {node.begin(), node.end()};
}

}  // namespace

Mission parse_mission_text(const std::string& yaml, const std::string& file) {
  // Bounded (size, aliases, depth) before anything walks it: `args` and
  // `parameters` are expanded into JSON.
  const YAML::Node root = strict_yaml::load_text(yaml, file);
  if (!root.IsDefined() || root.IsNull()) throw MissionError({file, 0, 0}, "the file is empty");
  const Map f(root, file, "",
              {"name", "description", "world", "clock", "timeout_s", "seed", "modules", "tasks",
               "on_exception", "stop", "success"});
  Mission m;
  m.file = file;
  m.name = f.optional_text("name").value_or(fs::path(file).stem().string());
  m.description = f.optional_text("description").value_or("");
  m.world = f.text("world");
  m.world_where = f.where("world");
  m.clock_where = f.where("clock");
  if (auto clock = f.optional_text("clock")) {
    if (*clock == "sim") {
      m.clock = ClockMode::sim;
    } else if (*clock == "wall") {
      m.clock = ClockMode::wall;
    } else {
      f.fail("clock", "expected sim (lockstep) or wall (real time), got '" + *clock + "'");
    }
  }
  m.timeout_s = f.positive("timeout_s");
  if (auto seed = f.optional_integer("seed")) {
    if (*seed < 0) f.fail("seed", "must be >= 0, got " + std::to_string(*seed));
    m.seed = *seed;
  }

  // Modules first: tasks and the stop request are checked against them.
  const std::vector<YAML::Node> modules = list(f, "modules");
  for (size_t i = 0; i < modules.size(); ++i) {
    ModuleSpec spec = parse_module(modules[i], file, i);
    if (const ModuleSpec* other = m.module(spec.name))
      throw MissionError(spec.where, "module '" + spec.name + "' is already listed at line " +
                                         std::to_string(other->where.line));
    m.modules.push_back(std::move(spec));
  }
  const std::vector<YAML::Node> tasks = list(f, "tasks");
  for (size_t i = 0; i < tasks.size(); ++i)
    m.tasks.push_back(parse_task(tasks[i], file, i, m.modules));
  name_tasks(m.tasks);
  m.on_exception = parse_policy_table(f.get("on_exception"), file, "on_exception");

  const YAML::Node stop = f.get("stop");
  m.stop_where = f.where("stop");
  if (stop.IsScalar() && stop.Scalar() == "none") {
    m.stop.reset();
  } else if (stop.IsDefined()) {
    m.stop = parse_request(Map(stop, file, "stop", {"module", "service", "args"}), m.modules);
  } else if (m.module("base") != nullptr) {
    m.stop = Request{"base", "Stop", nlohmann::json::object()};
  }
  m.success = parse_success(f.get("success"), file);
  check_point_counts(m);
  return m;
}

Mission parse_mission_file(const std::string& path) {
  std::string text;
  try {
    text = strict_yaml::read_file(path);
  } catch (const MissionError& e) {
    if (e.message() == "cannot read the file") throw MissionError({path, 0, 0}, "cannot read the mission file");
    throw;
  }
  return parse_mission_text(text, path);
}

std::string find_mission(const std::string& name_or_path, const std::string& missions_dir) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  if (name_or_path.find('/') == std::string::npos) {
    for (const std::string& candidate : {name_or_path + ".yaml", name_or_path}) {
      const fs::path p = fs::path(missions_dir) / candidate;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  }
  std::set<std::string> available;
  for (const auto& entry : fs::directory_iterator(missions_dir, ec))
    if (entry.path().extension() == ".yaml") available.insert(entry.path().stem().string());
  std::string names;
  for (const auto& n : available) names += (names.empty() ? "" : ", ") + n;
  throw MissionError({name_or_path, 0, 0}, "no such mission file, and no mission of that name in " +
                                               missions_dir + " (available: " + names + ")");
}

std::string resolve_world(const std::string& world, const std::string& worlds_dir,
                          const std::string& base_dir, const SourceLocation& where) {
  const bool is_path =
      world.find('/') != std::string::npos || fs::path(world).extension() == ".yaml";
  fs::path p = is_path ? fs::path(world) : fs::path(worlds_dir) / (world + ".yaml");
  if (is_path && p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw MissionError(where, "world '" + world + "': no world file " + p.string());
  return p.string();
}

std::string resolve_world(const Mission& mission, const std::string& worlds_dir) {
  return resolve_world(mission.world, worlds_dir, fs::path(mission.file).parent_path().string(),
                       mission.world_where);
}

}  // namespace hibre::mission
