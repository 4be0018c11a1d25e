#include "runtime/client.hpp"

#include <unistd.h>

#include <algorithm>

#include <hibre/reply_header_t.hpp>
#include <hibre/reply_t.hpp>
#include <hibre/request_t.hpp>

#include "runtime/module.hpp"

namespace hibre::rt {

namespace {
constexpr int64_t kFirstResendUs = 30000;
constexpr int64_t kMaxResendUs = 500000;
}  // namespace

const char* to_string(Reply::Status s) {
  switch (s) {
    case Reply::Status::Accepted: return "ACCEPTED";
    case Reply::Status::Done: return "DONE";
    case Reply::Status::Error: return "ERROR";
    case Reply::Status::Interrupted: return "INTERRUPTED";
    case Reply::Status::Timeout: return "TIMEOUT";
  }
  return "?";
}

Client::Client(Bus& bus, std::string name, int64_t (*monotonic_clock)())
    : bus_(bus),
      name_(name.empty() ? "client-" + std::to_string(::getpid()) : std::move(name)),
      monotonic_clock_(monotonic_clock),
      // Ids start from the wall clock so that a client restarted under the same
      // name is not mistaken for a duplicate of its earlier self.
      next_id_(wall_utime()) {}

int64_t Client::send(const std::string& module, const std::string& service,
                     std::vector<uint8_t> payload) {
  if (subscribed_.insert(module).second)
    bus_.subscribe(reply_channel(module), [this](const Message& m) { on_reply(m); });
  hibre::request_t req{};
  req.header.client = name_;
  req.header.request_id = next_id_++;
  req.service = service;
  req.payload_size = static_cast<int32_t>(payload.size());
  req.payload = std::move(payload);
  Pending p;
  p.module = module;
  p.request = encode(req);
  p.backoff_us = kFirstResendUs;
  p.next_send_utime = monotonic_clock_() + p.backoff_us;
  bus_.publish(request_channel(module), p.request.data(), p.request.size());
  pending_.emplace(req.header.request_id, std::move(p));
  return req.header.request_id;
}

void Client::on_reply(const Message& m) {
  hibre::reply_t r{};
  if (!decode(m.data, m.size, r) || r.header.client != name_) return;
  auto it = pending_.find(r.header.request_id);
  if (it == pending_.end()) return;
  // A late ACCEPTED (a resend's answer) must not hide a final reply.
  if (it->second.reply && it->second.reply->final()) return;
  Reply out;
  switch (r.header.status) {
    case hibre::reply_header_t::ACCEPTED: out.status = Reply::Status::Accepted; break;
    case hibre::reply_header_t::DONE: out.status = Reply::Status::Done; break;
    case hibre::reply_header_t::ERROR: out.status = Reply::Status::Error; break;
    case hibre::reply_header_t::INTERRUPTED: out.status = Reply::Status::Interrupted; break;
    default: return;
  }
  out.service = r.service;
  out.exception = r.header.exception;
  out.message = r.header.message;
  out.payload = std::move(r.payload);
  if (!out.final() && !it->second.reply) {
    // Delivered: from now on only the final reply is asked for, slowly.
    it->second.backoff_us = Client::kReaskFinalUs;
    it->second.next_send_utime = monotonic_clock_() + Client::kReaskFinalUs;
  }
  it->second.reply = std::move(out);
}

void Client::resend_due() {
  const int64_t now = monotonic_clock_();
  for (auto& [id, p] : pending_) {
    if (p.reply && p.reply->final()) continue;  // answered: nothing left to ask
    if (now < p.next_send_utime) continue;
    bus_.publish(request_channel(p.module), p.request.data(), p.request.size());
    // Before ACCEPTED, back off from fast; after it, stay at the slow pace.
    if (!p.reply) p.backoff_us = std::min(kMaxResendUs, p.backoff_us * 2);
    p.next_send_utime = now + p.backoff_us;
  }
}

std::optional<Reply> Client::latest(int64_t id) const {
  auto it = pending_.find(id);
  if (it == pending_.end()) return std::nullopt;
  return it->second.reply;
}

void Client::forget(int64_t id) { pending_.erase(id); }

void Client::spin(int timeout_ms) {
  bus_.handle(timeout_ms);
  if (!hold_resends_) resend_due();
}

Reply Client::call(const std::string& module, const std::string& service,
                   std::vector<uint8_t> payload, double timeout_s,
                   const std::function<void(const Reply&)>& on_accepted) {
  const int64_t id = send(module, service, std::move(payload));
  const int64_t deadline = monotonic_utime() + static_cast<int64_t>(timeout_s * 1e6);
  bool accepted_seen = false;
  for (;;) {
    const int64_t left_us = deadline - monotonic_utime();
    if (left_us <= 0) break;
    spin(static_cast<int>(std::min<int64_t>(left_us / 1000 + 1, 20)));
    const auto& r = pending_[id].reply;
    if (!r) continue;
    if (r->final()) {
      Reply out = *r;
      forget(id);
      return out;
    }
    if (!accepted_seen) {
      accepted_seen = true;
      if (on_accepted) on_accepted(*r);
    }
  }
  forget(id);
  Reply t;
  t.status = Reply::Status::Timeout;
  t.service = service;
  t.message = "no final reply from '" + module + "' within " + std::to_string(timeout_s) + " s";
  return t;
}

}  // namespace hibre::rt
