#include "app/recorder.hpp"

#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include <hibre/clock_tick_t.hpp>

#include "runtime/module.hpp"


namespace hibre::supervisor {

Recorder::Recorder(const std::string& path, rt::Bus& bus, LogFilterSpec filter)
    : path_(path), filter_(std::move(filter)), bus_(bus), log_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!log_->good()) throw std::runtime_error("cannot create the log file " + path);
  // Any size: the log keeps what came, even what no module would decode.
  bus_.subscribe(".*", [this](const rt::Message& m) { on_message(m); }, kQueueCapacity, SIZE_MAX);
  thread_ = std::thread([this] { record_loop(); });
}

void Recorder::record_loop() {
  while (!stop_.load(std::memory_order_relaxed)) {
    try {
      bus_.handle(20);
    } catch (const std::exception& e) {
      // A route table that cannot be read: the bus keeps its group socket.
      spdlog::error("hibre-supervisor: the recorder's bus: {}", e.what());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

Recorder::~Recorder() { close(); }

void Recorder::on_message(const rt::Message& m) {
  const std::string& channel = m.channel;
  if (failed_) {
    ++lost_;
    return;
  }
  // Seen, whether the filter keeps ticks or not (--log-exclude may leave
  // them out): what came before it has been handled.
  if (channel == rt::kTickChannel) {
    hibre::clock_tick_t t{};
    if (rt::decode(m.data, m.size, t) && t.tick > recorded_tick_.load(std::memory_order_relaxed))
      recorded_tick_.store(t.tick, std::memory_order_release);
  }
  if (!log_ || !filter_.keep(channel)) return;
  lcm::LogEvent e;
  e.eventnum = events_;
  e.timestamp = m.recv_utime;
  e.channel = channel;
  e.datalen = static_cast<int32_t>(m.size);
  e.data = const_cast<uint8_t*>(m.data);
  errno = 0;
  if (log_->writeEvent(&e) != 0) {
    ++events_;  // counted, then taken back with the rest of the unflushed ones
    fail(errno != 0 ? errno : EIO);
    return;
  }
  ++events_;
  bytes_ += static_cast<int64_t>(m.size);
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
  if (thread_.joinable()) {
    stop_ = true;
    thread_.join();
    // What came before close() and is still in the socket.
    while (bus_.handle(0) > 0) {
    }
  }
  if (!log_) return;
  flush();
  log_.reset();  // lcm_eventlog_destroy closes the file
}

}  // namespace hibre::supervisor
