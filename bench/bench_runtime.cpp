// hibre-bench-runtime: on loopback multicast (run it through `hibre bench
// runtime`, which puts it in a private network namespace):
//  - raw LCM ping-pong round trip (p50, p99): the anchor;
//  - function request -> final reply round trip through the runtime (p50, p99)
//    and its ratio to raw LCM's, measured in the same run (target <= 1.5 at p50);
//  - lockstep ticks per second with 6 idle modules.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <hibre/text_t.hpp>

#include "runtime/client.hpp"
#include "example/example.hpp"
#include "runtime/lockstep.hpp"
#include "runtime/module.hpp"
#include "report/report.hpp"

namespace {

using hibre::rt::Bus;
using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// Both round trips, interleaved (one raw ping-pong, then one request, and so
// on) so that both see the same load on a shared machine:
//  - raw LCM: a thread echoes every ping as a pong, on its own LCM instance;
//  - the runtime: Echo, a function of the example module running in a thread.
struct RoundTrips {
  std::vector<double> raw, request;
  size_t bytes = 0;  // size of the request message; the pings are as large
};

RoundTrips round_trips(int n) {
  std::atomic<bool> stop{false};
  std::thread echo([&] {
    Bus bus;
    bus.subscribe("BENCH/ping", [&](const hibre::rt::Message& m) {
      bus.publish("BENCH/pong", m.data, m.size);
    });
    while (!stop) bus.handle(20);
  });
  auto spec = hibre::example::make_spec();
  std::unique_ptr<hibre::rt::Module> module;
  std::atomic<bool> ready{false};
  std::thread server([&] {
    Bus bus;
    module = std::make_unique<hibre::rt::Module>(spec, bus, hibre::rt::ModuleOptions{"bench", {}, {}});
    ready = true;
    module->run();
  });
  while (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(1));

  Bus bus;
  hibre::rt::Client client(bus, "bench-client");
  hibre::text_t in;
  in.text = "ping";
  const auto payload = hibre::rt::encode(in);
  hibre::request_t req;
  req.header.client = client.name();
  req.service = "Echo";
  req.payload = payload;
  req.payload_size = static_cast<int32_t>(payload.size());
  RoundTrips out;
  out.bytes = static_cast<size_t>(req.getEncodedSize());
  bool got = false;
  bus.subscribe("BENCH/pong", [&](const hibre::rt::Message&) { got = true; });
  std::vector<uint8_t> ping(out.bytes, 7);
  for (int i = -200; i < n; ++i) {  // the first 200 of each warm up
    got = false;
    auto t0 = Clock::now();
    bus.publish("BENCH/ping", ping.data(), ping.size());
    while (!got && us_since(t0) < 200000) bus.handle(1);
    if (i >= 0 && got) out.raw.push_back(us_since(t0));
    t0 = Clock::now();
    auto r = client.call("bench", "Echo", payload, 1.0);
    if (i >= 0 && r.status == hibre::rt::Reply::Status::Done) out.request.push_back(us_since(t0));
  }
  module->request_stop();
  stop = true;
  server.join();
  echo.join();
  return out;
}

double lockstep_ticks_per_s(int modules, int ticks) {
  std::vector<hibre::rt::ModuleSpec> specs;
  for (int i = 0; i < modules; ++i) specs.push_back(hibre::example::make_spec());
  std::vector<std::unique_ptr<hibre::rt::Module>> ms(static_cast<size_t>(modules));
  std::vector<std::thread> threads;
  std::atomic<int> ready{0};
  std::vector<std::string> names;
  for (int i = 0; i < modules; ++i) {
    names.push_back("idle" + std::to_string(i));
    threads.emplace_back([&, i] {
      Bus bus;
      ms[static_cast<size_t>(i)] = std::make_unique<hibre::rt::Module>(
          specs[static_cast<size_t>(i)], bus,
          hibre::rt::ModuleOptions{names[static_cast<size_t>(i)], hibre::rt::ClockMode::Sim, {}});
      ++ready;
      ms[static_cast<size_t>(i)]->run();
    });
  }
  while (ready < modules) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  Bus bus;
  hibre::rt::LockstepOptions o;
  o.dt_us = 10000;  // every tick runs every module's 10 ms task
  hibre::rt::LockstepClock clock(bus, names, o);
  for (int i = 0; i < 50; ++i) clock.step();  // warm up
  const auto t0 = Clock::now();
  for (int i = 0; i < ticks; ++i) clock.step();
  const double s = us_since(t0) * 1e-6;
  for (auto& m : ms) m->request_stop();
  for (auto& t : threads) t.join();
  return ticks / s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hibre-bench-runtime: LCM and request round trips, lockstep rate"};
  std::string json;
  int n = 3000;
  int ticks = 3000;
  app.add_option("--json", json, "write the figures as JSON to this file");
  app.add_option("-n", n, "round trips per measurement")->capture_default_str();
  app.add_option("--ticks", ticks, "lockstep ticks to time")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::fprintf(stderr, "raw LCM ping-pongs and function requests, interleaved...\n");
  const RoundTrips rt = round_trips(n);
  const auto& raw = rt.raw;
  const auto& req = rt.request;
  std::fprintf(stderr, "(%zu-byte messages both ways)\n", rt.bytes);
  std::fprintf(stderr, "lockstep with 6 idle modules...\n");
  const double tps = lockstep_ticks_per_s(6, ticks);

  using hibre::bench::quantile;
  hibre::bench::Report report("runtime (loopback multicast, " + std::to_string(n) + " round trips)");
  report.add({"raw LCM ping-pong round trip p50", quantile(raw, 0.5), "us", {}, "", ""});
  report.add({"raw LCM ping-pong round trip p99", quantile(raw, 0.99), "us", {}, "", ""});
  report.add({"function request round trip p50", quantile(req, 0.5), "us", quantile(raw, 0.5),
              "raw LCM p50", "ratio <= 1.5"});
  report.add({"function request round trip p99", quantile(req, 0.99), "us", quantile(raw, 0.99),
              "raw LCM p99", ""});
  report.add({"lockstep ticks per second, 6 idle modules", tps, "ticks/s", {}, "", ""});
  report.print();
  if (!json.empty()) report.write_json(json);
  return 0;
}
