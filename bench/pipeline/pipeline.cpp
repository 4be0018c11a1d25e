#include "pipeline/pipeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstring>

namespace hibre::bench {

double us_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

std::string own_bin_dir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  const std::string path(buf, static_cast<size_t>(n));
  return path.substr(0, path.rfind('/'));
}

int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

launcher::ProcessSpec wall_module(const std::string& bin_dir, const std::string& name, const std::string& dir,
                                  bool verbose, std::vector<std::string> extra) {
  launcher::ProcessSpec p;
  p.name = name;
  p.argv = {bin_dir + "/hibre-" + name, "--clock", "wall", "--log-level", "warning"};
  p.argv.insert(p.argv.end(), extra.begin(), extra.end());
  if (!verbose) p.output_path = dir + "/" + name + ".log";
  return p;
}

OneHop::OneHop() : thread_([this] { run(); }) {
  while (!ready_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

OneHop::~OneHop() {
  stop_ = true;
  thread_.join();
}

void OneHop::send(rt::Bus& bus, size_t size) {
  std::vector<uint8_t> msg(std::max<size_t>(size, 8), 0);
  const int64_t now = Clock::now().time_since_epoch().count();
  std::memcpy(msg.data(), &now, sizeof now);
  bus.publish("BENCH/hop", msg.data(), msg.size());
}

std::vector<double> OneHop::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(us_);
}

void OneHop::run() {
  rt::Bus bus;
  bus.subscribe("BENCH/hop", [this](const rt::Message& m) {
    const int64_t arrived = Clock::now().time_since_epoch().count();
    int64_t sent = 0;
    std::memcpy(&sent, m.data, sizeof sent);
    std::lock_guard<std::mutex> lock(mutex_);
    us_.push_back(static_cast<double>(arrived - sent) * 1e6 * static_cast<double>(Clock::period::num) /
                  static_cast<double>(Clock::period::den));
  });
  ready_ = true;
  while (!stop_) bus.handle(5);
}

}  // namespace hibre::bench
