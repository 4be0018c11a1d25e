#include "runtime/bus.hpp"

#include <poll.h>
#include <sys/epoll.h>
#include <unistd.h>
#include <sys/time.h>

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

static std::string resolve_url(const std::string& url) {
  if (!url.empty()) return url;
  if (const char* env = std::getenv("HIBRE_LCM_URL"); env && *env) return env;
  return default_lcm_url();
}

struct Bus::Subscription {
  Handler handler;
  size_t max_size = kMaxMessageSize;
  int64_t* oversize_dropped = nullptr;
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    // Before the handler, so that no handler decodes or copies it.
    if (rbuf->data_size > max_size) {
      if ((*oversize_dropped)++ == 0)
        spdlog::warn("hibre: dropped a message of {} bytes on {} (at most {}); more are only counted",
                     rbuf->data_size, channel, max_size);
      return;
    }
    // An exception must not cross LCM's C callback: it would abort the process.
    try {
      handler(Message{channel, static_cast<const uint8_t*>(rbuf->data), rbuf->data_size,
                      rbuf->recv_utime});
    } catch (const std::exception& e) {
      spdlog::error("handler of {} threw: {}", channel, e.what());
    }
  }
};

static std::runtime_error cannot_open(const std::string& url) {
  return std::runtime_error("cannot open LCM at '" + url +
                            "' (for udpm, is there a multicast route? see tools/netns-run)");
}

Bus::Bus(const std::string& url) : url_(resolve_url(url)), lcm_(url_) {
  if (!lcm_.good()) throw cannot_open(url_);
  if (lanes_enabled()) lanes_ = lanes_of(url_);
  lane_ends_.resize(lanes_.size());
  if (!lanes_.empty()) {
    epoll_fd_ = ::epoll_create1(EPOLL_CLOEXEC);
    if (epoll_fd_ < 0) throw std::runtime_error("cannot create an epoll descriptor for the bus");
    epoll_event ev{};
    ev.events = EPOLLIN;
    ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, lcm_.getFileno(), &ev);
  }
}

Bus::~Bus() {
  if (epoll_fd_ >= 0) ::close(epoll_fd_);
}

lcm::LCM& Bus::lane_lcm(size_t lane) {
  auto& end = lane_ends_[lane];
  if (!end.lcm) {
    end.lcm = std::make_unique<lcm::LCM>(lanes_[lane].url);
    if (!end.lcm->good()) {
      end.lcm.reset();
      throw cannot_open(lanes_[lane].url);
    }
  }
  return *end.lcm;
}

void Bus::receive_on(size_t lane) {
  auto& end = lane_ends_[lane];
  if (end.receiving) return;
  epoll_event ev{};
  ev.events = EPOLLIN;
  // getFileno() makes LCM join the lane's group.
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, lane_lcm(lane).getFileno(), &ev);
  end.receiving = true;
}

int Bus::fileno() { return epoll_fd_ >= 0 ? epoll_fd_ : lcm_.getFileno(); }

std::vector<std::string> Bus::receiving_urls() const {
  std::vector<std::string> out{url_};
  for (size_t i = 0; i < lanes_.size(); ++i)
    if (lane_ends_[i].receiving) out.push_back(lanes_[i].url);
  return out;
}

void Bus::publish(const std::string& channel, const void* data, size_t size) {
  lcm::LCM& lcm = [&]() -> lcm::LCM& {
    if (lanes_.empty()) return lcm_;
    const auto lane = lane_of_channel(lanes_, channel);
    return lane ? lane_lcm(*lane) : lcm_;
  }();
  lcm.publish(channel, data, static_cast<unsigned int>(size));
}

void Bus::subscribe(const std::string& channel, Handler handler, int queue_capacity,
                    size_t max_size) {
  auto sub = std::make_unique<Subscription>();
  sub->handler = std::move(handler);
  sub->max_size = max_size;
  sub->oversize_dropped = &oversize_dropped_;
  const auto on = [&](lcm::LCM& lcm) {
    lcm::Subscription* s = lcm.subscribe(channel, &Subscription::on_message, sub.get());
    if (s && queue_capacity > 0) s->setQueueCapacity(queue_capacity);
  };
  // A lane's own channel is only on its lane; a pattern (`hibre watch .*`,
  // a recorder) on the main URL and on every lane it may match.
  const auto exact = lanes_.empty() ? std::nullopt : lane_of_channel(lanes_, channel);
  if (!exact) on(lcm_);
  for (const size_t lane : exact ? std::vector<size_t>{*exact} : lanes_of_pattern(lanes_, channel)) {
    receive_on(lane);
    on(lane_lcm(lane));
  }
  subscriptions_.push_back(std::move(sub));
}

int Bus::handle(int timeout_ms) {
  // lcm::handleTimeout blocks for the whole timeout on some providers when no
  // message comes; poll the file descriptors ourselves, then drain.
  std::vector<lcm::LCM*> sources{&lcm_};
  for (auto& end : lane_ends_)
    if (end.receiving) sources.push_back(end.lcm.get());
  std::vector<pollfd> pfds;
  for (auto* l : sources) pfds.push_back({l->getFileno(), POLLIN, 0});
  int handled = 0;
  int r = ::poll(pfds.data(), pfds.size(), timeout_ms < 0 ? -1 : timeout_ms);
  while (r > 0) {
    bool any = false;
    for (size_t i = 0; i < pfds.size(); ++i) {
      if (!(pfds[i].revents & POLLIN)) continue;
      if (sources[i]->handle() != 0) continue;
      ++handled;
      any = true;
    }
    if (!any) break;
    for (auto& p : pfds) p.revents = 0;
    r = ::poll(pfds.data(), pfds.size(), 0);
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
