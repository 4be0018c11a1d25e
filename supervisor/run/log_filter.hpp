#pragma once
// Which messages the run's log keeps: every one, except channels left out
// (`hibre run --log-exclude CH`) and channels decimated (`--log-decimate
// CH=N`: the first message of the channel and then every Nth). Channels are
// LCM regular expressions (matched whole, as LCM subscribes), so that
// `--log-exclude 'HIBRE/.*/status'` leaves out every status poster. Pure:
// the recorder asks keep() for each message, in the order they came, so the
// same run keeps the same messages.
#include <cstdint>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hibre::supervisor {

struct LogFilterSpec {
  std::vector<std::string> exclude;          // channel patterns left out
  std::map<std::string, int64_t> decimate;   // channel pattern -> keep 1 in N (N >= 1)
};

// Parses "CHANNEL=N" (N an integer >= 1) into `spec.decimate`; returns "" or
// what is wrong with `arg`.
std::string add_decimation(LogFilterSpec& spec, const std::string& arg);

class LogFilter {
 public:
  // Throws std::invalid_argument (with the pattern and why) for a pattern
  // that is not a regular expression or a factor below 1.
  explicit LogFilter(LogFilterSpec spec = {});

  // Whether the next message on `channel` goes into the log; counts those
  // that do not.
  bool keep(const std::string& channel);

  bool empty() const { return rules_.empty(); }
  // Messages not logged per channel (left out or decimated away).
  const std::map<std::string, int64_t>& dropped() const { return dropped_; }
  // The spec and dropped(), for summary.json's log section.
  nlohmann::json to_json() const;

 private:
  struct Rule {
    std::string pattern;
    std::regex re;
    int64_t every = 0;  // 0: left out; N: keep 1 in N
  };
  struct Channel {
    const Rule* rule = nullptr;  // the first rule that matches it, if any
    int64_t seen = 0;
  };
  LogFilterSpec spec_;
  std::vector<Rule> rules_;
  std::map<std::string, Channel> channels_;  // every channel seen, its rule resolved once
  std::map<std::string, int64_t> dropped_;
};

}  // namespace hibre::supervisor
