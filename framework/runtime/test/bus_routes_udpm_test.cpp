// Buses over routes on real udpm sockets (bus_routes.hpp): a message
// reaches the inboxes subscribed to its channel and no other socket, the
// group itself carries nothing, and a recorder's inbox holds everything in
// the order it was caused. Needs multicast on loopback: ctest runs it in a
// network namespace of its own (process.runtime.routes, tools/netns-run).
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/bus.hpp"
#include "routes_dir.hpp"

namespace hibre::rt {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7667?ttl=0";
// LCM's udpm sends this on a group each time a socket of it joins.
constexpr const char* kSelfTest = "LCM_SELF_TEST";

// Every channel an LCM instance of its own receives on `url`, not hibre's
// Bus: what any socket joined there gets.
struct RawListener {
  explicit RawListener(const std::string& url) : lcm(url) {
    lcm.subscribeFunction(".*", &RawListener::on, this);
  }
  static void on(const lcm::ReceiveBuffer*, const std::string& channel, RawListener* self) {
    if (channel != kSelfTest) self->channels.push_back(channel);
  }
  lcm::LCM lcm;
  std::vector<std::string> channels;
};

// Handles every bus until `done` or 2 s.
template <class Done>
void pump(std::vector<Bus*> buses, std::vector<RawListener*> raws, Done done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!done() && std::chrono::steady_clock::now() < until) {
    for (auto* b : buses) b->handle(1);
    for (auto* r : raws) r->lcm.handleTimeout(1);
  }
  // A little longer: anything that should not come has its chance to.
  for (int i = 0; i < 20; ++i) {
    for (auto* b : buses) b->handle(1);
    for (auto* r : raws) r->lcm.handleTimeout(1);
  }
}

using BusRoutesUdpm = RoutesDirTest;

TEST_F(BusRoutesUdpm, EachMessageReachesItsReadersOnly) {
  RouteTableOwner owner(kUrl);
  Bus recorder(kUrl), a(kUrl), b(kUrl), c(kUrl);
  ASSERT_TRUE(recorder.routed() && a.routed() && b.routed() && c.routed());
  EXPECT_NE(b.receiving_url(), c.receiving_url());
  std::vector<std::string> recorded, at_b, at_c;
  recorder.subscribe(".*", [&](const Message& m) {
    if (m.channel != kSelfTest) recorded.push_back(m.channel);
  });
  b.subscribe("X", [&](const Message& m) {
    at_b.push_back(m.channel);
    const uint8_t z = 3;
    b.publish("Z", &z, 1);  // caused by X: after it in the recorder's inbox
  });
  c.subscribe("Y", [&](const Message& m) { at_c.push_back(m.channel); });
  // What every socket joined on c's inbox, and on the group itself, gets.
  RawListener c_inbox(c.receiving_url()), group(kUrl);
  const uint8_t byte = 1;
  a.publish("X", &byte, 1);
  a.publish("Y", &byte, 1);
  a.publish("W", &byte, 1);  // nobody's but the recorder's
  pump({&recorder, &a, &b, &c}, {&c_inbox, &group}, [&] { return recorded.size() >= 4; });
  EXPECT_EQ(at_b, std::vector<std::string>{"X"});
  EXPECT_EQ(at_c, std::vector<std::string>{"Y"});
  EXPECT_EQ(c_inbox.channels, std::vector<std::string>{"Y"});  // X, W, Z never reached c's socket
  EXPECT_TRUE(group.channels.empty());                         // nothing travels on the group
  ASSERT_EQ(recorded.size(), 4u);
  EXPECT_EQ(recorded[0], "X");
  const auto z = std::find(recorded.begin(), recorded.end(), "Z");
  ASSERT_NE(z, recorded.end());
  EXPECT_GT(z - recorded.begin(), 0);  // after the X that caused it
}

TEST_F(BusRoutesUdpm, ABusMadeBeforeTheRunJoinsItAndOutsidersStillReachTheRun) {
  Bus early(kUrl);  // `hibre watch` started before `hibre run`
  EXPECT_FALSE(early.routed());
  std::vector<std::string> at_early;
  early.subscribe("X", [&](const Message& m) { at_early.push_back(m.channel); });
  RouteTableOwner owner(kUrl);
  Bus a(kUrl);
  ASSERT_TRUE(a.routed());
  std::vector<std::string> at_a;
  a.subscribe("FROM_OUTSIDE", [&](const Message& m) { at_a.push_back(m.channel); });
  pump({&early}, {}, [&] { return early.routed(); });  // within a quarter of a second
  ASSERT_TRUE(early.routed());
  const uint8_t byte = 1;
  a.publish("X", &byte, 1);
  // A tool outside the run (lcm-logplayer, a raw packet) publishes on the group.
  lcm::LCM outsider(kUrl);
  outsider.publish("FROM_OUTSIDE", &byte, 1);
  pump({&early, &a}, {}, [&] { return !at_early.empty() && !at_a.empty(); });
  EXPECT_EQ(at_early, std::vector<std::string>{"X"});
  EXPECT_EQ(at_a, std::vector<std::string>{"FROM_OUTSIDE"});
}

// The bus reads its inbox itself (udpm_inbox.hpp): what LCM's own publisher
// sends there, fragmented or not, arrives whole and in order, and a datagram
// that is not LCM's is dropped without harm to what follows.
TEST_F(BusRoutesUdpm, TheInboxReadsWhatLcmSendsWholeAndInOrder) {
  // The URL hibre runs on asks for an 8 MB receive buffer: a message
  // bigger than the socket's buffer cannot be received (no thread empties
  // it while the sender sends), and the system caps the buffer at rmem_max.
  const std::string url = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608";
  long rmem_max = 0;
  if (FILE* f = std::fopen("/proc/sys/net/core/rmem_max", "r")) {
    if (std::fscanf(f, "%ld", &rmem_max) != 1) rmem_max = 0;
    std::fclose(f);
  }
  if (rmem_max < 1000000 && ::geteuid() != 0)
    GTEST_SKIP() << "net.core.rmem_max is " << rmem_max << ": a 300 kB message cannot fit a socket";
  RouteTableOwner owner(url);
  Bus bus(url);
  ASSERT_TRUE(bus.routed());
  std::vector<std::vector<uint8_t>> got;
  std::vector<int64_t> stamps;
  bus.subscribe("DATA", [&](const Message& m) {
    got.emplace_back(m.data, m.data + m.size);
    stamps.push_back(m.recv_utime);
  });
  std::vector<std::vector<uint8_t>> sent;
  for (size_t size : {size_t{1}, size_t{65000}, size_t{300000}, size_t{3}}) {
    std::vector<uint8_t> b(size);
    for (size_t i = 0; i < size; ++i) b[i] = static_cast<uint8_t>(i * 13 + size);
    sent.push_back(std::move(b));
  }
  lcm::LCM sender(bus.receiving_url());  // LCM's publisher, straight to the inbox
  const int64_t before = wall_utime();
  // Read as they come, as a module's loop does (the socket's buffer is the
  // queue: the URL's recv_buf_size, within the system's rmem_max).
  const auto send = [&](size_t i) {
    sender.publish("DATA", sent[i].data(), static_cast<unsigned>(sent[i].size()));
    pump({&bus}, {}, [&] { return got.size() > i; });
  };
  send(0);
  send(1);
  // Not LCM's: someone else's datagram on the inbox's group and port.
  const auto inbox = parse_udpm(bus.receiving_url());
  ASSERT_TRUE(inbox);
  const int raw = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(raw, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(inbox->port));
  ASSERT_EQ(::inet_aton(inbox->group.c_str(), &to.sin_addr), 1);
  const std::string junk = "not an LCM packet";
  EXPECT_EQ(::sendto(raw, junk.data(), junk.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to),
            static_cast<ssize_t>(junk.size()));
  ::close(raw);
  send(2);
  send(3);
  ASSERT_EQ(got.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i) EXPECT_EQ(got[i], sent[i]) << "message " << i;
  for (const int64_t t : stamps) EXPECT_GE(t, before - 1000000);  // the kernel's receive time (wall clock)
}

// A bus sends a message of one datagram to all its readers in one system
// call (UdpmSender) and a bigger one through LCM's publisher, fragmented:
// a reader gets both in the order they were published, and LCM itself (a
// raw listener on the inbox) reads the datagrams hibre made.
TEST_F(BusRoutesUdpm, SmallAndFragmentedMessagesKeepTheirOrder) {
  const std::string url = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608";
  RouteTableOwner owner(url);
  Bus a(url), b(url);
  std::vector<size_t> sizes;
  b.subscribe("M", [&](const Message& m) { sizes.push_back(m.size); });
  RawListener raw(b.receiving_url());
  std::vector<uint8_t> big(100000, 7), small(10, 3);
  a.publish("M", small.data(), small.size());
  a.publish("M", big.data(), big.size());
  a.publish("M", small.data(), small.size());
  pump({&a, &b}, {&raw}, [&] { return sizes.size() >= 3 && raw.channels.size() >= 3; });
  EXPECT_EQ(sizes, (std::vector<size_t>{10, 100000, 10}));
  EXPECT_EQ(raw.channels, (std::vector<std::string>{"M", "M", "M"}));
}

// As LCM dispatches: a subscription made by a handler reads from the next
// message on, after the ones made before it.
TEST_F(BusRoutesUdpm, AHandlerThatSubscribesReadsFromTheNextMessage) {
  RouteTableOwner owner(kUrl);
  Bus a(kUrl), b(kUrl);
  std::vector<std::string> calls;
  bool subscribed = false;
  b.subscribe("M", [&](const Message&) {
    calls.push_back("first");
    if (subscribed) return;
    subscribed = true;
    b.subscribe("M.*", [&](const Message&) { calls.push_back("second"); });
  });
  const uint8_t byte = 1;
  a.publish("M", &byte, 1);
  pump({&a, &b}, {}, [&] { return calls.size() >= 1; });
  a.publish("M", &byte, 1);
  pump({&a, &b}, {}, [&] { return calls.size() >= 3; });
  EXPECT_EQ(calls, (std::vector<std::string>{"first", "first", "second"}));
}

TEST_F(BusRoutesUdpm, WithoutATableTheGroupAsLcmHasIt) {
  Bus a(kUrl), b(kUrl);
  EXPECT_FALSE(a.routed());
  EXPECT_EQ(a.receiving_url(), kUrl);
  std::vector<std::string> at_b;
  b.subscribe("X", [&](const Message& m) { at_b.push_back(m.channel); });
  RawListener group(kUrl);
  const uint8_t byte = 1;
  a.publish("X", &byte, 1);
  pump({&a, &b}, {&group}, [&] { return !at_b.empty() && !group.channels.empty(); });
  EXPECT_EQ(at_b, std::vector<std::string>{"X"});
  EXPECT_EQ(group.channels, std::vector<std::string>{"X"});
}

}  // namespace
}  // namespace hibre::rt
