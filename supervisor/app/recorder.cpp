#include "app/recorder.hpp"

#include <poll.h>

#include <cstdio>
#include <stdexcept>

namespace hibre::supervisor {

Recorder::Recorder(const std::string& path, const std::string& lcm_url)
    : path_(path), lcm_(lcm_url), log_(std::make_unique<lcm::LogFile>(path, "w")) {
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
  if (!log_) return;
  lcm::LogEvent e;
  e.eventnum = events_;
  e.timestamp = rbuf->recv_utime;
  e.channel = channel;
  e.datalen = static_cast<int32_t>(rbuf->data_size);
  e.data = rbuf->data;
  if (log_->writeEvent(&e) != 0) {
    failed_ = true;
    return;
  }
  ++events_;
  bytes_ += static_cast<int64_t>(rbuf->data_size);
  ++channels_[channel];
  if (++unflushed_ >= kFlushEvery) flush();
}

void Recorder::flush() {
  if (!log_) return;
  std::fflush(log_->getFilePtr());
  unflushed_ = 0;
}

void Recorder::close() {
  if (!log_) return;
  flush();
  log_.reset();  // lcm_eventlog_destroy closes the file
}

}  // namespace hibre::supervisor
