// hibre-supervisor: `run MISSION` starts a mission's modules, sequences its
// tasks, watches over the modules, records the run and writes its summary;
// `check MISSION` only validates. ./hibre run and ./hibre demo call it.
// Exit: 0 the mission succeeded, 1 it failed, 2 bad input (the mission file,
// the command line, a module refusing its parameters).
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>

#include "app/interface_probe.hpp"
#include "app/console.hpp"
#include "app/mission_run.hpp"
#include "app/run_folder.hpp"
#include "hibre/lcmschema/registry.hpp"
#include "mission/mission_parser.hpp"
#include "run/run_paths.hpp"
#include "safe_text/safe_text.hpp"
#include "world/world_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace hibre;
using namespace hibre::supervisor;

std::atomic<int> g_signals{0};
extern "C" void on_signal(int) { g_signals.fetch_add(1); }

struct Args {
  std::string mission, out, world;
  std::optional<int64_t> seed;
  bool realtime = false;
  bool host_network = false;
  bool no_progress = false;
  bool force = false;
  bool out_given = false;
  double dead_after = 0.5;
  std::vector<std::string> log_exclude, log_decimate;  // channel patterns; CHANNEL=N
};

std::string self_exe() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<size_t>(n)) : "hibre-supervisor";
}

const std::string kRoot = HIBRE_SOURCE_DIR;

int bad_input(const std::string& what) {
  // Escaped: a message may quote a file's bytes (NUL, escape sequences).
  diagnostics().error(safe_text::printable(what));
  return kBadInput;
}

// The world as the simulator will read it (sim/world's loader), so that a
// world it would refuse is refused here, before any process starts.
void check_world(const std::string& world_file) {
  try {
    world::load_world(world_file);
  } catch (const mission::MissionError&) {
    throw;  // the loader's "file:line: what"
  } catch (const std::exception& e) {
    throw mission::MissionError({world_file, 0, 0}, e.what());
  }
}

// Reads and checks everything that can be checked before anything starts.
struct Prepared {
  mission::Mission mission;
  std::string world_file;
  RunPlan plan;
};

Prepared prepare(const Args& a, const std::string& out_dir, InterfaceBook* book) {
  Prepared p;
  const std::string file = mission::find_mission(a.mission, kRoot + "/supervisor/missions");
  p.mission = mission::parse_mission_file(file);
  const std::string worlds = kRoot + "/sim/worlds";
  p.world_file = a.world.empty()
                     ? mission::resolve_world(p.mission, worlds)
                     : mission::resolve_world(a.world, worlds, fs::current_path().string(),
                                              {"--world", 0, 0});
  p.world_file = fs::absolute(p.world_file).lexically_normal().string();
  check_world(p.world_file);
  RunSettings s;
  s.clock = a.realtime ? mission::ClockMode::wall : p.mission.clock;
  s.seed = a.seed;
  s.world_file = p.world_file;
  s.out_dir = out_dir;
  s.bin_dir = fs::path(self_exe()).parent_path().string();
  const char* path = std::getenv("PATH");
  s.path_env = path ? path : "";
  p.plan = plan_run(p.mission, s);
  if (!book) return p;
  for (const auto& m : p.plan.modules) {
    const mission::ModuleSpec* spec = p.mission.module(m.name);
    try {
      book->add(m.name, probe_interface(m.process.argv), spec->where);
    } catch (const mission::MissionError&) {
      throw;
    } catch (const std::exception& e) {
      throw mission::MissionError(spec->where, "module '" + m.name + "': " + e.what());
    }
  }
  book->check(p.mission);
  return p;
}

// Sim-clock runs go into a private network namespace (tools/netns-run), so
// that parallel runs never hear each other; the process stays the same
// (exec), so Ctrl-C and exit codes work as before.
void isolate(int argc, char** argv) {
  const std::string netns = kRoot + "/tools/netns-run";
  std::vector<std::string> args{netns, self_exe()};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> cargs;
  for (auto& s : args) cargs.push_back(s.data());
  cargs.push_back(nullptr);
  ::execv(netns.c_str(), cargs.data());
  diagnostics().error("cannot run {}: {} (use --host-network to stay on this network)", netns,
                      std::strerror(errno));
}

int run(const Args& a, int argc, char** argv) {
  if (a.out_given && a.out.empty())
    return bad_input("--out: an empty folder name (leave --out out for runs/<mission>-<time>/)");
  LogFilterSpec log_filter;
  log_filter.exclude = a.log_exclude;
  for (const auto& d : a.log_decimate)
    if (auto err = add_decimation(log_filter, d); !err.empty()) return bad_input("--log-decimate " + err);
  try {
    LogFilter check_patterns(log_filter);
  } catch (const std::invalid_argument& e) {
    return bad_input(e.what());
  }
  Prepared p;
  try {
    p = prepare(a, "", nullptr);  // the file alone, before anything else
  } catch (const mission::MissionError& e) {
    return bad_input(e.what());
  }
  const bool lockstep = p.plan.lockstep;
  if (lockstep && !a.host_network && !std::getenv("HIBRE_IN_NETNS")) {
    isolate(argc, argv);
    return kBadInput;
  }
  std::string out_dir = a.out;
  if (out_dir.empty()) {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    out_dir = unique_dir(default_out_dir(kRoot, p.mission.name, local),
                         [](const std::string& d) { return fs::exists(d); });
  }
  out_dir = fs::absolute(out_dir).lexically_normal().string();
  static const lcmschema::Registry registry = lcmschema::Registry::hibre();
  InterfaceBook book(registry);
  try {
    p = prepare(a, out_dir, &book);
  } catch (const mission::MissionError& e) {
    return bad_input(e.what());
  }
  std::unique_ptr<RunFolder> folder;
  try {
    folder = std::make_unique<RunFolder>(out_dir, a.force);
  } catch (const std::runtime_error& e) {
    return bad_input(e.what());
  }
  std::error_code ec;
  fs::copy_file(p.mission.file, fs::path(out_dir) / "mission.yaml",
                fs::copy_options::overwrite_existing, ec);

  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::signal(SIGPIPE, SIG_IGN);

  RunConfig config;
  config.mission = &p.mission;
  config.plan = p.plan;
  config.book = &book;
  config.out_dir = out_dir;
  config.world_file = p.world_file;
  config.dead_after_s = a.dead_after;
  config.show_progress = !a.no_progress;
  config.tty = ::isatty(2) != 0;
  config.log_filter = log_filter;
  try {
    MissionRun mission_run(config);
    return mission_run.run(g_signals);
  } catch (const std::exception& e) {
    diagnostics().error(safe_text::printable(e.what()));
    return kFailure;
  }
}

int check(const Args& a) {
  static const lcmschema::Registry registry = lcmschema::Registry::hibre();
  InterfaceBook book(registry);
  try {
    Prepared p = prepare(a, "/tmp", &book);
    std::printf("%s: valid (%zu modules, %zu tasks, %s clock, world %s)\n", p.mission.file.c_str(),
                p.mission.modules.size(), p.mission.tasks.size(),
                p.plan.lockstep ? "sim" : "wall", p.world_file.c_str());
    return kSuccess;
  } catch (const mission::MissionError& e) {
    return bad_input(e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hibre-supervisor: runs missions (supervisor/missions/*.yaml)", "hibre-supervisor"};
  app.require_subcommand(1);
  Args a;
  auto add_mission = [&](CLI::App* sub) {
    sub->add_option("MISSION", a.mission, "a mission file, or a name in supervisor/missions/")
        ->required();
    sub->add_option("--world", a.world, "another world: a name in sim/worlds/ or a file");
    sub->add_flag("--realtime", a.realtime, "run on the wall clock (real time) instead of lockstep");
    sub->add_option("--seed", a.seed, "the simulator's seed (default: the mission's)")
        ->check(CLI::Range(int64_t{0}, int64_t{4294967295}));
  };
  CLI::App* run_cmd = app.add_subcommand(
      "run", "run a mission: exit 0 when it succeeded, 1 when it failed, 2 on bad input");
  add_mission(run_cmd);
  CLI::Option* out_opt =
      run_cmd->add_option("--out", a.out, "the run's folder (default: runs/<mission>-<time>/)");
  run_cmd->add_flag("--force", a.force,
                    "reuse an --out folder that holds an earlier run: empty it first");
  run_cmd->add_flag("--host-network", a.host_network,
                    "lockstep runs: stay on this host's network instead of a private network "
                    "namespace (then `hibre status` sees the run, and parallel runs interfere)");
  run_cmd->add_flag("--no-progress", a.no_progress, "no progress line on stderr");
  run_cmd->add_option("--dead-after", a.dead_after,
                      "seconds without a status poster after which a module is dead")
      ->check(CLI::Range(0.05, 60.0))
      ->capture_default_str();
  run_cmd->add_option("--log-exclude", a.log_exclude,
                      "leave a channel out of run.lcmlog (an LCM regular expression; repeatable)");
  run_cmd->add_option("--log-decimate", a.log_decimate,
                      "CHANNEL=N: log the first message of CHANNEL (a regular expression) and then "
                      "1 in N (repeatable)");
  run_cmd->footer(
      "\nWrites into the run's folder: run.lcmlog (every channel, LCM log format), summary.json, "
      "<module>.log (each module's output), supervisor.log, mission.yaml.");
  CLI::App* check_cmd = app.add_subcommand("check", "validate a mission (exit 0, or 2 with the line)");
  add_mission(check_cmd);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  a.out_given = out_opt->count() > 0;
  if (run_cmd->parsed()) return run(a, argc, argv);
  return check(a);
}
