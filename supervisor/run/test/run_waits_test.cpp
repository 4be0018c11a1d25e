// RunWaits with made-up replies, process states and times: how long the I/O
// loop waits, and what it says when a wait ends badly.
#include "run/run_waits.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace hibre::supervisor {
namespace {

using Answer = RunWaits::Answer;

TEST(RunWaits, ATickIsAcknowledgedOnceItsRequestsAreDeliveredOrASecondHasPassed) {
  RunWaits w;
  w.deliveries_sent(10.0);
  EXPECT_TRUE(w.await_delivery(false, 10.0));
  EXPECT_TRUE(w.await_delivery(false, 10.99));
  EXPECT_FALSE(w.await_delivery(true, 10.01));   // delivered: acknowledge now
  EXPECT_FALSE(w.await_delivery(false, 11.0));   // lost: acknowledge anyway
  w.deliveries_sent(20.0);                       // the next tick's wait starts afresh
  EXPECT_TRUE(w.await_delivery(false, 20.5));
}

TEST(RunWaits, NothingIsAwaitedBeforeAnyStopRequestIsSent) {
  RunWaits w;
  const RunWaits::Answers none = [](int64_t) { return Answer{}; };
  EXPECT_FALSE(w.await_stop_replies(none, 0.0));
  EXPECT_TRUE(w.stop_report(none).empty());
}

TEST(RunWaits, StopRequestsAreAwaitedUntilEachHasAFinalReply) {
  RunWaits w;
  w.stop_sent(7, "base.Stop");
  w.stop_sent(8, "base.Disable");
  w.stop_requests_sent(100.0);
  std::map<int64_t, Answer> replies;
  const RunWaits::Answers answers = [&](int64_t id) { return replies[id]; };
  EXPECT_TRUE(w.await_stop_replies(answers, 100.1));
  replies[7] = {true, true, ""};
  EXPECT_TRUE(w.await_stop_replies(answers, 100.2));  // Disable still pending
  replies[8] = {true, false, "ERROR disabled the base is off"};
  EXPECT_FALSE(w.await_stop_replies(answers, 100.3));
  EXPECT_EQ(w.stop_report(answers), std::vector<std::string>{"base.Disable: ERROR disabled the base is off"});
}

TEST(RunWaits, AStopRequestWithoutAReplyIsGivenUpOnAndReported) {
  RunWaits w;
  w.stop_sent(3, "base.Stop");
  w.stop_requests_sent(5.0);
  const RunWaits::Answers accepted_only = [](int64_t) { return Answer{}; };
  EXPECT_TRUE(w.await_stop_replies(accepted_only, 6.49));
  EXPECT_FALSE(w.await_stop_replies(accepted_only, 6.5));
  EXPECT_EQ(w.stop_report(accepted_only), std::vector<std::string>{"no final reply to the stop request base.Stop"});
}

TEST(RunWaits, TheSimsStageLastsWhileItStopsUpToItsBound) {
  const auto stages = RunState::shutdown_order({"base", "sim"}, "sim");
  ASSERT_EQ(stages.size(), 2u);
  RunWaits w;
  w.stage_begins(stages[0], 1.0);
  std::set<std::string> stopping = {"sim"};
  const auto is_stopping = [&](const std::string& n) { return stopping.count(n) != 0; };
  EXPECT_TRUE(w.await_stage(is_stopping, true, 2.0));
  EXPECT_FALSE(w.await_stage(is_stopping, true, 1.0 + *stages[0].wait_s));  // its bound
  stopping.clear();
  EXPECT_FALSE(w.await_stage(is_stopping, true, 2.0));  // ended: the other modules still run
}

TEST(RunWaits, TheLastStageLastsUntilNoProcessIsActive) {
  const auto stages = RunState::shutdown_order({"base", "sim"}, "sim");
  RunWaits w;
  w.stage_begins(stages[1], 1.0);
  const auto never = [](const std::string&) { return false; };
  EXPECT_TRUE(w.await_stage(never, true, 1e6));  // no bound: SIGKILL after the grace time ends it
  EXPECT_FALSE(w.await_stage(never, false, 1.5));
}

TEST(RunWaits, TheLastPostersAreRecordedForATenthOfASecond) {
  RunWaits w;
  w.processes_ended(3.0);
  EXPECT_TRUE(w.await_last_posters(3.05));
  EXPECT_FALSE(w.await_last_posters(3.1));
}

TEST(RunWaits, EachSignalCountsOnce) {
  RunWaits w;
  EXPECT_FALSE(w.new_signal(0));
  EXPECT_TRUE(w.new_signal(1));   // the first: abort the mission
  EXPECT_FALSE(w.new_signal(1));  // the same one, asked again
  EXPECT_TRUE(w.new_signal(3));   // later ones: hurry
  EXPECT_FALSE(w.new_signal(3));
}

}  // namespace
}  // namespace hibre::supervisor
