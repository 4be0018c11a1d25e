#pragma once
// The waits of a run's I/O loop (app/MissionRun), decided without a clock,
// a bus or processes: the loop pumps the bus and the launcher, then asks,
// with the time it read and what it saw, whether to wait on. So the rules
// are tested with made-up replies, process states and times
// (test/run_waits_test.cpp), and the loop is a few lines per wait.
//
// The rules:
// - delivery: a request sent at tick T must reach its module before tick
//   T+1 for the run to repeat, so T is acknowledged once every request is
//   delivered (ACCEPTED or answered), or after kDeliveryS whatever came;
// - the stop requests (the mission's stop, Disable) are sent once the
//   outcome is known and awaited up to kStopRepliesS for a final reply;
//   one that got none, or not DONE, is reported;
// - a shutdown stage with a bound (the sim) lasts while one of its
//   processes is still stopping, up to its bound; one without (every
//   module) until no process is active;
// - the last posters and replies of the modules, published as they ended,
//   are recorded for kLastPostersS more;
// - a signal counts once: the first aborts the mission, a later one
//   hurries the shutdown.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "run/run_state.hpp"

namespace hibre::supervisor {

class RunWaits {
 public:
  static constexpr double kDeliveryS = 1.0;
  static constexpr double kStopRepliesS = 1.5;
  static constexpr double kLastPostersS = 0.1;

  // Requests were sent at a tick (or at the mission's start): wait for them.
  void deliveries_sent(double now) { delivery_until_ = now + kDeliveryS; }
  bool await_delivery(bool all_delivered, double now) const;

  // What the I/O loop knows of a request's reply.
  struct Answer {
    bool final = false;  // DONE, ERROR, INTERRUPTED (or the client's timeout)
    bool done = false;   // DONE
    std::string text;    // otherwise: "ERROR exception message", for the report
  };
  using Answers = std::function<Answer(int64_t id)>;
  // A stop request sent (`name`: "base.Stop", for the report).
  void stop_sent(int64_t id, std::string name);
  // The stop requests are all sent: their replies are awaited from `now`.
  void stop_requests_sent(double now) { stop_until_ = now + kStopRepliesS; }
  bool await_stop_replies(const Answers& answers, double now) const;
  // One line per stop request that did not end with DONE.
  std::vector<std::string> stop_report(const Answers& answers) const;

  // A stage of RunState::shutdown_order() begins at `now`.
  void stage_begins(const RunState::ShutdownStage& stage, double now);
  // `stopping(name)`: the process asked to stop has not ended yet;
  // `any_active`: some process still runs or stops.
  bool await_stage(const std::function<bool(const std::string&)>& stopping, bool any_active,
                   double now) const;

  void processes_ended(double now) { last_posters_until_ = now + kLastPostersS; }
  bool await_last_posters(double now) const { return now < last_posters_until_; }

  // Whether `count` (the signals received so far) holds one not seen yet.
  bool new_signal(int count);

 private:
  struct StopRequest {
    int64_t id;
    std::string name;
  };
  double delivery_until_ = 0;
  std::vector<StopRequest> stop_requests_;
  std::optional<double> stop_until_;
  std::vector<std::string> stage_stop_;
  std::optional<double> stage_until_;
  double last_posters_until_ = 0;
  int signals_seen_ = 0;
};

}  // namespace hibre::supervisor
