#include "runtime/udpm_inbox.hpp"

#include "runtime/bus.hpp"  // wall_utime

#include <arpa/inet.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/time.h>  // timeval (SCM_TIMESTAMP)
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <spdlog/spdlog.h>

namespace hibre::rt {

namespace {

constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr uint32_t kMagicLong = 0x4c433033;   // "LC03"
constexpr size_t kShortHeader = 8;
constexpr size_t kLongHeader = 20;
constexpr size_t kMaxDatagram = 65536;

uint32_t be32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
uint16_t be16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }

// The channel at p (at most `room` bytes, NUL-terminated), or its length
// beyond LCM's limit when it is not one.
size_t channel_length(const uint8_t* p, size_t room) {
  const size_t limit = std::min(room, UdpmReassembler::kMaxChannel + 1);
  const void* nul = std::memchr(p, 0, limit);
  return nul ? static_cast<size_t>(static_cast<const uint8_t*>(nul) - p) : UdpmReassembler::kMaxChannel + 1;
}

std::runtime_error inbox_error(const std::string& what, int port) {
  return std::runtime_error("LCM inbox on port " + std::to_string(port) + ": " + what + " (" +
                            std::strerror(errno) + ")");
}

// KEY=N from a udpm URL's options ("?ttl=0&recv_buf_size=..."), `absent` when not there.
int url_option(const std::string& options, const std::string& key, int absent) {
  for (size_t at = options.find(key + "="); at != std::string::npos; at = options.find(key + "=", at + 1))
    if (at > 0 && (options[at - 1] == '?' || options[at - 1] == '&'))
      return std::atoi(options.c_str() + at + key.size() + 1);
  return absent;
}
int recv_buf_size(const std::string& options) { return url_option(options, "recv_buf_size", 0); }

}  // namespace

void UdpmReassembler::drop(std::map<uint64_t, Partial>::iterator it) {
  pending_bytes_ -= it->second.data.size();
  partial_.erase(it);
}

bool UdpmReassembler::feed(uint64_t sender, const uint8_t* p, size_t size, int64_t recv_utime,
                           const InboxHandler& on_message) {
  if (size < kShortHeader) {
    ++discarded_;
    return false;
  }
  const uint32_t magic = be32(p);
  if (magic == kMagicShort) {
    const size_t n = channel_length(p + kShortHeader, size - kShortHeader);
    if (n > kMaxChannel) {
      ++discarded_;
      return false;
    }
    const std::string channel(reinterpret_cast<const char*>(p + kShortHeader), n);
    const size_t offset = kShortHeader + n + 1;
    on_message(channel, p + offset, size - offset, recv_utime);
    return true;
  }
  if (magic != kMagicLong || size < kLongHeader) {
    ++discarded_;
    return false;
  }
  const uint32_t seqno = be32(p + 4);
  const uint32_t total = be32(p + 8);
  const uint32_t offset = be32(p + 12);
  const uint16_t number = be16(p + 16);
  const uint16_t count = be16(p + 18);
  if (total > kMaxMessage || count == 0 || number >= count) {
    ++discarded_;
    return false;
  }
  const uint8_t* bytes = p + kLongHeader;
  size_t length = size - kLongHeader;
  std::string channel;
  if (number == 0) {
    const size_t n = channel_length(bytes, length);
    if (n > kMaxChannel) {
      ++discarded_;
      return false;
    }
    channel.assign(reinterpret_cast<const char*>(bytes), n);
    bytes += n + 1;
    length -= n + 1;
  }
  auto it = partial_.find(sender);
  // A fragment of another message from the same sender: the one in the
  // making lost a fragment (LCM drops it the same way).
  if (it != partial_.end() &&
      (it->second.seqno != seqno || it->second.data.size() != total || it->second.seen.size() != count)) {
    drop(it);
    ++discarded_;
    it = partial_.end();
  }
  if (it == partial_.end()) {
    if (pending_bytes_ + total > kMaxPending) {
      ++discarded_;
      return false;
    }
    Partial fresh;
    fresh.seqno = seqno;
    fresh.data.resize(total);
    fresh.fragments_left = count;
    fresh.seen.assign(count, false);
    pending_bytes_ += total;
    it = partial_.emplace(sender, std::move(fresh)).first;
  }
  Partial& m = it->second;
  if (static_cast<uint64_t>(offset) + length > m.data.size() || m.seen[number]) {
    drop(it);
    ++discarded_;
    return false;
  }
  if (number == 0) m.channel = std::move(channel);
  std::memcpy(m.data.data() + offset, bytes, length);
  m.seen[number] = true;
  if (--m.fragments_left > 0) return false;
  on_message(m.channel, m.data.data(), m.data.size(), recv_utime);
  drop(it);
  return true;
}

UdpmInbox::UdpmInbox(const UdpmUrl& url, int port) : packet_(kMaxDatagram + 1) {
  in_addr group{};
  if (::inet_aton(url.group.c_str(), &group) == 0) {
    errno = EINVAL;
    throw inbox_error("bad multicast group '" + url.group + "'", port);
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw inbox_error("cannot make a socket", port);
  const auto fail = [&](const std::string& what) {
    const auto error = inbox_error(what, port);
    ::close(fd_);
    fd_ = -1;
    return error;
  };
  const int one = 1;
  if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) throw fail("SO_REUSEADDR");
  if (const int want = recv_buf_size(url.options); want > 0) {
    // No receive thread empties this socket while the process works: its
    // buffer is the queue. SO_RCVBUFFORCE (with CAP_NET_ADMIN) passes the
    // system's net.core.rmem_max, SO_RCVBUF is capped by it, as LCM's is.
    if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &want, sizeof want) != 0)
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &want, sizeof want);
    int got = 0;
    socklen_t len = sizeof got;
    static bool warned = false;
    if (::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &got, &len) == 0 && got / 2 < want && !warned) {
      warned = true;  // Linux reports twice the size it was given
      spdlog::warn("hibre: the LCM inbox's receive buffer is {} bytes where its URL asks for {}: "
                   "a burst beyond it is lost; raise net.core.rmem_max (sysctl) to at least that",
                   got / 2, want);
    }
  }
  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) throw fail("cannot bind");
  ip_mreq mreq{};
  mreq.imr_multiaddr = group;
  mreq.imr_interface.s_addr = htonl(INADDR_ANY);
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0)
    throw fail("cannot join " + url.group);
}

UdpmInbox::~UdpmInbox() {
  if (fd_ >= 0) ::close(fd_);
}

int UdpmInbox::drain(const InboxHandler& on_message, int max_messages) {
  int messages = 0;
  while (messages < max_messages) {
    sockaddr_in from{};
    iovec vec{packet_.data(), kMaxDatagram};
    alignas(cmsghdr) char control[64];
    msghdr msg{};
    msg.msg_name = &from;
    msg.msg_namelen = sizeof from;
    msg.msg_iov = &vec;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_, &msg, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;  // EAGAIN: nothing left
    }
    int64_t recv_utime = 0;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMP) {
        timeval tv{};
        std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
        recv_utime = static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
      }
    }
    if (recv_utime == 0) recv_utime = wall_utime();
    const uint64_t sender = (uint64_t{from.sin_addr.s_addr} << 16) | from.sin_port;
    if (reassembler_.feed(sender, packet_.data(), static_cast<size_t>(n), recv_utime, on_message)) ++messages;
  }
  return messages;
}

UdpmSender::UdpmSender(const UdpmUrl& url) {
  if (::inet_aton(url.group.c_str(), &group_) == 0) {
    errno = EINVAL;
    throw inbox_error("bad multicast group '" + url.group + "'", url.port);
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw inbox_error("cannot make a socket to send on", url.port);
  // As LCM's publisher sets its socket: the URL's TTL (LCM's default is 0:
  // this host only) and multicast loopback, since the readers are here.
  const int ttl = url_option(url.options, "ttl", 0);
  const unsigned char ttl_byte = static_cast<unsigned char>(std::clamp(ttl, 0, 255));
  const unsigned char loop = 1;
  if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl_byte, sizeof ttl_byte) != 0 ||
      ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) != 0) {
    const auto error = inbox_error("cannot set the multicast options of a socket", url.port);
    ::close(fd_);
    throw error;
  }
}

UdpmSender::~UdpmSender() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpmSender::send(const std::vector<int>& ports, const std::string& channel, const void* data, size_t size) {
  if (ports.empty()) return;
  if (!fits(channel, size))
    throw std::invalid_argument("a message for one LCM datagram: too long (" + channel + ")");
  packet_.clear();
  const uint32_t header[2] = {htonl(kMagicShort), htonl(seqno_++)};
  const auto* h = reinterpret_cast<const uint8_t*>(header);
  packet_.insert(packet_.end(), h, h + sizeof header);
  packet_.insert(packet_.end(), channel.begin(), channel.end());
  packet_.push_back(0);
  const auto* d = static_cast<const uint8_t*>(data);
  packet_.insert(packet_.end(), d, d + size);
  iovec vec{packet_.data(), packet_.size()};
  to_.resize(ports.size());
  msgs_.resize(ports.size());
  for (size_t i = 0; i < ports.size(); ++i) {
    to_[i] = sockaddr_in{};
    to_[i].sin_family = AF_INET;
    to_[i].sin_addr = group_;
    to_[i].sin_port = htons(static_cast<uint16_t>(ports[i]));
    msgs_[i] = mmsghdr{};
    msgs_[i].msg_hdr.msg_name = &to_[i];
    msgs_[i].msg_hdr.msg_namelen = sizeof to_[i];
    msgs_[i].msg_hdr.msg_iov = &vec;
    msgs_[i].msg_hdr.msg_iovlen = 1;
  }
  // In the readers' order: sendmmsg sends them one after the other.
  for (size_t done = 0; done < msgs_.size();) {
    const int n = ::sendmmsg(fd_, msgs_.data() + done, static_cast<unsigned>(msgs_.size() - done), 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      // As LCM's publish: the message is lost, the caller goes on (said once).
      static bool warned = false;
      if (!warned) spdlog::warn("hibre: cannot send {} to the inbox on port {}: {}", channel, ports[done],
                                std::strerror(errno));
      warned = true;
      return;
    }
    done += static_cast<size_t>(n);
  }
}

}  // namespace hibre::rt
