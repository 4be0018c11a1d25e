// Exception policies in the evaluator: retry, skip, abort, retries used up,
// timeouts and interruptions through the same policies, and the lookup order.
#include <gtest/gtest.h>

#include "sequencer_helpers.hpp"

namespace hibre::mission {
namespace {

using Action_ = ExceptionPolicy::Action;
using test::abort_mission;
using test::finished;
using test::kinds;
using test::mission;
using test::retry;
using test::sent;
using test::skip;
using test::table;
using test::task;

TEST(Policies, RetryThenAbortWithTheExceptionsName) {
  Sequencer s(mission({task("a", "servo", 5, table({{"features_lost", retry(2)}}))}));
  SendRequest r = sent(s.start(0));
  for (int attempt = 2; attempt <= 3; ++attempt) {
    const SendRequest again =
        sent(s.handle(attempt, TaskError{r.request_id, "features_lost", "lost"}));
    EXPECT_EQ(again.task, "a");
    EXPECT_EQ(again.attempt, attempt);
    EXPECT_GT(again.request_id, r.request_id);
    EXPECT_EQ(s.next_deadline(), attempt + 5.0) << "each attempt gets the full timeout";
    r = again;
  }
  const auto actions = s.handle(4, TaskError{r.request_id, "features_lost", "still lost"});
  EXPECT_EQ(kinds(actions), "stop finish");
  const Finish f = finished(actions);
  EXPECT_EQ(f.outcome, "features_lost");
  EXPECT_NE(f.message.find("after 2 retries"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("still lost"), std::string::npos) << f.message;
  EXPECT_EQ(s.records()[0].attempts, 3);
  EXPECT_EQ(s.records()[0].outcome, "features_lost");
  EXPECT_EQ(s.records()[0].message, "still lost");
}

TEST(Policies, RetryThenSkip) {
  Sequencer s(mission({task("a", "servo", 5, table({{"obstacle", retry(1, Action_::skip)}})),
                       task("b", "base", 5)}));
  const SendRequest a1 = sent(s.start(0));
  const SendRequest a2 = sent(s.handle(1, TaskError{a1.request_id, "obstacle", ""}));
  EXPECT_EQ(a2.task, "a");
  const SendRequest b = sent(s.handle(2, TaskError{a2.request_id, "obstacle", ""}));
  EXPECT_EQ(b.task, "b");
  EXPECT_EQ(s.records()[0].outcome, "skipped");
  EXPECT_EQ(s.records()[0].exception, "obstacle");
  const auto end = s.handle(3, TaskDone{b.request_id, nullptr});
  EXPECT_EQ(finished(end).outcome, outcome::reached) << "a skipped task does not fail the mission";
  EXPECT_NE(finished(end).message.find("1 skipped"), std::string::npos);
}

TEST(Policies, SkipGoesOnWithTheNextTask) {
  Sequencer s(mission({task("a", "servo", 5, table({}, skip())), task("b", "base", 5)}));
  const SendRequest a = sent(s.start(0));
  const SendRequest b = sent(s.handle(1, TaskError{a.request_id, "anything", "m"}));
  EXPECT_EQ(b.task, "b");
  EXPECT_EQ(s.records()[0].outcome, "skipped");
  EXPECT_EQ(s.records()[0].end_s, 1);
  EXPECT_EQ(s.records()[1].start_s, 1);
}

TEST(Policies, AbortIsTheDefault) {
  Sequencer s(mission({task("a", "servo", 5), task("b", "base", 5)}));
  const SendRequest a = sent(s.start(0));
  const auto actions = s.handle(1, TaskError{a.request_id, "obstacle", "too close"});
  EXPECT_EQ(kinds(actions), "stop finish") << "the request already ended: nothing to abort";
  EXPECT_EQ(finished(actions).outcome, "obstacle");
  EXPECT_EQ(s.records()[1].outcome, "not_run");
}

TEST(Policies, ATimeoutIsRetriedAfterAbortingTheRequest) {
  Sequencer s(mission({task("a", "servo", 5, table({{"timeout", retry(1)}}))}));
  const SendRequest a1 = sent(s.start(0));
  const auto actions = s.advance(5);
  ASSERT_EQ(kinds(actions), "abort send") << "the abort goes out before the new request";
  EXPECT_EQ(std::get<AbortRequest>(actions[0]).request_id, a1.request_id);
  const SendRequest a2 = std::get<SendRequest>(actions[1]);
  EXPECT_EQ(a2.attempt, 2);
  EXPECT_EQ(s.next_deadline(), 10);
  EXPECT_EQ(finished(s.advance(10)).outcome, outcome::timeout);
}

TEST(Policies, InterruptedGoesThroughItsOwnPolicy) {
  Sequencer s(mission({task("a", "servo", 5), task("b", "base", 5)}, 100,
                      table({{"interrupted", skip()}})));
  const SendRequest a = sent(s.start(0));
  const SendRequest b = sent(s.handle(1, TaskInterrupted{a.request_id, "by Stop"}));
  EXPECT_EQ(b.task, "b");
  EXPECT_EQ(s.records()[0].exception, "interrupted");
  EXPECT_EQ(s.records()[0].message, "by Stop");
}

TEST(Policies, MissionWideDefaultApplies) {
  Sequencer s(mission({task("a", "servo", 5), task("b", "base", 5)}, 100, table({}, skip())));
  const SendRequest a = sent(s.start(0));
  EXPECT_EQ(sent(s.handle(1, TaskError{a.request_id, "x", ""})).task, "b");
}

TEST(Policies, LookupOrder) {
  const PolicyTable task_specific = table({{"e", retry(3)}}, skip());
  const PolicyTable task_default = table({}, skip());
  const PolicyTable mission_table = table({{"e", retry(5)}}, abort_mission());
  const PolicyTable empty;
  EXPECT_EQ(policy_for("e", task_specific, mission_table).retries, 3);
  EXPECT_EQ(policy_for("other", task_specific, mission_table).action, Action_::skip);
  EXPECT_EQ(policy_for("e", task_default, mission_table).action, Action_::skip)
      << "the task's default comes before the mission's entries";
  EXPECT_EQ(policy_for("e", empty, mission_table).retries, 5);
  EXPECT_EQ(policy_for("other", empty, mission_table).action, Action_::abort);
  EXPECT_EQ(policy_for("e", empty, table({}, skip())).action, Action_::skip);
  EXPECT_EQ(policy_for("e", empty, empty).action, Action_::abort) << "abort when nothing is said";
}

}  // namespace
}  // namespace hibre::mission
