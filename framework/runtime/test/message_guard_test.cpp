// The guard on the runtime's decode path (rt::decode, the bus's size cap, a
// module's counts), on memq://, with the bytes lcm-gen's decoder would have
// allocated counted: before the guard, one 44-byte request cost 2 GB.
#include <gtest/gtest.h>

#include <hibre/hw_motors_t.hpp>
#include <hibre/image_t.hpp>
#include <hibre/request_t.hpp>

#include "alloc_counter.hpp"
#include "hostile_packets.hpp"
#include "runtime/message_guard.hpp"
#include "runtime/module.hpp"

namespace hibre::rt {
namespace {

using lcmschema::test::AllocationScope;
using lcmschema::test::Bytes;
using lcmschema::test::dos_image;
using lcmschema::test::dos_request;

TEST(MessageGuard, TheDenialOfServicePacketsCostNothing) {
  const Bytes request = dos_request(), image = dos_image();
  ASSERT_EQ(request.size(), 44u);
  guard_of<hibre::request_t>(), guard_of<hibre::image_t>();  // made once per process: not counted
  AllocationScope scope;
  hibre::request_t r{};
  hibre::image_t i{};
  EXPECT_FALSE(decode(request.data(), request.size(), r));
  EXPECT_FALSE(decode(image.data(), image.size(), i));
  EXPECT_LT(scope.bytes(), size_t{1} << 20) << "lcm-gen's decoder was reached";
}

TEST(MessageGuard, AModuleCountsThemAndAllocatesNothingForThem) {
  Bus bus("memq://");
  ModuleSpec spec("guarded", "a module with an image input");
  spec.period(0.01).input<hibre::image_t>("image", "CAM", "camera frames");
  Module module(spec, bus, ModuleOptions{});
  module.run_period(0);  // first decodes (the registry, the guards) happen here or below
  bus.publish("HIBRE/guarded/request", dos_request().data(), 44);
  const Bytes image = dos_image();
  AllocationScope scope;
  for (int k = 0; k < 3; ++k) {
    bus.publish("HIBRE/guarded/request", dos_request().data(), 44);
    bus.publish("CAM", image.data(), image.size());
  }
  module.spin_once(0);
  EXPECT_LT(scope.bytes(), size_t{16} << 20);
  EXPECT_EQ(module.status().undecodable, 7);
  EXPECT_EQ(module.status().requests, 0);
}

TEST(MessageGuard, PerTypeLimits) {
  const auto& request_guard = guard_of<hibre::request_t>();
  EXPECT_EQ(request_guard.max_size(), kMaxRequestSize);
  EXPECT_EQ(guard_of<hibre::hw_motors_t>().max_size(),
            static_cast<size_t>(hibre::hw_motors_t{}.getEncodedSize()));
  EXPECT_EQ(guard_of<hibre::image_t>().max_size(), 28 + kMaxImageFormat + kMaxImagePixels);

  // A request of exactly the limit decodes; one byte more does not.
  hibre::request_t r{};
  r.header.client = "c";
  r.service = "S";
  const size_t head = encode(r).size();
  r.payload.assign(kMaxRequestSize - head, 1);
  r.payload_size = static_cast<int32_t>(r.payload.size());
  Bytes b = encode(r);
  ASSERT_EQ(b.size(), kMaxRequestSize);
  hibre::request_t out{};
  EXPECT_TRUE(decode(b.data(), b.size(), out));
  r.payload.push_back(1);
  ++r.payload_size;
  b = encode(r);
  EXPECT_FALSE(decode(b.data(), b.size(), out));
  EXPECT_NE(request_guard.explain(b.data(), b.size()).find("more than the 65536"), std::string::npos);

  // A full camera frame of the simulator decodes.
  hibre::image_t frame{};
  frame.width = 640;
  frame.height = 480;
  frame.size = 640 * 480;
  frame.data.assign(640 * 480, 3);
  b = encode(frame);
  hibre::image_t decoded{};
  EXPECT_TRUE(decode(b.data(), b.size(), decoded));
  EXPECT_EQ(decoded.data, frame.data);
}

TEST(MessageGuard, TheBusDropsWhatExceedsASubscriptionsCap) {
  Bus bus("memq://");
  std::vector<size_t> seen;
  bus.subscribe("SMALL", [&](const Message& m) { seen.push_back(m.size); }, 0, 100);
  const Bytes bytes(101, 0);
  bus.publish("SMALL", bytes.data(), 100);
  bus.publish("SMALL", bytes.data(), 101);
  bus.handle(0);
  EXPECT_EQ(seen, std::vector<size_t>{100});
  EXPECT_EQ(bus.oversize_dropped(), 1);
}

}  // namespace
}  // namespace hibre::rt
