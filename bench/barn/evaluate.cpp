#include "barn/evaluate.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace hibre::barn {

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}
}  // namespace

Summary evaluate(const std::vector<WorldCase>& worlds, int trials, uint32_t base_seed, int threads,
                 const robot::Geometry& robot, const Protocol& protocol, const TrialConfig& config,
                 bool measure_avoid) {
  Summary s;
  const int n = static_cast<int>(worlds.size()) * trials;
  s.trials = n;
  s.results.resize(static_cast<size_t>(n));
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        const WorldCase& w = worlds[static_cast<size_t>(i / trials)];
        s.results[static_cast<size_t>(i)] = run_trial(w.grid, w.path_length, robot, protocol, config,
                                                      base_seed + static_cast<uint32_t>(i % trials), measure_avoid);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  std::vector<double> times, us;
  for (const auto& r : s.results) {
    s.success += r.outcome == Outcome::success;
    s.collision += r.outcome == Outcome::collision;
    s.timeout += r.outcome == Outcome::timeout;
    s.score += r.score;
    if (r.outcome == Outcome::success) times.push_back(r.time);
    us.insert(us.end(), r.avoid_us.begin(), r.avoid_us.end());
  }
  if (n > 0) {
    s.success /= n;
    s.collision /= n;
    s.timeout /= n;
    s.score /= n;
  }
  s.median_time = quantile(times, 0.5);
  s.avoid_median_us = quantile(us, 0.5);
  s.avoid_p99_us = quantile(us, 0.99);
  return s;
}

}  // namespace hibre::barn
