// hibre status: a live table of the running modules, from their status posters.
#include <unistd.h>

#include <cstdio>
#include <map>

#include <hibre/module_status_t.hpp>

#include "cli/cli_common.hpp"
#include "safe_text/safe_text.hpp"

namespace hibre::cli {

namespace {

struct Seen {
  hibre::module_status_t status{};
  int64_t recv_utime = 0;
};

std::string activities(const hibre::module_status_t& s) {
  std::string out;
  for (const auto& a : s.activities)
    out += (out.empty() ? "" : ", ") + a.service + ":" + a.state + "(" + std::to_string(a.steps) + ")";
  return out.empty() ? "-" : out;
}

void print_table(const std::map<std::string, Seen>& seen, int64_t now, double stale_s) {
  std::printf("%-12s %7s %5s %9s %9s %9s %9s %8s %8s %6s %6s  %s\n", "MODULE", "PID", "CLOCK",
              "PERIOD_MS", "LAST_MS", "MAX_MS", "CYCLES", "OVERRUNS", "REQUESTS", "ERRORS", "UNDEC",
              "ACTIVITIES");
  for (const auto& [name, s] : seen) {
    const auto& st = s.status;
    const bool stale = static_cast<double>(now - s.recv_utime) * 1e-6 > stale_s;
    std::printf("%-12s %7d %5s %9.2f %9.3f %9.3f %9ld %8ld %8ld %6ld %6ld  %s%s\n", name.c_str(),
                st.pid, st.clock.c_str(), st.period_s * 1e3, st.last_duration_s * 1e3,
                st.max_duration_s * 1e3, static_cast<long>(st.cycles),
                static_cast<long>(st.overruns), static_cast<long>(st.requests),
                static_cast<long>(st.errors), static_cast<long>(st.undecodable),
                activities(st).c_str(), stale ? "  [no status for a while: dead?]" : "");
  }
  if (seen.empty()) std::printf("(no module heard)\n");
  std::fflush(stdout);
}

int run(const std::string& url, bool once, double wait_s, bool json) {
  rt::Bus bus(url);
  std::map<std::string, Seen> seen;
  bus.subscribe("HIBRE/[^/]*/status", [&](const rt::Message& m) {
    hibre::module_status_t s{};
    if (!rt::decode(m.data, m.size, s)) return;
    const std::string name = s.module;
    seen[name] = {std::move(s), rt::wall_utime()};
  });
  const bool tty = ::isatty(STDOUT_FILENO);
  for (;;) {
    const int64_t until = rt::wall_utime() + static_cast<int64_t>(wait_s * 1e6);
    while (rt::wall_utime() < until) bus.handle(20);
    if (json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& [name, s] : seen) {
        nlohmann::json acts = nlohmann::json::array();
        for (const auto& a : s.status.activities)
          acts.push_back({{"service", a.service}, {"state", a.state}, {"steps", a.steps},
                          {"client", a.client}, {"request_id", a.request_id}});
        j.push_back({{"module", name}, {"pid", s.status.pid}, {"clock", s.status.clock},
                     {"period_s", s.status.period_s}, {"last_duration_s", s.status.last_duration_s},
                     {"max_duration_s", s.status.max_duration_s}, {"cycles", s.status.cycles},
                     {"overruns", s.status.overruns}, {"requests", s.status.requests},
                     {"duplicates", s.status.duplicates}, {"undecodable", s.status.undecodable},
                     {"errors", s.status.errors}, {"activities", acts}});
      }
      std::printf("%s\n", safe_text::dump_json(j).c_str());
      std::fflush(stdout);
    } else {
      if (!once && tty) std::printf("\033[H\033[2J");
      print_table(seen, rt::wall_utime(), 1.0);
    }
    if (once) return seen.empty() ? kFailed : kOk;
  }
}

}  // namespace

void add_status(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand("status", "live table of the running modules (Ctrl-C to end)");
  auto url = std::make_shared<std::string>();
  auto once = std::make_shared<bool>(false);
  auto json = std::make_shared<bool>(false);
  auto wait = std::make_shared<double>(0.5);
  sub->add_flag("--once", *once, "print one table and exit (1 if no module was heard)");
  sub->add_flag("--json", *json, "print JSON lines instead of a table");
  sub->add_option("--wait", *wait, "seconds to listen before each table")->capture_default_str();
  sub->add_option("--lcm-url", *url, "LCM URL (default: $HIBRE_LCM_URL or hibre's)");
  sub->callback([&result, url, once, json, wait] { result = run(*url, *once, *wait, *json); });
}

}  // namespace hibre::cli
