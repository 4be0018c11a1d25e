#pragma once
// Bus: the small interface between hibre and LCM. Everything in hibre talks
// through it, so that a unit test runs in one process on memq:// and a
// deployment on udpm:// multicast, with the same module code.
#include <cstdint>
#include <functional>
#include <memory>
#include <exception>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <mutex>
#include <unordered_map>

#include "runtime/bus_routes.hpp"
#include "runtime/message_guard.hpp"
#include "runtime/udpm_inbox.hpp"

namespace hibre::rt {

// A received message. `data` is valid during the callback only.
struct Message {
  const std::string& channel;
  const uint8_t* data;
  size_t size;
  int64_t recv_utime;
};
using Handler = std::function<void(const Message&)>;

// The LCM URL hibre uses when none is given: multicast on this host only
// (ttl=0) with a receive buffer large enough for camera frames.
std::string default_lcm_url();
// `url`, else $HIBRE_LCM_URL, else default_lcm_url(): the URL a Bus("") uses.
std::string resolve_lcm_url(const std::string& url);

class Bus {
 public:
  // url: an LCM provider URL; "" means $HIBRE_LCM_URL or default_lcm_url().
  // While a run owns a route table for this udpm URL (bus_routes.hpp: the
  // supervisor makes one for its runs), the bus also receives on an inbox
  // port of its own and sends each message to the inboxes subscribed to its
  // channel only, served by `rank`; a bus made before the table joins it
  // within a quarter of a second of handle(). It always receives on `url`
  // itself too: what tools outside the run publish there (lcm-logplayer, a
  // raw packet) still arrives. Callers see one bus either way.
  // Throws std::runtime_error when LCM cannot be initialised.
  explicit Bus(const std::string& url = "", RouteRank rank = RouteRank::normal);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  const std::string& url() const { return url_; }

  void publish(const std::string& channel, const void* data, size_t size);
  template <class T>
  void publish(const std::string& channel, const T& msg) {
    std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
    msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
    publish(channel, buf.data(), buf.size());
  }

  // channel is an exact channel name or an LCM regular expression.
  // queue_capacity: messages LCM keeps for this subscription between two
  // handle() calls before it drops (LCM's default is 30; a recorder or
  // `hibre watch` of a burst needs more). On the inbox (routed) the bus
  // reads its socket itself and the socket's buffer (the URL's
  // recv_buf_size) is the queue.
  // max_size: longer messages are dropped before the handler sees them (and
  // counted in oversize_dropped()); the default is the largest message any
  // hibre type may be. rt::decode applies each type's own, smaller limit.
  void subscribe(const std::string& channel, Handler handler, int queue_capacity = 0,
                 size_t max_size = kMaxMessageSize);

  // Messages dropped so far because they exceeded their subscription's max_size.
  int64_t oversize_dropped() const { return oversize_dropped_; }

  // Dispatches received messages for at most timeout_ms (0: only what is
  // already there). Returns the number of messages handled (0 on timeout).
  int handle(int timeout_ms);

  // A descriptor that is readable when a message is waiting (for poll()):
  // an epoll descriptor of the URL's socket and the inbox's.
  int fileno();

  // The URL the run's messages reach this bus on: its inbox when routed,
  // else url().
  std::string receiving_url() const;
  bool routed() const { return routes_ != nullptr; }

 private:
  struct Subscription;
  void join_routes();  // when a (new) table is there: an inbox, every subscription on it
  void check_routes();
  void lcm_subscribe(lcm::LCM& lcm, Subscription& sub);
  lcm::LCM& inbox_publisher(int port);
  void on_inbox_message(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime);
  const std::vector<Subscription*>& inbox_readers(const std::string& channel);
  std::string url_;
  RouteRank rank_;
  lcm::LCM lcm_;                        // url_ itself
  std::unique_ptr<RouteTable> routes_;  // while routed
  std::unique_ptr<UdpmInbox> inbox_;    // while routed: its receiving socket, read here (udpm_inbox.hpp)
  InboxHandler inbox_handler_;
  std::unordered_map<std::string, std::vector<Subscription*>> inbox_readers_;  // by channel
  int64_t next_route_check_us_ = 0;
  std::mutex routes_mutex_;  // publish may come from several threads
  std::unordered_map<int, std::unique_ptr<lcm::LCM>> inbox_publishers_;  // by port: publish only
  std::unique_ptr<UdpmSender> sender_;  // while routed: messages of one datagram, to all readers at once
  int epoll_fd_ = -1;
  std::vector<int> polled_;  // the descriptors in epoll_fd_
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  int64_t oversize_dropped_ = 0;
};

// Wall-clock microseconds (CLOCK_REALTIME), as LCM stamps messages: for
// stamps only (a message's utime documents wall time).
int64_t wall_utime();
// Monotonic microseconds (CLOCK_MONOTONIC, std::chrono::steady_clock), from an
// arbitrary origin: for periods, deadlines and timeouts, which a step of the
// wall clock (NTP, a user) must neither burst nor skip.
int64_t monotonic_utime();

// Encodes any lcm-gen type into bytes.
template <class T>
std::vector<uint8_t> encode(const T& msg) {
  std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

// Decodes bytes into an lcm-gen type; false when the fingerprint is not T's or
// the data is truncated, malformed or longer than T's size limit. Every
// decode of an lcm-gen type in hibre comes here.
// lcm-gen's decoders resize arrays to the length fields they read before they
// check that the bytes are there: one 44-byte request_t claiming a 2 GB
// payload would allocate and zero 2 GB. The guard checks every length against
// the bytes first, without allocating (see message_guard.hpp), so no message
// can stall or bring down a module. The catch is for bad_alloc under real
// memory pressure only: after the guard, lcm-gen's decoder cannot throw
// length_error.
template <class T>
bool decode(const uint8_t* data, size_t size, T& msg) {
  if (!guard_of<T>().accepts(data, size)) return false;  // its limit is far below INT32_MAX
  try {
    return msg.decode(data, 0, static_cast<int>(size)) == static_cast<int>(size);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace hibre::rt
