#include "app/recorder.hpp"

#include <poll.h>
#include <sys/epoll.h>
#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "runtime/bus_lanes.hpp"

namespace hibre::supervisor {

Recorder::Recorder(const std::string& path, const std::string& lcm_url, LogFilterSpec filter)
    : path_(path), filter_(std::move(filter)), lcm_(lcm_url), log_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!log_->good()) throw std::runtime_error("cannot create the log file " + path);
  if (!lcm_.good()) throw std::runtime_error("the recorder cannot open LCM at " + lcm_url);
  lcm_.subscribe(".*", &Recorder::on_message, this)->setQueueCapacity(kQueueCapacity);
  // Every lane too: the log holds every channel wherever it travels.
  if (rt::lanes_enabled()) {
    for (const auto& lane : rt::lanes_of(lcm_url)) {
      lanes_.push_back(std::make_unique<lcm::LCM>(lane.url));
      if (!lanes_.back()->good()) throw std::runtime_error("the recorder cannot open LCM at " + lane.url);
      lanes_.back()->subscribe(".*", &Recorder::on_message, this)->setQueueCapacity(kQueueCapacity);
    }
  }
  if (!lanes_.empty()) {
    epoll_fd_ = ::epoll_create1(EPOLL_CLOEXEC);
    if (epoll_fd_ < 0) throw std::runtime_error("the recorder cannot create an epoll descriptor");
    epoll_event ev{};
    ev.events = EPOLLIN;
    ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, lcm_.getFileno(), &ev);
    for (auto& l : lanes_) ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, l->getFileno(), &ev);
  }
}

Recorder::~Recorder() {
  close();
  if (epoll_fd_ >= 0) ::close(epoll_fd_);
}

int Recorder::drain() {
  std::vector<lcm::LCM*> sources{&lcm_};
  for (auto& l : lanes_) sources.push_back(l.get());
  int n = 0;
  for (bool any = true; any;) {
    any = false;
    for (auto* l : sources) {
      pollfd p{l->getFileno(), POLLIN, 0};
      if (::poll(&p, 1, 0) > 0 && (p.revents & POLLIN) && l->handle() == 0) {
        ++n;
        any = true;
      }
    }
  }
  return n;
}

void Recorder::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (failed_) {
    ++lost_;
    return;
  }
  if (!log_ || !filter_.keep(channel)) return;
  lcm::LogEvent e;
  e.eventnum = events_;
  e.timestamp = rbuf->recv_utime;
  e.channel = channel;
  e.datalen = static_cast<int32_t>(rbuf->data_size);
  e.data = rbuf->data;
  errno = 0;
  if (log_->writeEvent(&e) != 0) {
    ++events_;  // counted, then taken back with the rest of the unflushed ones
    fail(errno != 0 ? errno : EIO);
    return;
  }
  ++events_;
  bytes_ += static_cast<int64_t>(rbuf->data_size);
  ++channels_[channel];
  if (++unflushed_ >= kFlushEvery) flush();
}

void Recorder::flush() {
  if (!log_ || failed_) return;
  FILE* f = log_->getFilePtr();
  errno = 0;
  if (std::fflush(f) != 0) {
    fail(errno != 0 ? errno : EIO);
    return;
  }
  unflushed_ = 0;
  good_offset_ = std::ftell(f);
  good_events_ = events_;
  good_bytes_ = bytes_;
  good_channels_ = channels_;
}

void Recorder::fail(int error) {
  failed_ = true;
  error_ = std::strerror(error);
  FILE* f = log_->getFilePtr();
  // What stdio still holds would be written at close, after the cut: drop it.
  __fpurge(f);
  if (::ftruncate(::fileno(f), good_offset_) != 0)
    error_ += std::string("; cutting the log back failed too: ") + std::strerror(errno);
  lost_ += events_ - good_events_;
  events_ = good_events_;
  bytes_ = good_bytes_;
  channels_ = good_channels_;
}

void Recorder::close() {
  if (!log_) return;
  flush();
  log_.reset();  // lcm_eventlog_destroy closes the file
}

}  // namespace hibre::supervisor
