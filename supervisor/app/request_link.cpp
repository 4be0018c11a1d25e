#include "app/request_link.hpp"

#include <hibre/abort_t.hpp>

namespace hibre::supervisor {

void RequestLink::send(const mission::SendRequest& r) {
  const int64_t id =
      client_.send(r.request.module, r.request.service, book_.encode(r.request));
  pending_[r.request_id] = Pending{id, r.request.module, r.request.service};
}

void RequestLink::abort(const mission::AbortRequest& a) {
  auto it = pending_.find(a.request_id);
  if (it == pending_.end()) return;
  hibre::abort_t in{};
  in.service = it->second.service;
  aborts_.push_back(client_.send(it->second.module, "Abort", rt::encode(in)));
  client_.forget(it->second.client_id);
  pending_.erase(it);
  // Abort replies are not waited for: keep the last few for resending only.
  while (aborts_.size() > 16) {
    client_.forget(aborts_.front());
    aborts_.erase(aborts_.begin());
  }
}

int64_t RequestLink::send_plain(const mission::Request& r) {
  return client_.send(r.module, r.service, book_.encode(r));
}

std::vector<mission::Event> RequestLink::take_events() {
  std::vector<mission::Event> out;
  for (auto it = pending_.begin(); it != pending_.end();) {
    Pending& p = it->second;
    const std::optional<rt::Reply> r = client_.latest(p.client_id);
    if (!r) {
      ++it;
      continue;
    }
    p.delivered = true;
    if (!r->final()) {
      if (!p.accepted_reported) out.push_back(mission::TaskAccepted{it->first});
      p.accepted_reported = true;
      ++it;
      continue;
    }
    switch (r->status) {
      case rt::Reply::Status::Done:
        out.push_back(
            mission::TaskDone{it->first, book_.decode_output(p.module, p.service, r->payload)});
        break;
      case rt::Reply::Status::Error:
        out.push_back(mission::TaskError{it->first, r->exception, r->message});
        break;
      case rt::Reply::Status::Interrupted:
        out.push_back(mission::TaskInterrupted{it->first, r->message});
        break;
      default:
        break;
    }
    client_.forget(p.client_id);
    it = pending_.erase(it);
  }
  return out;
}

bool RequestLink::delivered(int64_t request_id) const {
  auto it = pending_.find(request_id);
  return it == pending_.end() || it->second.delivered || client_.latest(it->second.client_id);
}

bool RequestLink::all_delivered() const {
  for (const auto& [id, p] : pending_)
    if (!delivered(id)) return false;
  return true;
}

void RequestLink::forget_module(const std::string& module) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second.module == module) {
      client_.forget(it->second.client_id);
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace hibre::supervisor
