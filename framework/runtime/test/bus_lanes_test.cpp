// Lanes (bus_lanes.hpp): which URL each channel travels on, which lanes a
// pattern joins, and that memq:// and foreign URLs have none; then a Bus with
// lanes on memq:// (no lane: everything on the one URL, as before).
#include "runtime/bus_lanes.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "runtime/bus.hpp"

namespace hibre::rt {
namespace {

TEST(BusLanes, TheNextPortOfTheSameGroupWithTheSameOptions) {
  const auto lanes = lanes_of("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608");
  ASSERT_EQ(lanes.size(), 1u);
  EXPECT_EQ(lanes[0].url, "udpm://239.255.76.67:7668?ttl=0&recv_buf_size=8388608");
  EXPECT_EQ(lanes_of("udpm://239.255.76.67")[0].url, "udpm://239.255.76.67:7668");
  EXPECT_TRUE(lanes_of("memq://").empty());
  EXPECT_TRUE(lanes_of("file:///tmp/x.lcmlog?mode=w").empty());
  EXPECT_TRUE(lanes_of("udpm://239.255.76.67:65535").empty());  // no port after it
}

TEST(BusLanes, AcksAndTheMotorCommandAreOnTheLaneTicksAndFramesAreNot) {
  const auto lanes = lanes_of("udpm://239.255.76.67:7667");
  EXPECT_EQ(lane_of_channel(lanes, "HIBRE/clock/ack"), 0u);
  EXPECT_EQ(lane_of_channel(lanes, "HIBRE_HW/motors"), 0u);
  EXPECT_EQ(lane_of_channel(lanes, "HIBRE/clock/tick"), std::nullopt);
  EXPECT_EQ(lane_of_channel(lanes, "HIBRE_HW/camera"), std::nullopt);
  EXPECT_EQ(lanes_of_pattern(lanes, ".*"), std::vector<size_t>{0});
  EXPECT_EQ(lanes_of_pattern(lanes, "HIBRE/clock/.*"), std::vector<size_t>{0});
  EXPECT_TRUE(lanes_of_pattern(lanes, "HIBRE/[^/]*/status").empty());
  EXPECT_TRUE(lanes_of_pattern(lanes, "HIBRE/clock").empty());  // matched whole, as LCM does
  EXPECT_EQ(lanes_of_pattern(lanes, "HIBRE/(unclosed"), std::vector<size_t>{0});  // unsure: join
}

TEST(BusLanes, OnlyWhenAskedAndNeverOnMemq) {
  ::unsetenv("HIBRE_LCM_LANES");
  EXPECT_FALSE(lanes_enabled());
  ::setenv("HIBRE_LCM_LANES", "0", 1);
  EXPECT_FALSE(lanes_enabled());
  ::setenv("HIBRE_LCM_LANES", "1", 1);
  EXPECT_TRUE(lanes_enabled());
  Bus bus("memq://");
  int acks = 0;
  bus.subscribe("HIBRE/clock/ack", [&](const Message&) { ++acks; });
  const uint8_t byte = 1;
  bus.publish("HIBRE/clock/ack", &byte, 1);
  bus.handle(0);
  EXPECT_EQ(acks, 1);
  EXPECT_EQ(bus.receiving_urls(), std::vector<std::string>{"memq://"});
  ::unsetenv("HIBRE_LCM_LANES");
}

}  // namespace
}  // namespace hibre::rt
