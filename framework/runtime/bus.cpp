#include "runtime/bus.hpp"

#include <poll.h>
#include <sys/epoll.h>
#include <unistd.h>
#include <sys/time.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <cstdlib>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "runtime/logging.hpp"

namespace hibre::rt {

namespace {
// spdlog's default logger writes to stdout, a program's output (--interface,
// a CLI's answers): until the process calls init_logging, log on stderr.
const bool kLogOnStderr = (init_logging("hibre", "info"), true);
}  // namespace

std::string default_lcm_url() { return "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608"; }

std::string resolve_lcm_url(const std::string& url) {
  if (!url.empty()) return url;
  if (const char* env = std::getenv("HIBRE_LCM_URL"); env && *env) return env;
  return default_lcm_url();
}

struct Bus::Subscription {
  std::string pattern;  // as subscribed: an exact name or an LCM regular expression
  int queue_capacity = 0;
  Handler handler;
  size_t max_size = kMaxMessageSize;
  int64_t* oversize_dropped = nullptr;
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    deliver(channel, static_cast<const uint8_t*>(rbuf->data), rbuf->data_size, rbuf->recv_utime);
  }
  void deliver(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
    // Before the handler, so that no handler decodes or copies it.
    if (size > max_size) {
      if ((*oversize_dropped)++ == 0)
        spdlog::warn("hibre: dropped a message of {} bytes on {} (at most {}); more are only counted",
                     size, channel, max_size);
      return;
    }
    // An exception must not cross LCM's C callback: it would abort the process.
    try {
      handler(Message{channel, data, size, recv_utime});
    } catch (const std::exception& e) {
      spdlog::error("handler of {} threw: {}", channel, e.what());
    }
  }
};

static std::runtime_error cannot_open(const std::string& url) {
  return std::runtime_error("cannot open LCM at '" + url +
                            "' (for udpm, is there a multicast route? see tools/netns-run)");
}

Bus::Bus(const std::string& url, RouteRank rank)
    : url_(resolve_lcm_url(url)), rank_(rank), lcm_(url_) {
  inbox_handler_ = [this](const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
    on_inbox_message(channel, data, size, recv_utime);
  };
  if (!lcm_.good()) throw cannot_open(url_);
  epoll_fd_ = ::epoll_create1(EPOLL_CLOEXEC);
  if (epoll_fd_ < 0) throw std::runtime_error("cannot create an epoll descriptor for the bus");
  join_routes();
}

Bus::~Bus() { ::close(epoll_fd_); }

void Bus::join_routes() {
  auto table = RouteTable::join(url_, rank_);
  if (!table) return;
  auto inbox = std::make_unique<UdpmInbox>(table->udpm_url(), table->inbox_port());
  std::lock_guard<std::mutex> lock(routes_mutex_);
  if (inbox_) {
    const int old = inbox_->fd();
    ::epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, old, nullptr);
    polled_.erase(std::remove(polled_.begin(), polled_.end(), old), polled_.end());
  }
  inbox_publishers_.clear();
  sender_ = std::make_unique<UdpmSender>(table->udpm_url());
  routes_ = std::move(table);
  inbox_ = std::move(inbox);
  // The socket is joined: from here on every publisher that reads the
  // table sends this bus's channels here.
  for (auto& sub : subscriptions_) routes_->add_subscription(sub->pattern);
}

const std::vector<Bus::Subscription*>& Bus::inbox_readers(const std::string& channel) {
  const auto it = inbox_readers_.find(channel);
  if (it != inbox_readers_.end()) return it->second;
  std::vector<Subscription*> readers;
  for (auto& sub : subscriptions_)
    if (channel_matches(sub->pattern, channel)) readers.push_back(sub.get());
  return inbox_readers_.emplace(channel, std::move(readers)).first->second;
}

void Bus::on_inbox_message(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
  // Every subscription the channel matches, in the order they were made, as
  // LCM dispatches. By index, up to those there were: a handler may
  // subscribe (subscribe() appends to this very list; unordered_map keeps
  // its values in place).
  const std::vector<Subscription*>& readers = inbox_readers(channel);
  const size_t n = readers.size();
  for (size_t i = 0; i < n; ++i) readers[i]->deliver(channel, data, size, recv_utime);
}

void Bus::check_routes() {
  const int64_t now = monotonic_utime();
  if (now < next_route_check_us_) return;
  next_route_check_us_ = now + 250000;
  // Made before the run's table, or left in an ended run's: join the
  // table that is there now, if any.
  if (!routes_ || !routes_->current()) join_routes();
}

int Bus::fileno() {
  check_routes();
  // Both sockets; the inbox's changes when a late table is joined.
  for (const int fd : {lcm_.getFileno(), inbox_ ? inbox_->fd() : -1}) {
    if (fd < 0) continue;
    if (std::find(polled_.begin(), polled_.end(), fd) != polled_.end()) continue;
    epoll_event ev{};
    ev.events = EPOLLIN;
    ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, fd, &ev);
    polled_.push_back(fd);
  }
  return epoll_fd_;
}

std::string Bus::receiving_url() const { return routes_ ? routes_->inbox_url() : url_; }

lcm::LCM& Bus::inbox_publisher(int port) {
  auto& slot = inbox_publishers_[port];
  if (!slot) {
    // Publishing only: LCM joins a group when one subscribes or asks for the
    // descriptor, never for a publish, so this socket receives nothing.
    auto lcm = std::make_unique<lcm::LCM>(routes_->url_of(port));
    if (!lcm->good()) throw cannot_open(routes_->url_of(port));
    slot = std::move(lcm);
  }
  return *slot;
}

void Bus::publish(const std::string& channel, const void* data, size_t size) {
  std::lock_guard<std::mutex> lock(routes_mutex_);
  if (!routes_) {
    lcm_.publish(channel, data, static_cast<unsigned int>(size));
    return;
  }
  // Every reader, by rank, before returning: what the caller sends next is
  // behind this message in every socket (bus_routes.hpp). One datagram's
  // worth in one system call for all of them; bigger ones fragmented by LCM.
  const std::vector<int>& readers = routes_->readers(channel);
  if (UdpmSender::fits(channel, size)) {
    sender_->send(readers, channel, data, size);
    return;
  }
  for (const int port : readers) inbox_publisher(port).publish(channel, data, static_cast<unsigned int>(size));
}

void Bus::lcm_subscribe(lcm::LCM& lcm, Subscription& sub) {
  lcm::Subscription* s = lcm.subscribe(sub.pattern, &Subscription::on_message, &sub);
  if (s && sub.queue_capacity > 0) s->setQueueCapacity(sub.queue_capacity);
}

void Bus::subscribe(const std::string& channel, Handler handler, int queue_capacity,
                    size_t max_size) {
  auto sub = std::make_unique<Subscription>();
  sub->pattern = channel;
  sub->queue_capacity = queue_capacity;
  sub->handler = std::move(handler);
  sub->max_size = max_size;
  sub->oversize_dropped = &oversize_dropped_;
  lcm_subscribe(lcm_, *sub);
  std::lock_guard<std::mutex> lock(routes_mutex_);
  // The channels the inbox has seen that this pattern matches read it too, last.
  for (auto& [name, readers] : inbox_readers_)
    if (channel_matches(channel, name)) readers.push_back(sub.get());
  subscriptions_.push_back(std::move(sub));
  // The inbox's socket is joined: from here on every publisher sends this
  // channel here.
  if (routes_) routes_->add_subscription(channel);
}

int Bus::handle(int timeout_ms) {
  check_routes();
  // lcm::handleTimeout blocks for the whole timeout on some providers when no
  // message comes; poll the descriptors ourselves, then drain.
  pollfd pfds[2] = {{lcm_.getFileno(), POLLIN, 0}, {inbox_ ? inbox_->fd() : -1, POLLIN, 0}};
  const nfds_t n = inbox_ ? 2 : 1;
  int handled = 0;
  int r = ::poll(pfds, n, timeout_ms < 0 ? -1 : timeout_ms);
  while (r > 0) {
    bool any = false;
    if ((pfds[0].revents & POLLIN) && lcm_.handle() == 0) {
      ++handled;
      any = true;
    }
    if (n > 1 && (pfds[1].revents & POLLIN)) {
      const int got = inbox_->drain(inbox_handler_);
      handled += got;
      any = any || got > 0;
    }
    if (!any) break;
    for (auto& p : pfds) p.revents = 0;
    r = ::poll(pfds, n, 0);
  }
  return handled;
}

int64_t wall_utime() {
  timeval tv;
  gettimeofday(&tv, nullptr);
  return static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

int64_t monotonic_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace hibre::rt
