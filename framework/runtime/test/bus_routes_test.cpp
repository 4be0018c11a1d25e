// Routes (bus_routes.hpp): the table a run's owner makes, the inboxes its
// members claim, which inboxes read a channel, and that a table whose owner
// is gone, or a URL that is not udpm, routes nothing. The Bus over routes,
// across processes, is tested by process.runtime.routes (netns).
#include "runtime/bus_routes.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "runtime/bus.hpp"
#include "routes_dir.hpp"

namespace hibre::rt {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUrl = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608";

using BusRoutes = RoutesDirTest;

TEST_F(BusRoutes, UdpmUrlsTakenApart) {
  const auto u = parse_udpm(kUrl);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->group, "239.255.76.67");
  EXPECT_EQ(u->port, 7667);
  EXPECT_EQ(u->with_port(7800), "udpm://239.255.76.67:7800?ttl=0&recv_buf_size=8388608");
  EXPECT_EQ(parse_udpm("udpm://239.255.76.67")->port, 7667);  // LCM's default
  EXPECT_FALSE(parse_udpm("memq://"));
  EXPECT_FALSE(parse_udpm("file:///tmp/x.lcmlog?mode=w"));
  EXPECT_FALSE(parse_udpm("udpm://239.255.76.67:70000"));
  EXPECT_FALSE(route_table_path("memq://"));
  EXPECT_NE(*route_table_path(kUrl), *route_table_path("udpm://239.255.76.67:7670"));
}

TEST_F(BusRoutes, ChannelsMatchedWholeAsLcmDoes) {
  EXPECT_TRUE(channel_matches("HIBRE/clock/tick", "HIBRE/clock/tick"));
  EXPECT_TRUE(channel_matches(".*", "HIBRE_HW/camera"));
  EXPECT_TRUE(channel_matches("HIBRE/[^/]*/status", "HIBRE/base/status"));
  EXPECT_FALSE(channel_matches("HIBRE/[^/]*/status", "HIBRE/base/odometry"));
  EXPECT_FALSE(channel_matches("HIBRE/clock", "HIBRE/clock/tick"));  // whole, not a prefix
  EXPECT_TRUE(channel_matches("HIBRE/(unclosed", "anything"));       // unreadable: sent, LCM filters
}

TEST_F(BusRoutes, NoTableNoRoutes) {
  EXPECT_EQ(RouteTable::join(kUrl), nullptr);
  EXPECT_EQ(RouteTable::join("memq://"), nullptr);
  Bus bus("memq://");
  EXPECT_FALSE(bus.routed());
  EXPECT_EQ(bus.receiving_url(), "memq://");
}

TEST_F(BusRoutes, MembersClaimInboxesAndReadWhatOthersSubscribed) {
  auto owner = std::make_unique<RouteTableOwner>(kUrl);
  EXPECT_TRUE(fs::exists(owner->path()));
  auto a = RouteTable::join(kUrl);
  auto b = RouteTable::join(kUrl);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->inbox_port(), 7767);
  EXPECT_EQ(b->inbox_port(), 7768);
  EXPECT_EQ(b->inbox_url(), "udpm://239.255.76.67:7768?ttl=0&recv_buf_size=8388608");
  EXPECT_TRUE(a->readers("HIBRE/clock/tick").empty());
  a->add_subscription("HIBRE/clock/tick");
  b->add_subscription("HIBRE/clock/tick");
  b->add_subscription(".*");  // a recorder: once per inbox all the same
  EXPECT_EQ(a->readers("HIBRE/clock/tick"), (std::vector<int>{7767, 7768}));
  EXPECT_EQ(a->readers("HIBRE_HW/camera"), (std::vector<int>{7768}));
  // Seen by a member that joins later, and by one that had read before.
  auto c = RouteTable::join(kUrl);
  EXPECT_EQ(c->inbox_port(), 7769);
  EXPECT_EQ(c->readers("HIBRE/clock/tick"), (std::vector<int>{7767, 7768}));
  c->add_subscription("HIBRE_HW/camera");
  EXPECT_EQ(a->readers("HIBRE_HW/camera"), (std::vector<int>{7768, 7769}));
  EXPECT_THROW(a->add_subscription("two\nlines"), std::invalid_argument);
  owner.reset();  // the run is over: its table goes
  EXPECT_EQ(RouteTable::join(kUrl), nullptr);
}

TEST_F(BusRoutes, ReadersServedByRankRecordersFirstTheSequencerLast) {
  RouteTableOwner owner(kUrl);
  auto sequencer = RouteTable::join(kUrl, RouteRank::last);
  auto module = RouteTable::join(kUrl);
  auto recorder = RouteTable::join(kUrl, RouteRank::first);
  sequencer->add_subscription("HIBRE/clock/tick");
  module->add_subscription("HIBRE/clock/tick");
  recorder->add_subscription(".*");
  EXPECT_EQ(module->readers("HIBRE/clock/tick"),
            (std::vector<int>{recorder->inbox_port(), module->inbox_port(), sequencer->inbox_port()}));
  EXPECT_TRUE(module->current());
}

TEST_F(BusRoutes, ATableWhoseOwnerDiedIsIgnoredAndReplaced) {
  const pid_t child = ::fork();
  if (child == 0) {
    RouteTableOwner owner(kUrl);
    ::_exit(0);  // its destructor never runs: the table stays behind
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  const auto path = *route_table_path(kUrl);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(RouteTable::join(kUrl), nullptr);  // stale
  RouteTableOwner owner(kUrl);                 // the next run's
  auto a = RouteTable::join(kUrl);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->inbox_port(), 7767);
}

}  // namespace
}  // namespace hibre::rt
