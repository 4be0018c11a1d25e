// hibre-bench-barn (`./hibre bench barn`): the BARN protocol on the whole
// stack. Every trial is a real `hibre run MISSION --world W --seed S --out
// DIR` (the supervisor, the simulator and the modules as processes, in a
// network namespace of their own), --jobs of them at a time; each is judged
// from its run.lcmlog's ground truth (campaign.hpp) and the results go to
// DIR/barn.json. `merge OUT PART...` joins the barn.json of shards.
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include <CLI/CLI.hpp>

#include "barn/campaign.hpp"
#include "barn/reference_path.hpp"
#include "barn/truth_log.hpp"
#include "strict_yaml/error.hpp"

extern char** environ;

namespace {

using namespace hibre;
namespace fs = std::filesystem;

struct Options {
  std::string grids = std::string(HIBRE_BARN_DATA_DIR) + "/barn_grids_300.txt";
  std::string meta = std::string(HIBRE_BARN_DATA_DIR) + "/barn_meta.json";
  std::string worlds, out, shard = "1/1", mission = "barn", robot = "jackal";
  int trials = 1, jobs = 2;
  bool drop_logs = false;
  uint32_t seed = 1;
};

// Read once, at the start: a rebuild during a long campaign replaces the
// executable, and /proc/self/exe then names a deleted file.
const std::string& self_dir() {
  static const std::string dir = fs::canonical("/proc/self/exe").parent_path().string();
  return dir;
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  if (!f) throw std::runtime_error(p.string() + ": cannot write");
}

// Starts one trial's `hibre-supervisor run`, its output to log; returns its pid.
pid_t start_run(const Options& o, const barn::RunPlan& t, const fs::path& world, const fs::path& run_dir,
                const fs::path& log) {
  const std::string exe = self_dir() + "/hibre-supervisor";
  std::vector<std::string> args{exe, "run", o.mission, "--world", world.string(), "--seed",
                                std::to_string(t.seed), "--out", run_dir.string(), "--force"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  // Without HIBRE_IN_NETNS (set when `hibre bench` put this runner in a
  // namespace), the supervisor moves into a namespace of its own: parallel
  // trials must not hear each other's lockstep.
  std::vector<char*> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "HIBRE_IN_NETNS=", 15) != 0) env.push_back(*e);
  env.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(exe + ": cannot start: " + std::strerror(rc));
  return pid;
}

int run_campaign(const Options& o) {
  const barn::Protocol protocol = barn::load_protocol(o.meta);
  const std::vector<world::BarnGrid> grids = world::load_barn_grids(o.grids);
  const std::vector<int> worlds = barn::select_worlds(o.worlds, static_cast<int>(grids.size()), protocol);
  const barn::Shard shard = barn::parse_shard(o.shard);
  const std::vector<barn::RunPlan> plan = barn::plan_trials(worlds, o.trials, o.seed, shard);
  const fs::path out = o.out.empty() ? fs::path("runs") / ("barn-" + std::to_string(std::time(nullptr))) : fs::path(o.out);
  fs::create_directories(out / "worlds");
  fs::create_directories(out / "runs");
  const std::string grids_abs = fs::absolute(o.grids).string();

  std::map<int, double> reference;  // L per world, from our A*
  for (int w : worlds) {
    const auto path = barn::reference_path(grids[static_cast<size_t>(w)], protocol.start, protocol.goal);
    reference[w] = path ? path->length : 0;
  }
  std::vector<barn::RunResult> results(plan.size());
  std::map<pid_t, size_t> running;
  size_t next = 0, done = 0;
  auto finish = [&](pid_t pid, int status) {
    const size_t i = running.at(pid);
    running.erase(pid);
    const barn::RunPlan& t = plan[i];
    const fs::path run_dir = out / "runs" / t.name;
    std::string error;
    const auto truth = barn::read_truth((run_dir / "run.lcmlog").string(), &error);
    results[i] = barn::judge(t, truth, protocol, reference[t.world]);
    results[i].run_dir = run_dir.string();
    // A camera run logs ~3 MB per simulated second: once judged, the log may go.
    if (o.drop_logs) fs::remove(run_dir / "run.lcmlog");
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code >= 2) results[i].message = "hibre run exited " + std::to_string(code) + " (see " + t.name + ".txt)";
    if (!error.empty()) results[i].message += (results[i].message.empty() ? "" : "; ") + error;
    // Why a run ended short of the goal is the mission's outcome (an
    // exception's name, a timeout, a dead module): said beside BARN's.
    if (results[i].outcome != "success") {
      std::ifstream f(run_dir / "summary.json");
      const nlohmann::json sm = nlohmann::json::parse(f, nullptr, false);
      if (sm.is_object() && sm.contains("outcome") && sm["outcome"].is_string()) {
        const std::string why = "mission: " + sm["outcome"].get<std::string>();
        results[i].message = results[i].message.empty() ? why : why + "; " + results[i].message;
      }
    }
    ++done;
    std::fprintf(stderr, "[%zu/%zu] world %d trial %d: %s in %.1f s%s\n", done, plan.size(), t.world, t.trial,
                 results[i].outcome.c_str(), results[i].time,
                 results[i].message.empty() ? "" : (" (" + results[i].message + ")").c_str());
  };
  while (done < plan.size()) {
    while (next < plan.size() && running.size() < static_cast<size_t>(o.jobs)) {
      const barn::RunPlan& t = plan[next];
      const fs::path world = out / "worlds" / ("barn_" + std::to_string(t.world) + ".yaml");
      if (!fs::exists(world)) write_file(world, barn::world_file_text(grids_abs, t.world, o.robot, protocol));
      running[start_run(o, t, world, out / "runs" / t.name, out / "runs" / (t.name + ".txt"))] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (running.count(pid)) finish(pid, status);
  }
  const nlohmann::json about = {{"grids", grids_abs}, {"mission", o.mission}, {"robot", o.robot},
                                {"shard", o.shard}, {"base_seed", o.seed}, {"trials_per_world", o.trials}};
  const nlohmann::json j = barn::to_json(results, about);
  write_file(out / "barn.json", j.dump(2) + "\n");
  std::printf("%s", barn::table(j).c_str());
  std::printf("barn.json: %s\n", (out / "barn.json").string().c_str());
  return 0;
}

int run_merge(const std::string& out, const std::vector<std::string>& parts) {
  std::vector<std::pair<std::string, nlohmann::json>> docs;
  for (const auto& p : parts) {
    std::ifstream f(p);
    if (!f) throw std::invalid_argument(p + ": cannot open");
    try {
      docs.emplace_back(p, nlohmann::json::parse(f));
    } catch (const nlohmann::json::parse_error& e) {
      throw std::invalid_argument(p + ": not JSON: " + e.what());
    }
  }
  const nlohmann::json j = barn::merge(docs);
  fs::create_directories(out);
  write_file(fs::path(out) / "barn.json", j.dump(2) + "\n");
  std::printf("%s", barn::table(j).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("hibre bench barn: the BARN protocol on the whole stack (docs/barn.md)");
  Options o;
  app.add_option("--grids", o.grids, "a grid file in BARN's format (default: BARN's 300 worlds)");
  app.add_option("--meta", o.meta, "the protocol's start, goal, radius, timeout (barn_meta.json)");
  app.add_option("--worlds", o.worlds, "all, eval, or a list 0,6,10-12 (default: eval for 300 worlds, else all)");
  app.add_option("--trials", o.trials, "trials per world; trial k has seed --seed + k");
  app.add_option("--seed", o.seed, "the first trial's seed");
  app.add_option("--out", o.out, "the folder for barn.json, worlds/ and runs/ (default: runs/barn-<time>)");
  app.add_option("--shard", o.shard, "run only shard K of N of the trials (merge the parts after)");
  app.add_option("--mission", o.mission, "the mission of a trial (a name in supervisor/missions/ or a file)");
  app.add_option("--robot", o.robot, "the robot preset of the worlds");
  app.add_flag("--drop-logs", o.drop_logs, "delete each trial's run.lcmlog once judged (keeps summary.json)");
  app.add_option("--jobs", o.jobs, "trials at once")->check(CLI::Range(1, 64));
  std::string merge_out;
  std::vector<std::string> parts;
  auto* merge = app.add_subcommand("merge", "join the barn.json of shards into OUT/barn.json");
  merge->add_option("OUT", merge_out, "the merged result's folder")->required();
  merge->add_option("PARTS", parts, "barn.json files of the shards")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    self_dir();
    if (*merge) return run_merge(merge_out, parts);
    return run_campaign(o);
  } catch (const strict_yaml::Error& e) {
    std::fprintf(stderr, "hibre bench barn: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "hibre bench barn: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hibre bench barn: %s\n", e.what());
    return 1;
  }
}
