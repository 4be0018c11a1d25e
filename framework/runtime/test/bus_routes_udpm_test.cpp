// Buses over routes on real udpm sockets (bus_routes.hpp): a message
// reaches the inboxes subscribed to its channel and no other socket, the
// group itself carries nothing, and a recorder's inbox holds everything in
// the order it was caused. Needs multicast on loopback: ctest runs it in a
// network namespace of its own (process.runtime.routes, tools/netns-run).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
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
