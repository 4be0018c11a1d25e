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

#include "runtime/bus_lanes.hpp"
#include "runtime/message_guard.hpp"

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

class Bus {
 public:
  // url: an LCM provider URL; "" means $HIBRE_LCM_URL or default_lcm_url().
  // With $HIBRE_LCM_LANES=1 and a udpm URL, the channels of the lanes
  // (bus_lanes.hpp) travel on URLs of their own, joined only by the
  // processes that subscribe to them; publish, subscribe and handle route
  // by channel, so callers see one bus.
  // Throws std::runtime_error when LCM cannot be initialised.
  explicit Bus(const std::string& url = "");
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
  // `hibre watch` of a burst needs more).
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
  // LCM's own, or with lanes an epoll descriptor of every URL subscribed.
  int fileno();

  // The URLs this bus receives from: the main one, then the lanes it joined.
  std::vector<std::string> receiving_urls() const;

 private:
  struct Subscription;
  struct LaneEndpoint {
    std::unique_ptr<lcm::LCM> lcm;  // made on first use
    bool receiving = false;         // subscribed: its socket has joined the lane
  };
  lcm::LCM& lane_lcm(size_t lane);
  void receive_on(size_t lane);
  std::string url_;
  lcm::LCM lcm_;
  std::vector<Lane> lanes_;  // empty when lanes are off
  std::vector<LaneEndpoint> lane_ends_;
  int epoll_fd_ = -1;        // with lanes: every receiving URL's descriptor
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
