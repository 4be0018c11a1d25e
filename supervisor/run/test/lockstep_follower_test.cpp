// The supervisor's part in the lockstep, on its own.
#include "run/lockstep_follower.hpp"

#include <gtest/gtest.h>

namespace hibre::supervisor {
namespace {

using Names = std::vector<std::string>;

TEST(LockstepFollower, EachNewTickIsTakenOnceAndResendsAskForAnotherAck) {
  LockstepFollower f({"base"}, 0.5);
  EXPECT_FALSE(f.take_new()) << "no tick yet";
  EXPECT_TRUE(f.on_tick({1, 5000}, 0.0));
  EXPECT_FALSE(f.on_tick({1, 5000}, 0.01)) << "a resend";
  EXPECT_FALSE(f.take_reack()) << "not taken yet: nothing to acknowledge again";
  const auto t = f.take_new();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->tick, 1);
  EXPECT_EQ(t->utime, 5000);
  EXPECT_FALSE(f.take_new()) << "once";
  EXPECT_FALSE(f.on_tick({1, 5000}, 0.03));
  EXPECT_TRUE(f.take_reack());
  EXPECT_FALSE(f.take_reack());
  EXPECT_TRUE(f.on_tick({2, 10000}, 0.04));
  EXPECT_FALSE(f.on_tick({1, 5000}, 0.05)) << "stale";
  EXPECT_FALSE(f.take_reack()) << "a stale tick asks for nothing";
  EXPECT_EQ(f.take_new()->tick, 2);
  EXPECT_EQ(f.latest()->tick, 2);
}

TEST(LockstepFollower, ANewTickClearsAPendingReack) {
  LockstepFollower f({}, 0.5);
  f.on_tick({1, 5000}, 0);
  f.take_new();
  f.on_tick({1, 5000}, 0.02);
  f.on_tick({2, 10000}, 0.03);
  EXPECT_FALSE(f.take_reack()) << "tick 1 is over";
}

TEST(LockstepFollower, WaitingForTracksTheNewestTicksAcknowledgements) {
  LockstepFollower f({"base", "sick"}, 0.5);
  f.on_ack(1, "sick");  // may come before the supervisor sees the tick
  f.on_tick({1, 5000}, 0);
  EXPECT_EQ(f.waiting_for(), Names{"base"});
  f.on_ack(1, "base");
  EXPECT_EQ(f.waiting_for(), Names{});
  f.on_tick({2, 10000}, 0.1);
  f.on_ack(1, "base");  // a late duplicate does not count for tick 2
  EXPECT_EQ(f.waiting_for(), (Names{"base", "sick"}));
  f.on_ack(2, "servo");  // not a member
  EXPECT_EQ(f.waiting_for(), (Names{"base", "sick"}));
}

TEST(LockstepFollower, OnlyTheMembersATickNamesAreWaitedFor) {
  LockstepFollower f({"base", "servo", "sick"}, 0.5);
  f.on_tick({1, 10000, std::set<std::string>{"base", "sick"}}, 0);
  EXPECT_EQ(f.waiting_for(), (Names{"base", "sick"}));
  f.on_ack(1, "base");
  f.on_ack(1, "sick");
  EXPECT_EQ(f.waiting_for(), Names{});
  EXPECT_TRUE(f.take_late(1.0).empty()) << "servo is not due: not late";
  f.on_tick({2, 20000, std::set<std::string>{}}, 1.0);
  EXPECT_EQ(f.waiting_for(), Names{}) << "nobody due";
  f.on_tick({3, 30000, std::set<std::string>{"servo"}}, 2.0);
  EXPECT_EQ(f.take_late(2.6), Names{"servo"});
}

TEST(LockstepFollower, AMemberThatHoldsTheClockUpIsReportedOnce) {
  LockstepFollower f({"base", "tracker"}, 0.5);
  f.on_tick({1, 5000}, 10.0);
  f.on_ack(1, "base");
  EXPECT_TRUE(f.take_late(10.49).empty());
  EXPECT_EQ(f.take_late(10.5), Names{"tracker"});
  EXPECT_TRUE(f.take_late(11.0).empty()) << "once";
  f.on_tick({2, 10000}, 11.0);  // the sim gave up on it (its own timeout)
  f.on_ack(2, "base");
  EXPECT_TRUE(f.take_late(12.0).empty()) << "still not acknowledging: not reported again";
  f.on_ack(2, "tracker");  // it is back
  f.on_tick({3, 15000}, 12.0);
  f.on_ack(3, "base");
  EXPECT_EQ(f.take_late(12.6), Names{"tracker"}) << "late again after acknowledging";
}

TEST(LockstepFollower, DeadMembersAreNotExpectedUntilTheyJoinAgain) {
  LockstepFollower f({"base", "sick"}, 0.5);
  f.on_tick({1, 5000}, 0);
  f.on_ack(1, "base");
  f.leave("sick");
  EXPECT_EQ(f.waiting_for(), Names{});
  EXPECT_TRUE(f.take_late(5).empty());
  f.on_ack(1, "sick");  // a stray ack of the dead process: ignored
  f.join("sick");
  EXPECT_EQ(f.waiting_for(), Names{"sick"});
  f.on_ack(1, "sick");
  EXPECT_EQ(f.waiting_for(), Names{});
}

TEST(LockstepFollower, BadWaitIsRefused) {
  EXPECT_THROW(LockstepFollower({"a"}, 0), std::invalid_argument);
  EXPECT_THROW(LockstepFollower({"a"}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::supervisor
