#include "avoid/bench_latency.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include <hibre/avoid_goal_t.hpp>
#include <hibre/avoid_state_t.hpp>
#include <hibre/hw_encoders_t.hpp>
#include <hibre/hw_laser_t.hpp>
#include <hibre/scan_t.hpp>

#include "pipeline/pipeline.hpp"
#include "runtime/client.hpp"

namespace hibre::bench {

namespace {

// A room seen by the paper's SICK: 361 beams over 180 degrees, a wall 3 m
// ahead and 2 m to each side, so that avoid has points to weigh.
hibre::hw_laser_t sweep(int64_t utime) {
  hibre::hw_laser_t l{};
  l.utime = utime;
  l.n = 361;
  l.angle_min = static_cast<float>(-M_PI / 2);
  l.angle_increment = static_cast<float>(M_PI / 360);
  l.range_max = 8.0f;
  for (int i = 0; i < l.n; ++i) {
    const double a = l.angle_min + i * l.angle_increment;
    const double ahead = std::cos(a) > 1e-3 ? 3.0 / std::cos(a) : 1e9;
    const double side = std::abs(std::sin(a)) > 1e-3 ? 2.0 / std::abs(std::sin(a)) : 1e9;
    l.ranges.push_back(static_cast<float>(std::min({ahead, side, 7.9})));
  }
  return l;
}

// What the benchmark sees on the bus, keyed by the sweep's utime.
struct Chain {
  std::map<int64_t, Clock::time_point> published;  // sweep -> when the bench published it
  std::map<int64_t, int64_t> sweep_of_scan;        // scan poster utime -> sweep utime
  int64_t pending_command_sweep = -1;              // the avoid poster just seen: its command is next
  std::deque<int64_t> awaiting_motors;             // sweeps whose command arrived
  std::map<int64_t, Clock::time_point> scan_at, command_at;
  std::vector<double> to_motor, to_scan, to_command, command_to_motor;
  bool odometry = false;
  int commands = 0;
};

}  // namespace

void bench_scan_to_motor(Report& report, const LatencyOptions& o) {
  char tmpl[] = "/tmp/hibre-bench-avoid-XXXXXX";
  const char* dir = mkdtemp(tmpl);
  if (dir == nullptr) throw std::runtime_error("bench avoid: cannot make a temporary folder");
  // Made before the processes, as the supervisor does for its runs, so that
  // each of them receives only what it reads (runtime/bus_routes.hpp).
  std::unique_ptr<rt::RouteTableOwner> routes;
  if (o.routes) routes = std::make_unique<rt::RouteTableOwner>(rt::resolve_lcm_url(""));
  launcher::Launcher procs;
  procs.start(wall_module(o.bin_dir, "sick", dir, o.verbose));
  procs.start(wall_module(o.bin_dir, "avoid", dir, o.verbose));
  procs.start(wall_module(o.bin_dir, "base", dir, o.verbose));

  rt::Bus bus;
  rt::Client client(bus, "bench-avoid");
  OneHop hop;
  Chain c;
  bus.subscribe("HIBRE/base/odometry", [&](const rt::Message&) { c.odometry = true; });
  bus.subscribe("HIBRE/sick/scan", [&](const rt::Message& m) {
    hibre::scan_t s;
    if (s.decode(m.data, 0, static_cast<int>(m.size)) < 0) return;
    c.sweep_of_scan[s.header.utime] = s.laser_utime;
    c.scan_at[s.laser_utime] = Clock::now();
  });
  bus.subscribe("HIBRE/avoid/avoid", [&](const rt::Message& m) {
    hibre::avoid_state_t a;
    if (a.decode(m.data, 0, static_cast<int>(m.size)) < 0) return;
    const auto it = c.sweep_of_scan.find(a.scan_utime);
    c.pending_command_sweep = it == c.sweep_of_scan.end() ? -1 : it->second;
  });
  bus.subscribe("HIBRE/avoid/command", [&](const rt::Message&) {
    ++c.commands;
    if (c.pending_command_sweep < 0) return;
    c.command_at[c.pending_command_sweep] = Clock::now();
    c.awaiting_motors.push_back(c.pending_command_sweep);
    c.pending_command_sweep = -1;
  });
  bus.subscribe("HIBRE_HW/motors", [&](const rt::Message&) {
    const auto now = Clock::now();
    for (int64_t sw : c.awaiting_motors) {
      if (!c.published.count(sw)) continue;  // a warm-up sweep
      c.to_motor.push_back(us_between(c.published[sw], now));
      c.command_to_motor.push_back(us_between(c.command_at[sw], now));
      if (c.scan_at.count(sw)) {
        c.to_scan.push_back(us_between(c.published[sw], c.scan_at[sw]));
        c.to_command.push_back(us_between(c.scan_at[sw], c.command_at[sw]));
      }
    }
    c.awaiting_motors.clear();
  });

  // The hardware's pace: encoders every 10 ms (a robot at rest), a sweep every 25 ms.
  const int warmup = 80;
  int sweeps = 0;
  int64_t goal_id = -1;
  bool accepted = false;
  const auto start = Clock::now();
  auto next_encoders = start, next_sweep = start;
  std::vector<double> raw;
  while (true) {
    const auto now = Clock::now();
    if (us_between(start, now) > 60e6)
      throw std::runtime_error("bench avoid: no command chain within 60 s (modules' logs in " + std::string(dir) +
                               "; odometry: " +
                               std::string(c.odometry ? "yes" : "none") + ", GotoGoal " +
                               (accepted ? "accepted" : "not accepted") + ", " + std::to_string(c.scan_at.size()) +
                               " scans, " + std::to_string(c.commands) + " commands, " +
                               std::to_string(sweeps) + " sweeps)");
    if (now >= next_encoders) {
      hibre::hw_encoders_t e{};
      e.utime = wall_utime();
      bus.publish("HIBRE_HW/encoders", e);
      next_encoders += std::chrono::milliseconds(10);
    }
    if (now >= next_sweep) {
      next_sweep += std::chrono::milliseconds(25);
      const hibre::hw_laser_t l = sweep(wall_utime());
      if (accepted && c.commands > 0 && ++sweeps > warmup) c.published[l.utime] = Clock::now();
      bus.publish("HIBRE_HW/laser", l);
      hop.send(bus, static_cast<size_t>(l.getEncodedSize()));
      if (sweeps >= warmup + o.scans) break;
    }
    if (c.odometry && goal_id < 0) {
      hibre::avoid_goal_t g{};
      g.x = 5;
      g.timeout_s = 3600;
      goal_id = client.send("avoid", "GotoGoal", g);
    }
    if (goal_id >= 0 && !accepted) {
      const auto r = client.latest(goal_id);
      accepted = r && r->status == rt::Reply::Status::Accepted;
      if (r && r->final()) throw std::runtime_error("bench avoid: GotoGoal ended: " + r->message);
    }
    client.spin(1);
  }
  const auto end = Clock::now() + std::chrono::milliseconds(100);  // the last motors
  while (Clock::now() < end) client.spin(1);
  raw = hop.take();
  if (c.to_motor.empty())
    throw std::runtime_error("bench avoid: no motor command used a measured sweep (modules' logs in " +
                             std::string(dir) + ")");

  const std::string anchor = "raw LCM one hop";
  report.add({"sweep to motor command, p50", median(c.to_motor), "us", median(raw), anchor,
              "p99 < 1000 (wall clock; sick, avoid, base as processes)"});
  report.add({"sweep to motor command, p99", quantile(c.to_motor, 0.99), "us", quantile(raw, 0.99), anchor,
              "< 1000"});
  // Each hop is a step that its input triggered (framework/runtime: spec.trigger), not a period.
  report.add({"  sweep to scan poster (sick), p50", median(c.to_scan), "us", {}, "", "step on the sweep"});
  report.add({"  scan to avoid command (avoid), p50", median(c.to_command), "us", {}, "", "step on the scan"});
  report.add({"  avoid command to motors (base), p50", median(c.command_to_motor), "us", {}, "", "step on the command"});
  // Where the tail is: each hop's p99.
  report.add({"  sweep to scan poster (sick), p99", quantile(c.to_scan, 0.99), "us", {}, "", ""});
  report.add({"  scan to avoid command (avoid), p99", quantile(c.to_command, 0.99), "us", {}, "", ""});
  report.add({"  avoid command to motors (base), p99", quantile(c.command_to_motor, 0.99), "us", {}, "", ""});
  report.add({"sweeps measured (chained to a motor command)", static_cast<double>(c.to_motor.size()), "sweeps",
              {}, "", ""});
  procs.stop_all();
  std::filesystem::remove_all(dir);  // the modules' logs; kept when the chain failed (the errors above)
}

}  // namespace hibre::bench
