// The sequence evaluator on its own: order, timeouts, module deaths,
// unexpected replies, bad input. Time is an input; nothing waits.
#include <gtest/gtest.h>

#include <cmath>

#include "sequencer_helpers.hpp"

namespace hibre::mission {
namespace {

using test::finished;
using test::kinds;
using test::mission;
using test::sent;
using test::task;

TEST(Sequencer, RunsTheTasksInOrder) {
  Sequencer s(mission({task("a", "base", 5), task("b", "servo", 5), task("c", "base", 5)}));
  EXPECT_FALSE(s.started());
  const SendRequest first = sent(s.start(1.0));
  EXPECT_EQ(first.task, "a");
  EXPECT_EQ(first.request.module, "base");
  EXPECT_EQ(first.request.service, "Do_a");
  EXPECT_EQ(first.request.args, nlohmann::json({{"task", "a"}}));
  EXPECT_EQ(first.attempt, 1);
  EXPECT_EQ(s.current()->name, "a");

  EXPECT_TRUE(s.handle(1.1, TaskAccepted{first.request_id}).empty());
  const SendRequest second = sent(s.handle(2.0, TaskDone{first.request_id, {{"x", 1}}}));
  EXPECT_EQ(second.task, "b");
  EXPECT_GT(second.request_id, first.request_id);
  // A function's DONE may come with no ACCEPTED before it.
  const SendRequest third = sent(s.handle(3.5, TaskDone{second.request_id, nullptr}));
  EXPECT_EQ(third.task, "c");
  const auto end = s.handle(4.0, TaskDone{third.request_id, {{"y", 2}}});
  EXPECT_EQ(kinds(end), "stop finish");
  const auto stop = std::get<StopRobot>(end[0]);
  ASSERT_TRUE(stop.request);
  EXPECT_EQ(stop.request->module, "base");
  EXPECT_EQ(stop.request->service, "Stop");
  EXPECT_EQ(finished(end).outcome, outcome::reached);
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.outcome(), "reached");
  EXPECT_EQ(s.current(), nullptr);

  const auto& r = s.records();
  ASSERT_EQ(r.size(), 3u);
  const double starts[] = {1.0, 2.0, 3.5}, ends[] = {2.0, 3.5, 4.0};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r[i].outcome, "done");
    EXPECT_EQ(r[i].attempts, 1);
    EXPECT_EQ(r[i].start_s, starts[i]);
    EXPECT_EQ(r[i].end_s, ends[i]);
  }
  EXPECT_EQ(r[0].output, nlohmann::json({{"x", 1}}));
  EXPECT_EQ(r[2].output, nlohmann::json({{"y", 2}}));
  EXPECT_EQ(s.ignored_replies(), 0);
}

TEST(Sequencer, TaskTimeoutAbortsTheRequestAndTheMission) {
  Sequencer s(mission({task("a", "base", 5), task("b", "base", 5)}));
  const SendRequest a = sent(s.start(10));
  EXPECT_EQ(s.next_deadline(), 15);
  EXPECT_TRUE(s.advance(14.999).empty());
  const auto actions = s.advance(15);
  ASSERT_EQ(kinds(actions), "abort stop finish");
  const auto abort = std::get<AbortRequest>(actions[0]);
  EXPECT_EQ(abort.request_id, a.request_id);
  EXPECT_EQ(abort.module, "base");
  EXPECT_EQ(finished(actions).outcome, outcome::timeout);
  EXPECT_EQ(s.records()[0].outcome, "timeout");
  EXPECT_EQ(s.records()[0].exception, "timeout");
  EXPECT_EQ(s.records()[0].end_s, 15);
  EXPECT_EQ(s.records()[1].outcome, "not_run");
  EXPECT_FALSE(s.records()[1].start_s);
  EXPECT_FALSE(s.next_deadline());
}

TEST(Sequencer, TheDeadlineIsCheckedBeforeTheEvent) {
  Sequencer s(mission({task("a", "base", 5)}));
  const SendRequest a = sent(s.start(0));
  // DONE seen at the deadline: the deadline came first.
  const auto actions = s.handle(5, TaskDone{a.request_id, nullptr});
  EXPECT_EQ(finished(actions).outcome, outcome::timeout);
  EXPECT_EQ(s.ignored_replies(), 1);
}

TEST(Sequencer, MissionTimeout) {
  Sequencer s(mission({task("a", "base", 8), task("b", "base", 8)}, 10));
  const SendRequest a = sent(s.start(0));
  const SendRequest b = sent(s.handle(6, TaskDone{a.request_id, nullptr}));
  EXPECT_EQ(s.next_deadline(), 10) << "the mission's deadline is nearer than the task's 14";
  EXPECT_TRUE(s.advance(9.5).empty());
  const auto actions = s.advance(10);
  ASSERT_EQ(kinds(actions), "abort stop finish");
  EXPECT_EQ(std::get<AbortRequest>(actions[0]).request_id, b.request_id);
  const Finish f = finished(actions);
  EXPECT_EQ(f.outcome, outcome::timeout);
  EXPECT_NE(f.message.find("mission's timeout"), std::string::npos) << f.message;
  EXPECT_EQ(s.records()[0].outcome, "done");
  EXPECT_EQ(s.records()[1].outcome, "timeout");
}

TEST(Sequencer, ModuleDeathWithoutRestartFailsTheMission) {
  Sequencer s(mission({task("a", "base", 5), task("b", "base", 5)}));
  sent(s.start(0));
  const auto actions = s.handle(1, ModuleDead{"base", false});
  // No abort is sent to a dead module.
  EXPECT_EQ(kinds(actions), "stop finish");
  EXPECT_EQ(finished(actions).outcome, outcome::module_failed);
  EXPECT_NE(finished(actions).message.find("'base'"), std::string::npos);
  EXPECT_EQ(s.records()[0].outcome, "module_failed");
}

TEST(Sequencer, DeathOfAnotherModuleAbortsTheCurrentRequest) {
  Sequencer s(mission({task("a", "servo", 5)}));
  const SendRequest a = sent(s.start(0));
  const auto actions = s.handle(1, ModuleDead{"sim", false});
  ASSERT_EQ(kinds(actions), "abort stop finish");
  EXPECT_EQ(std::get<AbortRequest>(actions[0]).request_id, a.request_id);
  EXPECT_EQ(std::get<AbortRequest>(actions[0]).module, "servo");
  EXPECT_EQ(finished(actions).outcome, outcome::module_failed);
}

TEST(Sequencer, RestartedModuleGetsTheRequestAgain) {
  Sequencer s(mission({task("a", "base", 5), task("b", "servo", 5)}));
  const SendRequest a = sent(s.start(0));
  s.handle(0.1, TaskAccepted{a.request_id});
  EXPECT_TRUE(s.handle(1, ModuleDead{"base", true}).empty());
  EXPECT_FALSE(s.pending_request());
  // The old request's reply (from before the death) is no longer current.
  EXPECT_TRUE(s.handle(1.5, TaskDone{a.request_id, nullptr}).empty());
  EXPECT_EQ(s.ignored_replies(), 1);
  const SendRequest again = sent(s.handle(2, ModuleReady{"base"}));
  EXPECT_EQ(again.task, "a");
  EXPECT_EQ(again.attempt, 2);
  EXPECT_NE(again.request_id, a.request_id);
  EXPECT_EQ(s.next_deadline(), 7) << "the resent request gets the task's full timeout";
  const SendRequest b = sent(s.handle(3, TaskDone{again.request_id, nullptr}));
  EXPECT_EQ(b.task, "b");
  EXPECT_EQ(s.records()[0].outcome, "done");
  EXPECT_EQ(s.records()[0].attempts, 2);
}

TEST(Sequencer, AModuleThatDoesNotComeBackTimesTheTaskOut) {
  Sequencer s(mission({task("a", "base", 5)}));
  sent(s.start(0));
  s.handle(1, ModuleDead{"base", true});
  const auto actions = s.advance(5);
  EXPECT_EQ(kinds(actions), "stop finish") << "no abort to a module that is down";
  EXPECT_EQ(finished(actions).outcome, outcome::timeout);
}

TEST(Sequencer, TheNextTaskWaitsForARestartingModule) {
  Sequencer s(mission({task("a", "servo", 5), task("b", "base", 5)}));
  const SendRequest a = sent(s.start(0));
  EXPECT_TRUE(s.handle(1, ModuleDead{"base", true}).empty()) << "not the current task's module";
  EXPECT_TRUE(s.handle(2, TaskDone{a.request_id, nullptr}).empty()) << "b waits for base";
  EXPECT_EQ(s.current()->name, "b");
  EXPECT_EQ(s.current()->attempts, 0);
  const SendRequest b = sent(s.handle(3, ModuleReady{"base"}));
  EXPECT_EQ(b.task, "b");
  EXPECT_EQ(b.attempt, 1);
}

TEST(Sequencer, UnexpectedRepliesAreIgnored) {
  Sequencer s(mission({task("a", "base", 5), task("b", "base", 5)}));
  const SendRequest a = sent(s.start(0));
  EXPECT_TRUE(s.handle(0.1, TaskAccepted{a.request_id + 100}).empty());
  EXPECT_TRUE(s.handle(0.2, TaskDone{a.request_id + 100, nullptr}).empty());
  EXPECT_TRUE(s.handle(0.3, TaskError{-1, "boom", "?"}).empty());
  EXPECT_TRUE(s.handle(0.4, TaskInterrupted{0, "?"}).empty());
  EXPECT_TRUE(s.handle(0.5, TaskAccepted{a.request_id}).empty());
  EXPECT_TRUE(s.handle(0.6, TaskAccepted{a.request_id}).empty()) << "a repeated ACCEPTED (resent)";
  EXPECT_TRUE(s.handle(0.7, ModuleDead{"not-a-module", false}).empty());
  EXPECT_EQ(s.current()->name, "a");
  EXPECT_EQ(s.pending_request(), a.request_id);
  const SendRequest b = sent(s.handle(1, TaskDone{a.request_id, nullptr}));
  // A repeated DONE of the finished task (LCM may deliver twice).
  EXPECT_TRUE(s.handle(1.1, TaskDone{a.request_id, nullptr}).empty());
  EXPECT_TRUE(s.handle(1.2, TaskError{a.request_id, "late", ""}).empty());
  EXPECT_EQ(s.current()->name, "b");
  EXPECT_EQ(s.pending_request(), b.request_id);
  EXPECT_EQ(s.ignored_replies(), 6) << "a repeated ACCEPTED is not unexpected";
}

TEST(Sequencer, AbortAndEventsAfterTheEnd) {
  Sequencer s(mission({task("a", "base", 5)}));
  const SendRequest a = sent(s.start(0));
  const auto actions = s.handle(1, AbortMission{"Ctrl-C"});
  ASSERT_EQ(kinds(actions), "abort stop finish");
  EXPECT_EQ(std::get<AbortRequest>(actions[0]).request_id, a.request_id);
  EXPECT_EQ(finished(actions).outcome, outcome::aborted);
  EXPECT_NE(finished(actions).message.find("Ctrl-C"), std::string::npos);
  EXPECT_EQ(s.records()[0].outcome, "aborted");
  EXPECT_TRUE(s.handle(2, TaskDone{a.request_id, nullptr}).empty());
  EXPECT_TRUE(s.handle(3, ModuleDead{"base", false}).empty());
  EXPECT_TRUE(s.advance(1000).empty());
  EXPECT_EQ(s.outcome(), "aborted");
}

TEST(Sequencer, AnAbortMayNameTheOutcome) {
  Sequencer s(mission({task("a", "base", 5), task("b", "base", 5)}));
  const SendRequest a = sent(s.start(0));
  const auto actions = s.handle(2.5, AbortMission{"touched wall-3", outcome::collision});
  ASSERT_EQ(kinds(actions), "abort stop finish");
  EXPECT_EQ(std::get<AbortRequest>(actions[0]).request_id, a.request_id);
  EXPECT_EQ(finished(actions).outcome, "collision");
  EXPECT_NE(finished(actions).message.find("wall-3"), std::string::npos);
  EXPECT_EQ(s.outcome(), "collision");
  EXPECT_EQ(s.records()[0].outcome, "collision");
  EXPECT_EQ(s.records()[0].end_s, 2.5);
  EXPECT_EQ(s.records()[1].outcome, "not_run");
}

TEST(Sequencer, BadInputIsRefused) {
  Sequencer s(mission({task("a", "base", 5)}));
  EXPECT_THROW(s.advance(0), std::logic_error) << "before start";
  EXPECT_THROW(s.start(std::nan("")), std::invalid_argument);
  Sequencer t(mission({task("a", "base", 5)}));
  sent(t.start(10));
  EXPECT_THROW(t.start(11), std::logic_error);
  EXPECT_THROW(t.advance(9), std::invalid_argument) << "time went back";
  EXPECT_THROW(t.advance(INFINITY), std::invalid_argument);
  EXPECT_TRUE(t.advance(10).empty()) << "the same time again is fine";

  EXPECT_THROW(Sequencer(mission({})), std::invalid_argument);
  EXPECT_THROW(Sequencer(mission({task("a", "base", 0)})), std::invalid_argument);
  EXPECT_THROW(Sequencer(mission({task("a", "base", std::nan(""))})), std::invalid_argument);
  EXPECT_THROW(Sequencer(mission({task("a", "arm", 1)})), std::invalid_argument);
  EXPECT_THROW(Sequencer(mission({task("a", "base", 1)}, -1)), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::mission
