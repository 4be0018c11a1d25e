// Liveness on its own: time is an input, nothing waits.
#include "run/liveness.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hibre::supervisor {
namespace {

TEST(Liveness, ASilentModuleIsDeadOnceItsSilenceExceedsTheLimit) {
  Liveness l(0.5, 10);
  l.expect("base", 0.0);
  EXPECT_TRUE(l.heard("base", 1.0)) << "the first sign makes it ready";
  EXPECT_FALSE(l.heard("base", 1.2)) << "only the first";
  EXPECT_TRUE(l.check(1.7).empty()) << "0.5 s of silence is not more than 0.5 s";
  EXPECT_EQ(l.next_deadline(), 1.7);
  const auto dead = l.check(1.7001);
  ASSERT_EQ(dead.size(), 1u);
  EXPECT_EQ(dead[0].module, "base");
  EXPECT_FALSE(dead[0].never_heard);
  EXPECT_NEAR(dead[0].silent_s, 0.5001, 1e-9);
  EXPECT_TRUE(l.check(5).empty()) << "reported once";
  EXPECT_FALSE(l.watched("base"));
  EXPECT_FALSE(l.heard("base", 5.1)) << "a dead module's messages are ignored";
  EXPECT_FALSE(l.ready("base"));
}

TEST(Liveness, RegularSignsKeepAModuleAlive) {
  Liveness l(0.5, 10);
  l.expect("sick", 0);
  for (double t = 0.1; t < 30; t += 0.2) {  // a status every 0.2 s, as modules publish it
    l.heard("sick", t);
    EXPECT_TRUE(l.check(t + 0.1).empty()) << t;
  }
  EXPECT_TRUE(l.ready("sick"));
}

TEST(Liveness, AModuleThatNeverSpeaksFailsAfterTheStartupTime) {
  Liveness l(0.5, 15);
  l.expect("sim", 2.0);
  l.expect("base", 2.0);
  l.heard("base", 3.0);
  EXPECT_FALSE(l.all_ready());
  EXPECT_EQ(l.not_ready(), std::vector<std::string>{"sim"});
  l.heard("base", 16.9);
  EXPECT_TRUE(l.check(17.0).empty()) << "15 s to come up";
  const auto dead = l.check(17.01);
  ASSERT_EQ(dead.size(), 1u);
  EXPECT_EQ(dead[0].module, "sim");
  EXPECT_TRUE(dead[0].never_heard);
  EXPECT_TRUE(l.all_ready()) << "of those still watched";
}

TEST(Liveness, ARestartedModuleIsWatchedAfresh) {
  Liveness l(0.5, 3);
  l.expect("sick", 0);
  l.heard("sick", 0.5);
  l.forget("sick");  // its process ended
  EXPECT_TRUE(l.check(100).empty()) << "a forgotten module is not timed out";
  l.expect("sick", 100);  // restarted
  EXPECT_FALSE(l.ready("sick"));
  EXPECT_EQ(l.next_deadline(), 103);
  EXPECT_TRUE(l.heard("sick", 101)) << "ready again: the supervisor resends its request";
  EXPECT_TRUE(l.check(101.4).empty());
  EXPECT_EQ(l.check(101.6).size(), 1u);
}

TEST(Liveness, OutOfOrderSignsNeverMoveTheLastSignBack) {
  Liveness l(0.5, 3);
  l.expect("a", 0);
  l.heard("a", 2.0);
  l.heard("a", 1.0);
  EXPECT_TRUE(l.check(2.4).empty());
}

TEST(Liveness, BadLimitsAreRefused) {
  EXPECT_THROW(Liveness(0, 1), std::invalid_argument);
  EXPECT_THROW(Liveness(0.5, -1), std::invalid_argument);
  EXPECT_THROW(Liveness(NAN, 1), std::invalid_argument);
  EXPECT_THROW(Liveness(0.5, INFINITY), std::invalid_argument);
  EXPECT_EQ(Liveness().dead_after_s(), 0.5);
}

// The supervisor stopped for 5 s (SIGSTOP): its modules were not silent,
// it was deaf. Only the supervisor's own turns tell the two apart.
void turn_every_5ms(Liveness& l, double from, double to) {
  for (double t = from; t <= to; t += 0.005) l.turn(t);
}

TEST(Liveness, AGapInTheSupervisorsLoopIsNoOnesSilence) {
  Liveness l(0.5, 10);
  l.expect("servo", 0.0);
  turn_every_5ms(l, 0.0, 1.0);
  l.heard("servo", 1.0);
  EXPECT_TRUE(l.turn(6.0)) << "5 s without a turn is a gap";
  EXPECT_TRUE(l.check(6.0).empty()) << "servo was heard 0.05 s of listening ago";
  l.heard("servo", 6.001);  // its poster, read again after the gap
  turn_every_5ms(l, 6.005, 6.4);
  EXPECT_TRUE(l.check(6.4).empty());
}

TEST(Liveness, ASilenceBeforeTheGapStillCounts) {
  Liveness l(0.5, 10);
  l.expect("servo", 0.0);
  l.heard("servo", 0.0);
  turn_every_5ms(l, 0.0, 0.4);  // hung since 0.0: 0.4 s of silence heard
  EXPECT_TRUE(l.turn(5.4));     // then 5 s of deafness
  EXPECT_TRUE(l.check(5.4).empty()) << "0.45 s of silence heard so far";
  turn_every_5ms(l, 5.405, 5.5);
  const auto dead = l.check(5.5);
  ASSERT_EQ(dead.size(), 1u) << "0.55 s of silence heard: dead, however long the gap";
  EXPECT_NEAR(dead[0].silent_s, 0.55, 0.01);
}

TEST(Liveness, ASlowLoopDoesNotHideAHungModule) {
  // Turns of 60 ms: only the 10 ms beyond kMaxLoopGapS of each are not counted.
  Liveness l(0.5, 10);
  l.expect("base", 0.0);
  l.heard("base", 0.0);
  double t = 0;
  bool dead = false;
  while (t < 2.0 && !dead) {
    t += 0.06;
    l.turn(t);
    dead = !l.check(t).empty();
  }
  EXPECT_TRUE(dead);
  EXPECT_LT(t, 0.7);
}

}  // namespace
}  // namespace hibre::supervisor
