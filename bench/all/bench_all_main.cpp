// hibre-bench-all (`./hibre bench all [--out DIR] [--quick]`): every
// benchmark and the whole system, in one table.
//  - every other hibre-bench-NAME of the build whose --help offers --json
//    (a benchmark added later is picked up as it is), with --quick when it
//    offers that too; its JSON goes to DIR/NAME.json;
//  - the whole system as a user runs it: the servo missions, fig12 and
//    fig14 (its target, x30, is the system's) with `hibre run`, lockstep: each run's
//    real-time factor, log bytes per simulated second, and every module
//    process's peak resident size, from its summary.json;
//  - DIR/bench-all.md and DIR/bench-all.json: every figure with its anchor
//    (measured in the same run, where the benchmark has one), ratio, target.
// It runs inside `hibre bench`'s private network namespace, as do the
// supervisor's runs (HIBRE_IN_NETNS).
#include <dirent.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "all/table.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string bin_dir() { return fs::canonical("/proc/self/exe").parent_path().string(); }

// Runs argv with stdout and stderr into `log`; returns its exit code (-1 if
// it could not start or was killed).
int run(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The benchmarks of the build (hibre-bench-*, not this one).
std::vector<std::string> benchmarks() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(bin_dir())) {
    const std::string n = e.path().filename().string();
    if (n.rfind("hibre-bench-", 0) == 0 && n != "hibre-bench-all") out.push_back(n.substr(12));
  }
  std::sort(out.begin(), out.end());
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hibre bench all: every benchmark and the whole system's figures in one table "
               "(Markdown and JSON)", "hibre bench all"};
  std::string out = "runs/bench-all";
  bool quick = false;
  app.add_option("--out", out, "the folder for bench-all.md, bench-all.json and each part's output")
      ->capture_default_str();
  app.add_flag("--quick", quick, "a short run: fig05, fig12 and fig14 only, benchmarks with --quick where they have it");
  CLI11_PARSE(app, argc, argv);
  std::error_code ec;
  fs::create_directories(fs::path(out) / "runs", ec);
  if (ec) {
    std::fprintf(stderr, "hibre bench all: cannot create %s: %s\n", out.c_str(), ec.message().c_str());
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<hibre::bench::Section> sections;
  int failures = 0;

  const auto names = benchmarks();
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    const std::string exe = bin_dir() + "/hibre-bench-" + n;
    const std::string help_log = (fs::path(out) / (n + ".help")).string();
    run({exe, "--help"}, help_log);
    const std::string help = read_text(help_log);
    fs::remove(help_log, ec);
    if (help.find("--json") == std::string::npos) {
      std::fprintf(stderr, "bench all: [%zu/%zu] %s: skipped (no --json: run `hibre bench %s`)\n", i + 1,
                   names.size(), n.c_str(), n.c_str());
      continue;
    }
    std::fprintf(stderr, "bench all: [%zu/%zu] %s ... (%.0f s so far)\n", i + 1, names.size(), n.c_str(),
                 seconds_since(t0));
    const std::string json_path = (fs::path(out) / (n + ".json")).string();
    std::vector<std::string> args{exe, "--json", json_path};
    if (quick && help.find("--quick") != std::string::npos) args.push_back("--quick");
    const int code = run(args, (fs::path(out) / (n + ".out")).string());
    try {
      sections.push_back({n, json::parse(read_text(json_path))});
    } catch (const std::exception&) {
      ++failures;
      std::fprintf(stderr, "bench all: %s exited %d without its JSON (see %s/%s.out)\n", n.c_str(), code,
                   out.c_str(), n.c_str());
    }
  }

  // The whole system: missions as `hibre run` runs them.
  std::vector<std::string> missions =
      quick ? std::vector<std::string>{"fig05", "fig12"}
            : std::vector<std::string>{"fig02", "fig03-exp", "fig03-linear", "fig04", "fig05", "goto4",
                                       "drive-square", "fig12"};
  missions.push_back("fig14");
  json system = {{"benchmark", "the whole system (hibre run, lockstep)"}, {"figures", json::array()}};
  for (size_t i = 0; i < missions.size(); ++i) {
    const std::string& m = missions[i];
    std::fprintf(stderr, "bench all: mission [%zu/%zu] %s ... (%.0f s so far)\n", i + 1, missions.size(),
                 m.c_str(), seconds_since(t0));
    const fs::path dir = fs::path(out) / "runs" / m;
    run({bin_dir() + "/hibre-supervisor", "run", m, "--out", dir.string(), "--force", "--no-progress"},
        (fs::path(out) / "runs" / (m + ".out")).string());
    try {
      const json summary = json::parse(read_text((dir / "summary.json").string()));
      for (auto& f : hibre::bench::mission_figures(m, summary)) system["figures"].push_back(std::move(f));
    } catch (const std::exception&) {
      ++failures;
      std::fprintf(stderr, "bench all: %s left no summary.json (see %s)\n", m.c_str(), dir.c_str());
    }
  }
  sections.push_back({"system", system});

  const json combined = hibre::bench::combine(sections);
  const std::string md = hibre::bench::to_markdown(combined, "hibre bench all");
  std::ofstream(fs::path(out) / "bench-all.json") << combined.dump(2) << "\n";
  std::ofstream(fs::path(out) / "bench-all.md") << md;
  std::printf("%s", md.c_str());
  std::fprintf(stderr, "bench all: %s/bench-all.md and bench-all.json (%.0f s)%s\n", out.c_str(),
               seconds_since(t0), failures ? "; some parts failed (above)" : "");
  return failures ? 1 : 0;
}
