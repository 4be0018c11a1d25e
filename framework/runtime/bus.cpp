#include "runtime/bus.hpp"

#include <poll.h>
#include <sys/time.h>

#include <chrono>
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

Bus::Bus(const std::string& url) : url_(resolve_url(url)), lcm_(url_) {
  if (!lcm_.good()) {
    throw std::runtime_error("cannot open LCM at '" + url_ +
                             "' (for udpm, is there a multicast route? see tools/netns-run)");
  }
}

Bus::~Bus() = default;

void Bus::publish(const std::string& channel, const void* data, size_t size) {
  lcm_.publish(channel, data, static_cast<unsigned int>(size));
}

void Bus::subscribe(const std::string& channel, Handler handler, int queue_capacity,
                    size_t max_size) {
  auto sub = std::make_unique<Subscription>();
  sub->handler = std::move(handler);
  sub->max_size = max_size;
  sub->oversize_dropped = &oversize_dropped_;
  lcm::Subscription* s = lcm_.subscribe(channel, &Subscription::on_message, sub.get());
  if (s && queue_capacity > 0) s->setQueueCapacity(queue_capacity);
  subscriptions_.push_back(std::move(sub));
}

int Bus::handle(int timeout_ms) {
  // lcm::handleTimeout blocks for the whole timeout on some providers when no
  // message comes; poll the file descriptor ourselves, then drain.
  int handled = 0;
  pollfd pfd{lcm_.getFileno(), POLLIN, 0};
  int r = ::poll(&pfd, 1, timeout_ms < 0 ? -1 : timeout_ms);
  while (r > 0 && (pfd.revents & POLLIN)) {
    if (lcm_.handle() != 0) break;
    ++handled;
    pfd.revents = 0;
    r = ::poll(&pfd, 1, 0);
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
