#pragma once
// Routes: each process receives on a multicast port of its own (its inbox),
// and a publisher sends a message to the inboxes of the processes that
// subscribed to its channel only.
//
// Why: LCM's udpm provider delivers every message of a group to every
// socket of the group, and Debian's LCM 1.3.1 then wakes two threads of
// each process (its receive thread and, through a pipe, its loop) before the
// process drops in user space what it did not subscribe. In a lockstep run
// of nine processes that was most of the run's CPU: every process woke for
// every tick, acknowledgement, encoder reading and frame (docs/performance.md).
//
// Why it keeps a lockstep run deterministic: each process receives the
// run's messages on one socket, and a publish sends to every reader before
// it returns. On loopback a datagram is in its reader's socket when sendmsg
// returns, so what was sent before a message (the posters before the
// acknowledgement, the acknowledgements before the next tick) is before it
// in every socket. One thing a single group gave that k sends do not: a
// reader served early could react before a later reader has the message (the
// supervisor's request caused by tick T reaching a module before tick T).
// So readers are served by rank: recorders first (what they record precedes
// every reaction to it), the modules, then the supervisor's sequencer last
// (its requests follow the tick in every module's socket). Posters need no
// rank: lockstep promotes them by their stamps (Module::promote_inputs).
//
// The table: a file per (network namespace, group, port), made by the
// process that owns the run (the supervisor, MissionRun) and removed when it
// ends. Every hibre Bus opened on that URL in that namespace while the owner
// lives routes (a `hibre watch` too); the others, and every LCM tool that is
// not hibre's (lcm-spy, lcm-logger), see nothing of the run: use the run's
// log, or `hibre watch`. Lines are appended under flock(2):
//   hibre-lcm-routes 1 <owner pid> <first inbox port>
//   inbox <port> <pid> <rank>
//   sub <port> <LCM channel pattern>
// Pure of LCM: the Bus (bus.cpp) uses it.
#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace hibre::rt {

// The order a publish serves its readers in (see above).
enum class RouteRank : int { first = 0, normal = 1, last = 2 };

// A udpm URL taken apart: udpm://GROUP:PORT?OPTIONS.
struct UdpmUrl {
  std::string group;
  int port = 7667;
  std::string options;  // "?ttl=0&..." or ""
  std::string with_port(int p) const;
};
std::optional<UdpmUrl> parse_udpm(const std::string& url);

// Where the table of `url` lives in this process's network namespace
// ($HIBRE_LCM_ROUTES_DIR, else /dev/shm, else /tmp); nullopt for a URL that
// is not udpm.
std::optional<std::string> route_table_path(const std::string& url);

// Whether LCM channel `channel` matches subscription `pattern` as LCM
// matches it (a regular expression, whole); a pattern std::regex cannot read
// matches everything (an extra message is dropped by the reader's LCM).
bool channel_matches(const std::string& pattern, const std::string& channel);

// The owner's side: makes the table of `url` (replacing a stale one) and
// removes it when destroyed. Throws std::runtime_error when it cannot.
class RouteTableOwner {
 public:
  explicit RouteTableOwner(const std::string& url);
  ~RouteTableOwner();
  RouteTableOwner(const RouteTableOwner&) = delete;
  RouteTableOwner& operator=(const RouteTableOwner&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A member's side: one process's inbox and its view of everyone's
// subscriptions. Not thread-safe by itself: the Bus serializes its calls.
class RouteTable {
 public:
  // The table of `url` when a live owner made one, this process's inbox
  // claimed in it; nullptr when there is none (the Bus then uses `url` as
  // LCM does). Throws std::runtime_error when the table exists but cannot
  // be read or written.
  static std::unique_ptr<RouteTable> join(const std::string& url, RouteRank rank = RouteRank::normal);
  ~RouteTable();
  RouteTable(const RouteTable&) = delete;
  RouteTable& operator=(const RouteTable&) = delete;

  int inbox_port() const { return inbox_port_; }
  std::string inbox_url() const { return url_.with_port(inbox_port_); }
  std::string url_of(int port) const { return url_.with_port(port); }
  const UdpmUrl& udpm_url() const { return url_; }
  const std::string& path() const { return path_; }
  // Whether `path()` is still this table (not removed, nor replaced by the
  // table of a later run).
  bool current() const;

  // Records that this process's inbox subscribes to `pattern`.
  void add_subscription(const std::string& pattern);

  // The inbox ports subscribed to `channel`, each once (this process's own
  // included when it subscribed), by rank: re-read when the table grew.
  const std::vector<int>& readers(const std::string& channel);

 private:
  RouteTable(std::string path, UdpmUrl url, int fd);
  void append_locked(const std::string& line);
  void refresh();  // reads what was appended since the last read

  struct Subscription {
    int port;
    std::string pattern;
  };
  std::string path_;
  UdpmUrl url_;
  int fd_ = -1;
  int inbox_port_ = -1;
  ino_t inode_ = 0;
  int64_t read_to_ = 0;  // bytes of the table parsed so far
  std::string partial_;  // a line not yet ended at read_to_
  std::vector<Subscription> subscriptions_;
  std::unordered_map<int, int> rank_of_;  // inbox port -> RouteRank
  std::unordered_map<std::string, std::vector<int>> readers_;  // by channel
};

}  // namespace hibre::rt
