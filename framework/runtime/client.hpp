#pragma once
// Client: sends requests to modules and follows their replies. LCM is
// best-effort, so a request is resent (with back-off) until the module
// ACCEPTS it or answers it; the module de-duplicates by (client, id).
// After ACCEPTED it is still resent, slowly, until a final reply comes: the
// module answers a duplicate with its stored latest reply (the final one
// once it is done), so a final reply lost on the way (a client that was
// stopped and whose socket overflowed) is asked for again, not waited for
// for ever. Single-threaded: the caller pumps the bus with spin() or call().
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "runtime/bus.hpp"

namespace hibre::rt {

struct Reply {
  enum class Status { Accepted, Done, Error, Interrupted, Timeout };
  Status status = Status::Timeout;
  std::string service;
  std::string exception;
  std::string message;
  std::vector<uint8_t> payload;  // with Done: the output, LCM-encoded
  bool final() const { return status != Status::Accepted; }
};
const char* to_string(Reply::Status s);

class Client {
 public:
  // The pace of the resends after ACCEPTED: slow, since each one costs the
  // module a reply and a healthy run loses none.
  static constexpr int64_t kReaskFinalUs = 1000000;

  // name: the client's name in requests; "" = "client-<pid>".
  // monotonic_clock: the resends' clock (a test's fake one).
  explicit Client(Bus& bus, std::string name = "",
                  int64_t (*monotonic_clock)() = monotonic_utime);

  const std::string& name() const { return name_; }
  // The id the next request will get: compared with an earlier value, it
  // tells whether a request was sent since.
  int64_t next_request_id() const { return next_id_; }

  int64_t send(const std::string& module, const std::string& service,
               std::vector<uint8_t> payload);
  template <class In>
  int64_t send(const std::string& module, const std::string& service, const In& in) {
    return send(module, service, encode(in));
  }

  // The latest reply to a request (Accepted or final), or nothing yet.
  std::optional<Reply> latest(int64_t id) const;
  void forget(int64_t id);

  // Pumps the bus for at most timeout_ms and resends what is due.
  void spin(int timeout_ms);

  // While held, spin() sends nothing: a lockstep supervisor resends only
  // while it holds the clock (between a tick and its acknowledgement), so
  // that a resend, which a module counts, is between the same two ticks in
  // every socket and in the log (bus_routes.hpp).
  void hold_resends(bool hold) { hold_resends_ = hold; }

  // Sends and waits for the final reply; Timeout if none within timeout_s.
  Reply call(const std::string& module, const std::string& service, std::vector<uint8_t> payload,
             double timeout_s, const std::function<void(const Reply&)>& on_accepted = {});

 private:
  struct Pending {
    std::string module;
    std::vector<uint8_t> request;  // encoded request_t, resent as is
    std::optional<Reply> reply;
    int64_t next_send_utime = 0;  // monotonic_clock_()
    int64_t backoff_us = 0;
  };
  void on_reply(const Message& m);
  void resend_due();

  Bus& bus_;
  std::string name_;
  bool hold_resends_ = false;
  int64_t (*monotonic_clock_)();
  int64_t next_id_;
  std::map<int64_t, Pending> pending_;
  std::set<std::string> subscribed_;
};

}  // namespace hibre::rt
