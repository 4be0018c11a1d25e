// hibre bench NAME: runs the benchmark executable hibre-bench-NAME in a private
// network namespace (so that its LCM traffic stays on loopback).
#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "cli/cli_common.hpp"

namespace hibre::cli {

namespace {

std::vector<std::string> available() {
  std::vector<std::string> out;
  if (DIR* d = ::opendir(bin_dir().c_str())) {
    while (dirent* e = ::readdir(d)) {
      std::string n = e->d_name;
      if (n.rfind("hibre-bench-", 0) == 0) out.push_back(n.substr(12));
    }
    ::closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void add_bench(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand("bench", "run a benchmark: prints a table; --json FILE writes "
                                          "its figures (value, unit, anchor, ratio)");
  auto name = std::make_shared<std::string>();
  sub->add_option("NAME", *name, "benchmark name (none: list them); what follows goes to it, "
                                 "e.g. --json FILE");
  sub->prefix_command();  // everything after NAME is the benchmark's
  sub->callback([&result, name, sub] {
    const auto names = available();
    if (name->empty()) {
      std::printf("benchmarks:");
      for (const auto& n : names) std::printf(" %s", n.c_str());
      std::printf("\nusage: hibre bench NAME [--json FILE]\n");
      result = kOk;
      return;
    }
    if (std::find(names.begin(), names.end(), *name) == names.end()) {
      std::fprintf(stderr, "hibre bench: no benchmark '%s' (have:", name->c_str());
      for (const auto& n : names) std::fprintf(stderr, " %s", n.c_str());
      std::fprintf(stderr, ")\n");
      result = kUsage;
      return;
    }
    const std::string exe = bin_dir() + "/hibre-bench-" + *name;
    const std::string netns = std::string(HIBRE_SOURCE_DIR) + "/tools/netns-run";
    std::vector<std::string> args{netns, exe};
    for (const auto& r : sub->remaining()) args.push_back(r);
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::perror("hibre bench: exec");
    result = kFailed;
  });
}

}  // namespace hibre::cli
