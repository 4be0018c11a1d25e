// The lockstep gate on its own: when the supervisor may act on a tick.
#include "run/lockstep_gate.hpp"

#include <gtest/gtest.h>

namespace hibre::supervisor {
namespace {

using Names = std::vector<std::string>;

TEST(LockstepGate, ATickIsReadyOnceEveryMemberHasAcknowledgedIt) {
  LockstepGate g({"base", "sick"}, 0.5);
  EXPECT_FALSE(g.take_ready(0)) << "no tick yet";
  g.on_tick({1, 5000}, 0.0);
  EXPECT_EQ(g.waiting_for(), (Names{"base", "sick"}));
  EXPECT_FALSE(g.take_ready(0.01));
  g.on_ack(1, "base");
  EXPECT_EQ(g.waiting_for(), Names{"sick"});
  EXPECT_FALSE(g.take_ready(0.02));
  g.on_ack(1, "sick");
  const auto t = g.take_ready(0.03);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->tick, 1);
  EXPECT_EQ(t->utime, 5000);
  EXPECT_FALSE(g.take_ready(0.04)) << "each tick once";
  EXPECT_TRUE(g.take_stragglers().empty());
  EXPECT_EQ(g.acted()->tick, 1);
}

TEST(LockstepGate, AcknowledgementsMayComeBeforeTheTick) {
  LockstepGate g({"base"}, 0.5);
  g.on_ack(3, "base");  // the supervisor got the ack before the tick itself
  g.on_tick({3, 15000}, 1.0);
  EXPECT_TRUE(g.take_ready(1.0));
}

TEST(LockstepGate, AcknowledgementsOfOtherTicksDoNotCount) {
  LockstepGate g({"base"}, 0.5);
  g.on_tick({1, 5000}, 0);
  g.on_ack(1, "base");
  ASSERT_TRUE(g.take_ready(0));
  g.on_tick({2, 10000}, 0.1);
  g.on_ack(1, "base");  // a late duplicate
  EXPECT_FALSE(g.take_ready(0.1));
  g.on_ack(2, "base");
  EXPECT_EQ(g.take_ready(0.1)->tick, 2);
}

TEST(LockstepGate, AMemberThatIsLatePassesOverOnceAndIsWaitedForAgainWhenItAcks) {
  LockstepGate g({"base", "tracker"}, 0.5);
  g.on_tick({1, 5000}, 10.0);
  g.on_ack(1, "base");
  EXPECT_FALSE(g.take_ready(10.49));
  EXPECT_EQ(g.deadline(), 10.5);
  const auto t = g.take_ready(10.5);
  ASSERT_TRUE(t);
  EXPECT_EQ(g.take_stragglers(), Names{"tracker"});
  EXPECT_TRUE(g.take_stragglers().empty()) << "reported once";
  // Not waited for while it does not acknowledge.
  g.on_tick({2, 10000}, 10.6);
  g.on_ack(2, "base");
  EXPECT_EQ(g.take_ready(10.6)->tick, 2);
  // It catches up: waited for again from then on.
  g.on_ack(2, "tracker");
  g.on_tick({3, 15000}, 10.7);
  g.on_ack(3, "base");
  EXPECT_FALSE(g.take_ready(10.7));
  EXPECT_EQ(g.waiting_for(), Names{"tracker"});
  g.on_ack(3, "tracker");
  EXPECT_EQ(g.take_ready(10.7)->tick, 3);
}

TEST(LockstepGate, DeadMembersLeaveAndRestartedOnesJoinWhenTheyAcknowledge) {
  LockstepGate g({"base", "sick"}, 0.5);
  g.on_tick({1, 5000}, 0);
  g.on_ack(1, "base");
  g.leave("sick");
  EXPECT_TRUE(g.take_ready(0.01)) << "a dead member is not waited for";
  EXPECT_TRUE(g.take_stragglers().empty()) << "nor reported as late";
  g.on_ack(1, "sick");  // a stray ack of the dead process: ignored
  g.on_tick({2, 10000}, 0.02);
  g.on_ack(2, "base");
  EXPECT_TRUE(g.take_ready(0.02));
  g.join("sick");  // restarted, not acknowledging yet
  g.on_tick({3, 15000}, 0.03);
  g.on_ack(3, "base");
  EXPECT_TRUE(g.take_ready(0.03)) << "waited for only once it acknowledges";
  g.on_ack(3, "sick");
  g.on_tick({4, 20000}, 0.04);
  g.on_ack(4, "base");
  EXPECT_FALSE(g.take_ready(0.04));
  g.on_ack(4, "sick");
  EXPECT_TRUE(g.take_ready(0.04));
  g.on_ack(4, "servo");  // not a member
  EXPECT_EQ(g.waiting_for(), Names{});
}

TEST(LockstepGate, AResentTickAfterActingAsksForAnotherAcknowledgement) {
  LockstepGate g({}, 0.5);
  g.on_tick({1, 5000}, 0);
  g.on_tick({1, 5000}, 0.01);
  EXPECT_FALSE(g.take_reack()) << "not acted on yet: nothing to acknowledge again";
  ASSERT_TRUE(g.take_ready(0.01)) << "no members: ready at once";
  g.on_tick({1, 5000}, 0.03);
  EXPECT_TRUE(g.take_reack());
  EXPECT_FALSE(g.take_reack());
  g.on_tick({0, 0}, 0.04);  // stale
  EXPECT_EQ(g.latest()->tick, 1);
  EXPECT_FALSE(g.take_reack());
  EXPECT_FALSE(g.deadline()) << "nothing to act on";
}

TEST(LockstepGate, BadWaitIsRefused) {
  EXPECT_THROW(LockstepGate({"a"}, 0), std::invalid_argument);
  EXPECT_THROW(LockstepGate({"a"}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::supervisor
