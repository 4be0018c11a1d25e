#include "app/recorder.hpp"

#include <poll.h>
#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace hibre::supervisor {

Recorder::Recorder(const std::string& path, const std::string& lcm_url, LogFilterSpec filter)
    : path_(path), filter_(std::move(filter)), lcm_(lcm_url), log_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!log_->good()) throw std::runtime_error("cannot create the log file " + path);
  if (!lcm_.good()) throw std::runtime_error("the recorder cannot open LCM at " + lcm_url);
  lcm_.subscribe(".*", &Recorder::on_message, this)->setQueueCapacity(kQueueCapacity);
}

Recorder::~Recorder() { close(); }

int Recorder::drain() {
  int n = 0;
  pollfd p{lcm_.getFileno(), POLLIN, 0};
  while (::poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
    if (lcm_.handle() != 0) break;
    ++n;
    p.revents = 0;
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
