// The client over a lossy link: the example module on one memq:// bus, the
// client on another, and a forwarder between them that can drop replies, as
// a stopped process's overflowing socket does. The resends run on a fake
// clock, so the test says exactly when one is due.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <hibre/empty_t.hpp>
#include <hibre/example_move_t.hpp>
#include <hibre/example_state_t.hpp>
#include <hibre/reply_header_t.hpp>
#include <hibre/reply_t.hpp>

#include "example/example.hpp"
#include "example_requests.hpp"
#include "runtime/testing/rig.hpp"

namespace hibre::rt::testing {
namespace {

using S = Reply::Status;

int64_t g_now_us = 0;
int64_t fake_clock() { return g_now_us; }

struct LossyLink {
  Rig rig{example::make_spec()};
  Bus far{"memq://"};
  Client client{far, "far", fake_clock};
  bool drop_final_replies = false;
  int requests = 0;        // requests that crossed the link
  int dropped_finals = 0;  // final replies the link lost

  LossyLink() {
    g_now_us = 1000000;
    far.subscribe(request_channel("example"), [this](const Message& m) {
      ++requests;
      rig.bus.publish(request_channel("example"), m.data, m.size);
    });
    rig.bus.subscribe(reply_channel("example"), [this](const Message& m) {
      hibre::reply_t r{};
      if (drop_final_replies && decode(m.data, m.size, r) &&
          r.header.status != hibre::reply_header_t::ACCEPTED) {
        ++dropped_finals;
        return;
      }
      far.publish(reply_channel("example"), m.data, m.size);
    });
  }
  // Carries what is waiting both ways (memq:// delivers at once).
  void pump() {
    for (int i = 0; i < 4; ++i) {
      client.spin(0);
      rig.pump();
    }
  }
  // Lets fake time pass, then lets the client resend what is due.
  void advance(int64_t us) {
    g_now_us += us;
    pump();
  }
};

TEST(Client, AsksAgainForAFinalReplyLostAfterAccepted) {
  LossyLink link;
  const int64_t id = link.client.send("example", "MoveTo", move(0.05, 1.0));
  link.pump();
  ASSERT_EQ(link.client.latest(id)->status, S::Accepted);
  ASSERT_EQ(link.requests, 1);

  link.drop_final_replies = true;
  link.rig.periods(10);  // 1 m/s at 10 ms: done after 5 periods
  link.pump();
  ASSERT_EQ(link.dropped_finals, 1);
  ASSERT_EQ(link.rig.module.status().n_activities, 0);
  EXPECT_EQ(link.client.latest(id)->status, S::Accepted);
  link.drop_final_replies = false;

  // Slow pace after ACCEPTED: nothing is resent before it is due...
  link.advance(Client::kReaskFinalUs / 2);
  EXPECT_EQ(link.requests, 1);
  // ...then the request goes again and the module answers it with its
  // stored reply, which is the final one now: DONE with the output.
  link.advance(Client::kReaskFinalUs);
  EXPECT_EQ(link.requests, 2);
  const auto r = link.client.latest(id);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, S::Done);
  EXPECT_NEAR(link.rig.output<hibre::example_state_t>(*r).position, 0.05, 1e-12);
  EXPECT_EQ(link.rig.module.status().duplicates, 1);  // answered, not run again

  // Answered: nothing is asked any more.
  link.advance(10 * Client::kReaskFinalUs);
  EXPECT_EQ(link.requests, 2);
}

TEST(Client, KeepsAskingAtTheSlowPaceWhileTheActivityRuns) {
  LossyLink link;
  const int64_t id = link.client.send("example", "MoveTo", move(5.0, 1.0));
  link.pump();
  ASSERT_EQ(link.client.latest(id)->status, S::Accepted);
  for (int i = 0; i < 5; ++i) link.advance(Client::kReaskFinalUs);
  EXPECT_EQ(link.requests, 1 + 5);
  EXPECT_EQ(link.client.latest(id)->status, S::Accepted);  // a duplicate's ACCEPTED again
  EXPECT_EQ(link.rig.module.status().n_activities, 1);       // started once
  link.client.forget(id);  // a forgotten request is not resent
  link.advance(5 * Client::kReaskFinalUs);
  EXPECT_EQ(link.requests, 6);
}

// What a client gets is text any JSON writer takes: a reply's message that
// quotes the request's bytes comes with U+FFFD in place of invalid UTF-8.
const std::string kFffd = "\xEF\xBF\xBD";

TEST(ClientReplies, AnErrorMessageQuotingBytesThatAreNotUtf8IsValidUtf8) {
  Rig rig{example::make_spec()};
  const Reply r = rig.call("Bad\xFF\xFE", hibre::empty_t{});
  ASSERT_EQ(r.status, S::Error);
  EXPECT_EQ(r.exception, "unknown_service");
  EXPECT_NE(r.message.find("'Bad" + kFffd + kFffd + "'"), std::string::npos) << r.message;
  const nlohmann::json j = {{"message", r.message}};
  EXPECT_NO_THROW((void)j.dump());
}

}  // namespace
}  // namespace hibre::rt::testing
