#include "runtime/bus_routes.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace hibre::rt {

namespace {

constexpr const char* kMagic = "hibre-lcm-routes";
// Inboxes start this far above the group's port, away from the ports next
// to it that other tools of a host may use.
constexpr int kFirstInboxOffset = 100;

std::runtime_error table_error(const std::string& path, const std::string& what) {
  return std::runtime_error("LCM route table " + path + ": " + what + " (" + std::strerror(errno) + ")");
}

bool alive(pid_t pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

// Holds flock(2) on a descriptor for a scope.
struct Locked {
  int fd;
  explicit Locked(int f) : fd(f) {
    while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~Locked() { ::flock(fd, LOCK_UN); }
};

std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  off_t at = 0;
  for (;;) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, at);
    if (n <= 0) break;
    out.append(buf, static_cast<size_t>(n));
    at += n;
  }
  return out;
}

// The header's owner pid and first inbox port, when the text starts with one.
std::optional<std::pair<pid_t, int>> header_of(const std::string& text) {
  std::istringstream in(text.substr(0, text.find('\n')));
  std::string magic;
  int version = 0;
  long pid = 0;
  int first = 0;
  if (!(in >> magic >> version >> pid >> first) || magic != kMagic || version != 1) return std::nullopt;
  return std::make_pair(static_cast<pid_t>(pid), first);
}

}  // namespace

std::string UdpmUrl::with_port(int p) const { return "udpm://" + group + ":" + std::to_string(p) + options; }

std::optional<UdpmUrl> parse_udpm(const std::string& url) {
  static const std::regex udpm(R"(^udpm://([^:?/]*)(:([0-9]+))?(\?.*)?$)");
  std::smatch m;
  if (!std::regex_match(url, m, udpm)) return std::nullopt;
  UdpmUrl u;
  u.group = m[1].str();
  if (m[3].matched) u.port = std::atoi(m[3].str().c_str());
  u.options = m[4].str();
  if (u.port <= 0 || u.port > 65535) return std::nullopt;
  return u;
}

std::optional<std::string> route_table_path(const std::string& url) {
  const auto u = parse_udpm(url);
  if (!u) return std::nullopt;
  // The network namespace's identity: two runs in two namespaces (the
  // tests, BARN's worlds) each have their own table.
  struct stat ns {};
  const unsigned long netns = ::stat("/proc/self/ns/net", &ns) == 0 ? static_cast<unsigned long>(ns.st_ino) : 0;
  std::string dir;
  if (const char* env = std::getenv("HIBRE_LCM_ROUTES_DIR"); env && *env)
    dir = env;
  else
    dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return dir + "/hibre-lcm-routes." + std::to_string(netns) + "." + u->group + "." + std::to_string(u->port);
}

bool channel_matches(const std::string& pattern, const std::string& channel) {
  if (pattern == channel) return true;
  try {
    return std::regex_match(channel, std::regex(pattern, std::regex::ECMAScript | std::regex::nosubs));
  } catch (const std::regex_error&) {
    return true;
  }
}

RouteTableOwner::RouteTableOwner(const std::string& url) {
  const auto u = parse_udpm(url);
  const auto path = route_table_path(url);
  if (!u || !path) throw std::runtime_error("LCM routes need a udpm:// URL, not '" + url + "'");
  path_ = *path;
  // Written whole under another name, then renamed: a member never reads a
  // table without its header.
  const std::string tmp = path_ + ".new." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw table_error(tmp, "cannot create it");
  const std::string header = std::string(kMagic) + " 1 " + std::to_string(::getpid()) + " " +
                             std::to_string(u->port + kFirstInboxOffset) + "\n";
  const bool written = ::write(fd, header.data(), header.size()) == static_cast<ssize_t>(header.size());
  ::close(fd);
  if (!written || ::rename(tmp.c_str(), path_.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw table_error(path_, "cannot write it");
  }
}

RouteTableOwner::~RouteTableOwner() { ::unlink(path_.c_str()); }

std::unique_ptr<RouteTable> RouteTable::join(const std::string& url, RouteRank rank) {
  const auto u = parse_udpm(url);
  const auto path = route_table_path(url);
  if (!u || !path) return nullptr;
  const int fd = ::open(path->c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return nullptr;
    throw table_error(*path, "cannot open it");
  }
  std::unique_ptr<RouteTable> table(new RouteTable(*path, *u, fd));
  {
    Locked lock(fd);
    const std::string text = read_all(fd);
    const auto header = header_of(text);
    if (!header || !alive(header->first)) return nullptr;  // stale: its run is over
    int port = header->second;
    std::istringstream lines(text);
    std::string line;
    // The next port after every inbox claimed so far.
    while (std::getline(lines, line)) {
      std::istringstream in(line);
      std::string kind;
      int p = 0;
      if (in >> kind >> p && kind == "inbox") port = std::max(port, p + 1);
    }
    if (port > 65535) {
      errno = ENOSPC;
      throw table_error(*path, "no port left for an inbox");
    }
    table->inbox_port_ = port;
    table->append_locked("inbox " + std::to_string(port) + " " + std::to_string(::getpid()) + " " +
                         std::to_string(static_cast<int>(rank)) + "\n");
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0) table->inode_ = st.st_ino;
  return table;
}

RouteTable::RouteTable(std::string path, UdpmUrl url, int fd)
    : path_(std::move(path)), url_(std::move(url)), fd_(fd) {}

RouteTable::~RouteTable() {
  if (fd_ >= 0) ::close(fd_);
}

bool RouteTable::current() const {
  struct stat st {};
  return ::stat(path_.c_str(), &st) == 0 && st.st_ino == inode_;
}

void RouteTable::append_locked(const std::string& line) {
  // O_APPEND: one write lands whole at the end.
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw table_error(path_, "cannot append to it");
}

void RouteTable::add_subscription(const std::string& pattern) {
  if (pattern.find('\n') != std::string::npos)
    throw std::invalid_argument("an LCM channel pattern cannot hold a line break");
  Locked lock(fd_);
  append_locked("sub " + std::to_string(inbox_port_) + " " + pattern + "\n");
}

void RouteTable::refresh() {
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || st.st_size <= read_to_) return;
  std::string fresh(static_cast<size_t>(st.st_size - read_to_), '\0');
  const ssize_t n = ::pread(fd_, fresh.data(), fresh.size(), read_to_);
  if (n <= 0) return;
  read_to_ += n;
  partial_.append(fresh.data(), static_cast<size_t>(n));
  size_t start = 0;
  for (size_t end; (end = partial_.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = partial_.substr(start, end - start);
    if (line.rfind("inbox ", 0) == 0) {
      std::istringstream in(line.substr(6));
      int port = 0;
      long pid = 0;
      int rank = static_cast<int>(RouteRank::normal);
      if (in >> port >> pid) {
        in >> rank;
        rank_of_[port] = rank;
      }
      continue;
    }
    if (line.rfind("sub ", 0) != 0) continue;
    const size_t space = line.find(' ', 4);
    if (space == std::string::npos) continue;
    subscriptions_.push_back({std::atoi(line.c_str() + 4), line.substr(space + 1)});
    readers_.clear();
  }
  partial_.erase(0, start);
}

const std::vector<int>& RouteTable::readers(const std::string& channel) {
  refresh();
  const auto it = readers_.find(channel);
  if (it != readers_.end()) return it->second;
  std::vector<int> ports;
  for (const auto& s : subscriptions_)
    if (std::find(ports.begin(), ports.end(), s.port) == ports.end() && channel_matches(s.pattern, channel))
      ports.push_back(s.port);
  const auto rank = [this](int port) {
    const auto r = rank_of_.find(port);
    return r == rank_of_.end() ? static_cast<int>(RouteRank::normal) : r->second;
  };
  std::stable_sort(ports.begin(), ports.end(), [&](int a, int b) { return rank(a) < rank(b); });
  return readers_.emplace(channel, std::move(ports)).first->second;
}

}  // namespace hibre::rt
