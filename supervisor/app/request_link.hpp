#pragma once
// Carries the sequencer's requests over LCM and brings the replies back as
// sequencer events. Resending until ACCEPTED is rt::Client's job; this class
// maps the sequencer's request ids to the client's, encodes the tasks' JSON
// arguments (InterfaceBook) and turns each reply into one event: ACCEPTED
// once, then the final one.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/client.hpp"
#include "mission/sequencer.hpp"
#include "run/interface_book.hpp"

namespace hibre::supervisor {

class RequestLink {
 public:
  RequestLink(rt::Client& client, const InterfaceBook& book) : client_(client), book_(book) {}

  // A task's request. Throws (lcmschema errors) when its args do not encode,
  // which InterfaceBook::check() has ruled out before the run.
  void send(const mission::SendRequest& r);
  // Abort of a task's request (the module's Abort function, by service).
  void abort(const mission::AbortRequest& a);
  // Any other request (the stop request, Disable); returns the client's id,
  // whose replies are read with reply().
  int64_t send_plain(const mission::Request& r);
  std::optional<rt::Reply> reply(int64_t client_id) const { return client_.latest(client_id); }

  // The replies to task requests that came since the last call, in the
  // order of the requests.
  std::vector<mission::Event> take_events();
  // Whether a task request has been ACCEPTED or answered (so the module has it).
  bool delivered(int64_t request_id) const;
  // Whether every task request sent so far has been delivered.
  bool all_delivered() const;

  // A module died: its requests died with it. Stop resending them, so that
  // a restarted process does not receive and run one of them again.
  void forget_module(const std::string& module);

 private:
  struct Pending {
    int64_t client_id;
    std::string module;
    std::string service;
    bool accepted_reported = false;
    bool delivered = false;
  };
  rt::Client& client_;
  const InterfaceBook& book_;
  std::map<int64_t, Pending> pending_;  // by the sequencer's request id
  std::vector<int64_t> aborts_;         // client ids of Abort requests (their replies are ignored)
};

}  // namespace hibre::supervisor
