#pragma once
// The receiving end of a bus's inbox (bus_routes.hpp), read in the bus's own
// thread: LCM's udpm datagrams on the inbox's group and port, parsed and
// reassembled as LCM's udpm provider does, without its receive thread.
//
// Why: Debian 12's LCM (1.3.1, and LCM's udpm provider to this day) reads
// its socket in a thread of its own and hands every message to the
// application's loop through a pipe, so each receive is two thread wake-ups
// and a pipe write and read. In a lockstep run that is on the barrier's path
// at every hop (docs/performance.md, "What limits it"). The inbox is the
// socket a process receives the run's messages on, so reading it directly
// halves the wake-ups per message. The wire stays LCM's (the publishers are
// LCM's own), so any LCM tool still reads an inbox's URL.
//
// The packets (LCM's lcm_udpm.c, udpm_util.h), big-endian:
//   short:    "LC02" seqno channel\0 payload                (one datagram)
//   fragment: "LC03" seqno size offset fragment_no count    (u32 x4, u16 x2)
//             then, in fragment 0 only, channel\0; then the bytes at offset.
// A datagram that is none of these, or a fragment that does not fit its
// message, is counted in discarded() and dropped, never trusted.
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runtime/bus_routes.hpp"

namespace hibre::rt {

// A complete LCM message, valid during the callback only.
using InboxHandler =
    std::function<void(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime)>;

// Reassembles LCM udpm datagrams into messages. Pure of sockets: the
// inbox feeds it what it reads (and a test what it makes).
class UdpmReassembler {
 public:
  static constexpr size_t kMaxChannel = 63;           // LCM_MAX_CHANNEL_NAME_LENGTH
  static constexpr uint32_t kMaxMessage = 1u << 28;    // LCM_MAX_MESSAGE_SIZE
  static constexpr size_t kMaxPending = 16u << 20;     // bytes of partial messages kept (LCM's too)

  // One datagram from `sender` (an opaque key: address and port); calls
  // `on_message` when it completes a message. Returns whether it did.
  bool feed(uint64_t sender, const uint8_t* packet, size_t size, int64_t recv_utime, const InboxHandler& on_message);
  int64_t discarded() const { return discarded_; }
  size_t pending_bytes() const { return pending_bytes_; }

 private:
  struct Partial {
    uint32_t seqno = 0;
    std::string channel;
    std::vector<uint8_t> data;
    uint32_t fragments_left = 0;
    std::vector<bool> seen;
  };
  void drop(std::map<uint64_t, Partial>::iterator it);
  std::map<uint64_t, Partial> partial_;  // one message in the making per sender, as LCM keeps
  size_t pending_bytes_ = 0;
  int64_t discarded_ = 0;
};

// The inbox's socket: bound to the port, joined to the group, as LCM's
// udpm receiver sets it up (SO_REUSEADDR, the URL's recv_buf_size,
// SO_TIMESTAMP for receive times). Throws std::runtime_error when it cannot.
class UdpmInbox {
 public:
  UdpmInbox(const UdpmUrl& url, int port);
  ~UdpmInbox();
  UdpmInbox(const UdpmInbox&) = delete;
  UdpmInbox& operator=(const UdpmInbox&) = delete;

  int fd() const { return fd_; }
  // Reads the datagrams waiting, without blocking, until none is left or
  // `max_messages` messages were handed to on_message; returns how many were.
  int drain(const InboxHandler& on_message, int max_messages = 64);
  int64_t discarded() const { return reassembler_.discarded(); }

 private:
  int fd_ = -1;
  std::vector<uint8_t> packet_;  // one datagram, the largest UDP allows
  UdpmReassembler reassembler_;
};

// The sending end for the inboxes: a message small enough for one LCM
// datagram ("LC02", as LCM's publisher makes it) sent to several inbox
// ports of the group in one system call (sendmmsg). One call instead of one
// LCM publish per reader, and the readers' copies leave together: a reader
// woken by its copy cannot react before the others have theirs while the
// sender waits for a core (which a loop of sends allowed: docs/performance.md).
// Bigger messages go through LCM's publisher, fragmented (Bus::publish).
class UdpmSender {
 public:
  static constexpr size_t kMaxShort = 65499;  // LCM_SHORT_MESSAGE_MAX_SIZE: header, channel and payload

  explicit UdpmSender(const UdpmUrl& url);  // throws std::runtime_error
  ~UdpmSender();
  UdpmSender(const UdpmSender&) = delete;
  UdpmSender& operator=(const UdpmSender&) = delete;

  // Whether a message fits one datagram (and its channel LCM's limit).
  static bool fits(const std::string& channel, size_t size) {
    return channel.size() <= UdpmReassembler::kMaxChannel && 8 + channel.size() + 1 + size <= kMaxShort;
  }
  // Sends it to every port, in their order. A send the system refuses is
  // lost, as with LCM's publish (and said once on the log).
  void send(const std::vector<int>& ports, const std::string& channel, const void* data, size_t size);

 private:
  int fd_ = -1;
  in_addr group_{};
  uint32_t seqno_ = 0;
  std::vector<uint8_t> packet_;  // kept between sends: no allocation per message
  std::vector<sockaddr_in> to_;
  std::vector<mmsghdr> msgs_;
};

}  // namespace hibre::rt
