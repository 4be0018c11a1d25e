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
  void subscribe(const std::string& channel, Handler handler, int queue_capacity = 0);

  // Dispatches received messages for at most timeout_ms (0: only what is
  // already there). Returns the number of messages handled (0 on timeout).
  int handle(int timeout_ms);

  int fileno() { return lcm_.getFileno(); }

 private:
  struct Subscription;
  std::string url_;
  lcm::LCM lcm_;
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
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
// the data is truncated or malformed.
// lcm-gen's decoders resize arrays from the length fields they read, so a
// negative or huge length throws (std::length_error, std::bad_alloc): caught
// here, so that no message can bring a module down.
template <class T>
bool decode(const uint8_t* data, size_t size, T& msg) {
  if (size < 8 || size > static_cast<size_t>(INT32_MAX)) return false;
  try {
    return msg.decode(data, 0, static_cast<int>(size)) == static_cast<int>(size);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace hibre::rt
