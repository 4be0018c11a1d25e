#pragma once
// Module: runs a ModuleSpec on a Bus. It answers requests (de-duplicated by
// client and id), steps the running activities on its periodic task, and
// publishes its status poster. The task runs on the wall clock, or in lockstep
// on ticks from a clock source (sim), with the same module code.
#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <hibre/module_status_t.hpp>
#include <hibre/reply_t.hpp>
#include <hibre/request_t.hpp>

#include "runtime/bus.hpp"
#include "runtime/context.hpp"
#include "runtime/spec.hpp"

namespace hibre::rt {

enum class ClockMode { Wall, Sim };

struct ModuleOptions {
  std::string name;                            // "" = the spec's name
  ClockMode clock = ClockMode::Wall;
  std::map<std::string, std::string> remap;    // input or output name -> channel
  // The clocks the module reads: wall time stamps its wall-clock periods, the
  // monotonic clock schedules them. Replaceable for tests of clock steps.
  int64_t (*wall_clock)() = wall_utime;
  int64_t (*monotonic_clock)() = monotonic_utime;
};

// Channels of the component model.
std::string request_channel(const std::string& module);
std::string reply_channel(const std::string& module);
std::string status_channel(const std::string& module);
inline const char* const kTickChannel = "HIBRE/clock/tick";
inline const char* const kAckChannel = "HIBRE/clock/ack";

class Module {
 public:
  Module(ModuleSpec& spec, Bus& bus, ModuleOptions options);
  ~Module();
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  const std::string& name() const { return name_; }
  Context& context() { return ctx_; }

  // Runs until request_stop() (or SIGINT/SIGTERM with install_signal_handlers).
  void run();
  // One pass of the loop: handle messages for at most timeout_ms and run the
  // task if its period is due (wall clock). For tests that drive the loop.
  void spin_once(int timeout_ms);
  void request_stop() { stop_ = true; }
  // Makes SIGINT and SIGTERM stop every Module::run() of the process cleanly.
  static void install_signal_handlers();
  // Whether one of those signals came (for loops of their own: clock_source.hpp).
  static bool stop_signalled();

  // Runs the periodic task once at module time utime (tests and lockstep).
  void run_period(int64_t utime);
  // Stops every running activity (replying INTERRUPTED) and publishes status.
  void shutdown(const std::string& why);

  // The status as it would be published now.
  // What the status poster says of the clock (e.g. "sim" for a clock source
  // that runs its own task by hand).
  void set_clock_label(std::string label) { status_.clock = std::move(label); }

  const hibre::module_status_t& status() {
    refresh_activities();
    return status_;
  }

 private:
  struct Running {
    const ServiceSpec* service;
    std::unique_ptr<ActivityBase> activity;
    std::string client;
    int64_t request_id;
    int64_t steps = 0;
  };

  void on_request(const Message& m);
  void on_tick(const Message& m);
  void handle_builtin_or_service(const hibre::request_t& req);
  void start_activity(const hibre::request_t& req, const ServiceSpec& svc);
  void interrupt(Running& r, const std::string& why);
  void reply(const std::string& client, int64_t id, const std::string& service, int8_t status,
             const std::string& exception = "", const std::string& message = "",
             std::vector<uint8_t> payload = {});
  Outcome run_builtin(const std::string& service, const hibre::request_t& req,
                      std::vector<uint8_t>& out, bool& handled);
  void publish_status();
  void refresh_activities();
  void on_input(InputPortBase& port, bool triggers, const Message& m);
  // Wall clock: runs the task now (period due or triggered); the next
  // period's time after it.
  void wall_step(int64_t now_mono, bool triggered);
  void promote_inputs(int64_t tick_utime);
  // Runs the spec's on_parameters codel when the parameters changed since.
  void sync_parameters();

  ModuleSpec& spec_;
  Bus& bus_;
  ModuleOptions options_;
  std::string name_;
  Context ctx_;
  std::vector<Running> running_;
  Poster<hibre::module_status_t> status_poster_;
  uint64_t params_version_seen_ = UINT64_MAX;
  // De-duplication: (client, id) -> the last reply sent for it, bounded.
  std::map<std::pair<std::string, int64_t>, std::vector<uint8_t>> replies_;
  std::deque<std::pair<std::string, int64_t>> reply_order_;
  hibre::module_status_t status_{};
  int64_t next_period_utime_ = -1;  // lockstep: module time of the next period
  int64_t next_period_mono_ = -1;   // wall clock: monotonic_utime() of the next period
  int64_t last_step_mono_ = -1;     // wall clock: monotonic_utime() of the last step
  bool triggered_ = false;          // wall clock: a trigger input got a message since the last step
  int64_t last_tick_ = -1;
  bool replied_since_ack_ = false;  // the next ack asks for the next step (lockstep)
  int64_t last_status_utime_ = 0;
  int64_t last_status_mono_ = 0;
  std::atomic<bool> stop_{false};
};

}  // namespace hibre::rt
