// The inbox's reassembly of LCM udpm datagrams (udpm_inbox.hpp), on packets
// made here as LCM's udpm publisher makes them (lcm_udpm.c): whole
// messages, fragments in and out of order and from senders that interleave,
// and the damaged datagrams that must be dropped and counted, never trusted.
// The same on real sockets, with LCM's own publisher: bus_routes_udpm_test.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/udpm_inbox.hpp"

namespace hibre::rt {
namespace {

using Bytes = std::vector<uint8_t>;

void put32(Bytes& b, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<uint8_t>(v >> s));
}
void put16(Bytes& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v >> 8));
  b.push_back(static_cast<uint8_t>(v));
}
void put_channel(Bytes& b, const std::string& c) {
  b.insert(b.end(), c.begin(), c.end());
  b.push_back(0);
}

Bytes short_packet(uint32_t seqno, const std::string& channel, const Bytes& payload) {
  Bytes b;
  put32(b, 0x4c433032);
  put32(b, seqno);
  put_channel(b, channel);
  b.insert(b.end(), payload.begin(), payload.end());
  return b;
}

// LCM's fragments of one message: the first carries the channel and fewer
// payload bytes, so that every datagram holds at most `fragment` bytes.
std::vector<Bytes> fragments(uint32_t seqno, const std::string& channel, const Bytes& payload, size_t fragment) {
  const size_t first = fragment - (channel.size() + 1);
  const size_t rest = payload.size() > first ? payload.size() - first : 0;
  const auto count = static_cast<uint16_t>(1 + (rest + fragment - 1) / fragment);
  std::vector<Bytes> out;
  size_t offset = 0;
  for (uint16_t no = 0; no < count; ++no) {
    Bytes b;
    put32(b, 0x4c433033);
    put32(b, seqno);
    put32(b, static_cast<uint32_t>(payload.size()));
    put32(b, static_cast<uint32_t>(offset));
    put16(b, no);
    put16(b, count);
    if (no == 0) put_channel(b, channel);
    const size_t n = std::min(no == 0 ? first : fragment, payload.size() - offset);
    b.insert(b.end(), payload.begin() + static_cast<long>(offset), payload.begin() + static_cast<long>(offset + n));
    offset += n;
    out.push_back(std::move(b));
  }
  return out;
}

Bytes pattern(size_t n) {
  Bytes b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(i * 7 + i / 251);
  return b;
}

struct Received {
  std::string channel;
  Bytes data;
  int64_t utime;
};

struct Rig {
  UdpmReassembler r;
  std::vector<Received> got;
  bool feed(uint64_t sender, const Bytes& p, int64_t utime = 1) {
    return r.feed(sender, p.data(), p.size(), utime, [this](const std::string& c, const uint8_t* d, size_t n, int64_t t) {
      got.push_back({c, Bytes(d, d + n), t});
    });
  }
};

TEST(UdpmReassembler, AShortMessageIsOneDatagram) {
  Rig rig;
  EXPECT_TRUE(rig.feed(1, short_packet(5, "HIBRE/clock/tick", {1, 2, 3}), 42));
  ASSERT_EQ(rig.got.size(), 1u);
  EXPECT_EQ(rig.got[0].channel, "HIBRE/clock/tick");
  EXPECT_EQ(rig.got[0].data, (Bytes{1, 2, 3}));
  EXPECT_EQ(rig.got[0].utime, 42);
  EXPECT_TRUE(rig.feed(1, short_packet(6, "EMPTY", {})));  // an empty payload is a message
  EXPECT_TRUE(rig.got[1].data.empty());
  EXPECT_EQ(rig.r.discarded(), 0);
}

TEST(UdpmReassembler, FragmentsInAnyOrderMakeTheMessage) {
  const Bytes payload = pattern(300000);  // a camera frame's size
  auto parts = fragments(9, "HIBRE_HW/camera", payload, 65487);
  ASSERT_EQ(parts.size(), 5u);
  for (bool reversed : {false, true}) {
    Rig rig;
    if (reversed) std::reverse(parts.begin(), parts.end());
    for (size_t i = 0; i < parts.size(); ++i) EXPECT_EQ(rig.feed(3, parts[i], 10 + static_cast<int64_t>(i)), i + 1 == parts.size());
    ASSERT_EQ(rig.got.size(), 1u);
    EXPECT_EQ(rig.got[0].channel, "HIBRE_HW/camera");
    EXPECT_EQ(rig.got[0].data, payload);
    EXPECT_EQ(rig.got[0].utime, 14);  // the datagram that completed it, as LCM stamps
    EXPECT_EQ(rig.r.pending_bytes(), 0u);
  }
}

TEST(UdpmReassembler, SendersInterleaveEachWithItsOwnMessage) {
  Rig rig;
  const Bytes a = pattern(1000), b = pattern(1500);
  const auto pa = fragments(1, "A", a, 400), pb = fragments(1, "B", b, 400);
  for (size_t i = 0; i < std::max(pa.size(), pb.size()); ++i) {
    if (i < pa.size()) rig.feed(100, pa[i]);
    if (i < pb.size()) rig.feed(200, pb[i]);
  }
  ASSERT_EQ(rig.got.size(), 2u);
  EXPECT_EQ(rig.got[0].channel, "A");
  EXPECT_EQ(rig.got[0].data, a);
  EXPECT_EQ(rig.got[1].channel, "B");
  EXPECT_EQ(rig.got[1].data, b);
}

TEST(UdpmReassembler, AMessageThatLostAFragmentGivesWayToTheNext) {
  Rig rig;
  auto first = fragments(1, "A", pattern(1000), 400);
  first.pop_back();  // lost on the way
  for (const auto& p : first) rig.feed(1, p);
  const auto second = fragments(2, "A", pattern(900), 400);
  for (const auto& p : second) rig.feed(1, p);
  ASSERT_EQ(rig.got.size(), 1u);
  EXPECT_EQ(rig.got[0].data, pattern(900));
  EXPECT_EQ(rig.r.discarded(), 1);
  EXPECT_EQ(rig.r.pending_bytes(), 0u);
}

TEST(UdpmReassembler, DamagedDatagramsAreDroppedAndCounted) {
  Rig rig;
  EXPECT_FALSE(rig.feed(1, Bytes{0x4c, 0x43}));                         // shorter than a header
  EXPECT_FALSE(rig.feed(1, Bytes{'X', 'X', 'X', 'X', 0, 0, 0, 1, 'A', 0}));  // not LCM
  Bytes no_end = short_packet(1, "A", {});
  no_end.pop_back();  // the channel's NUL
  EXPECT_FALSE(rig.feed(1, no_end));
  EXPECT_FALSE(rig.feed(1, short_packet(1, std::string(64, 'c'), {1})));  // beyond LCM's 63
  auto parts = fragments(4, "A", pattern(1000), 400);
  Bytes beyond = parts[1];
  beyond[12] = 0x7f;  // its offset far past the message's end
  EXPECT_FALSE(rig.feed(1, parts[0]));
  EXPECT_FALSE(rig.feed(1, beyond));
  Bytes huge = parts[0];
  huge[8] = 0x20;  // 512 MB: beyond LCM's limit
  EXPECT_FALSE(rig.feed(2, huge));
  Bytes bad_number = parts[0];
  bad_number[17] = 9;  // fragment 9 of 3
  EXPECT_FALSE(rig.feed(3, bad_number));
  EXPECT_TRUE(rig.got.empty());
  EXPECT_EQ(rig.r.discarded(), 7);
  EXPECT_EQ(rig.r.pending_bytes(), 0u);
  // And the next sound message still comes.
  EXPECT_TRUE(rig.feed(1, short_packet(2, "A", {7})));
}

TEST(UdpmReassembler, ADuplicateFragmentDropsTheMessage) {
  Rig rig;
  const auto parts = fragments(1, "A", pattern(1000), 400);
  rig.feed(1, parts[0]);
  EXPECT_FALSE(rig.feed(1, parts[0]));
  for (size_t i = 1; i < parts.size(); ++i) rig.feed(1, parts[i]);
  EXPECT_TRUE(rig.got.empty());  // never a message made of bytes it does not hold
  EXPECT_GE(rig.r.discarded(), 1);
}

}  // namespace
}  // namespace hibre::rt
