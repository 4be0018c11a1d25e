#include "app/recorder.hpp"

#include <cstdio>
#include <stdexcept>

namespace hibre::supervisor {

Recorder::Recorder(const std::string& path)
    : path_(path), log_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!log_->good()) throw std::runtime_error("cannot create the log file " + path);
}

Recorder::~Recorder() { close(); }

void Recorder::attach(rt::Bus& bus) {
  bus.subscribe(".*", [this](const rt::Message& m) { record(m); });
}

void Recorder::record(const rt::Message& m) {
  if (!log_) return;
  lcm::LogEvent e;
  e.eventnum = events_;
  e.timestamp = m.recv_utime;
  e.channel = m.channel;
  e.datalen = static_cast<int32_t>(m.size);
  e.data = const_cast<uint8_t*>(m.data);  // LCM's API is not const; it only reads
  if (log_->writeEvent(&e) != 0) {
    failed_ = true;
    return;
  }
  ++events_;
  bytes_ += static_cast<int64_t>(m.size);
  ++channels_[m.channel];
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
