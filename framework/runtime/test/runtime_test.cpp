// The runtime on memq://: services, activities, interrupts, abort,
// validation, de-duplication and bad payloads, in one process.
#include <gtest/gtest.h>

#include <hibre/abort_t.hpp>
#include <hibre/empty_t.hpp>
#include <hibre/example_move_t.hpp>
#include <hibre/example_state_t.hpp>
#include <hibre/example_wait_t.hpp>
#include <hibre/request_t.hpp>
#include <hibre/set_parameter_t.hpp>
#include <hibre/text_t.hpp>

#include "example/example.hpp"
#include "example_requests.hpp"
#include "runtime/testing/rig.hpp"

namespace hibre::rt::testing {
namespace {

using S = Reply::Status;

// The example module uses every feature of the runtime.
struct ExampleRig : Rig {
  ExampleRig() : Rig(example::make_spec()) {}
};

TEST(Runtime, FunctionAnswersAtOnceWithItsTypedOutput) {
  ExampleRig rig;
  hibre::text_t in{};
  in.text = "ping";
  Reply r = rig.call("Echo", in);
  ASSERT_EQ(r.status, S::Done);
  hibre::text_t out{};
  ASSERT_TRUE(decode(r.payload.data(), r.payload.size(), out));
  EXPECT_EQ(out.text, "ping");
}

TEST(Runtime, ActivityIsAcceptedThenRunsOverSeveralPeriodsToDone) {
  ExampleRig rig;
  const int64_t id = rig.client.send("example", "MoveTo", move(0.1, 1.0));
  EXPECT_EQ(rig.wait(id, false).status, S::Accepted);
  rig.periods(5);  // 1 m/s at 10 ms: 0.05 m so far
  EXPECT_EQ(rig.client.latest(id)->status, S::Accepted);
  ASSERT_EQ(rig.module.status().n_activities, 1);
  EXPECT_EQ(rig.module.status().activities[0].state, "moving");
  EXPECT_EQ(rig.module.status().activities[0].steps, 5);
  rig.periods(5);
  Reply r = rig.wait(id);
  ASSERT_EQ(r.status, S::Done);
  hibre::example_state_t out{};
  ASSERT_TRUE(decode(r.payload.data(), r.payload.size(), out));
  EXPECT_NEAR(out.position, 0.1, 1e-12);
  EXPECT_EQ(rig.module.status().n_activities, 0);
}

TEST(Runtime, AServiceInterruptsItsOwnRunningInstanceAndTheOnesItDeclares) {
  ExampleRig rig;
  hibre::example_wait_t w{};
  w.duration_s = 10;
  const int64_t wait_id = rig.client.send("example", "Wait", w);
  EXPECT_EQ(rig.wait(wait_id, false).status, S::Accepted);
  const int64_t first = rig.client.send("example", "MoveTo", move(5, 1));
  EXPECT_EQ(rig.wait(first, false).status, S::Accepted);
  Reply interrupted_wait = rig.wait(wait_id);
  EXPECT_EQ(interrupted_wait.status, S::Interrupted);
  EXPECT_NE(interrupted_wait.message.find("MoveTo"), std::string::npos);
  rig.periods(3);
  const int64_t second = rig.client.send("example", "MoveTo", move(-5, 1));
  EXPECT_EQ(rig.wait(first).status, S::Interrupted);
  EXPECT_EQ(rig.wait(second, false).status, S::Accepted);
  ASSERT_EQ(rig.module.status().n_activities, 1);
}

TEST(Runtime, AbortReachesTheEndStateAndRepliesInterrupted) {
  ExampleRig rig;
  const int64_t id = rig.client.send("example", "MoveTo", move(5, 1));
  rig.wait(id, false);
  rig.periods(3);
  hibre::abort_t a{};
  a.service = "MoveTo";
  EXPECT_EQ(rig.call("Abort", a).status, S::Done);
  Reply r = rig.wait(id);
  EXPECT_EQ(r.status, S::Interrupted);
  EXPECT_NE(r.message.find("aborted"), std::string::npos);
  // stop() brought the point to rest: velocity 0 in the state.
  Reply st = rig.call("GetState", hibre::empty_t{});
  hibre::example_state_t s;
  ASSERT_TRUE(decode(st.payload.data(), st.payload.size(), s));
  EXPECT_EQ(s.velocity, 0.0);
  EXPECT_NEAR(s.position, 0.03, 1e-12);
  // Aborting a service that does not exist is an error.
  a.service = "Fly";
  EXPECT_EQ(rig.call("Abort", a).exception, exc::kInvalidArgument);
}

TEST(Runtime, InvalidInputIsAnErrorBeforeAnythingRuns) {
  ExampleRig rig;
  Reply r = rig.call("MoveTo", move(1, -2));
  EXPECT_EQ(r.status, S::Error);
  EXPECT_EQ(r.exception, exc::kInvalidArgument);
  r = rig.call("MoveTo", move(1000, 1));
  EXPECT_EQ(r.status, S::Error);
  EXPECT_EQ(r.exception, "too_far");
  r = rig.call("MoveTo", move(std::nan(""), 1));
  EXPECT_EQ(r.exception, exc::kInvalidArgument);
  EXPECT_EQ(rig.module.status().n_activities, 0);
  EXPECT_EQ(rig.module.status().errors, 3);
}

TEST(Runtime, UnknownServiceAndWrongPayloadTypeAreErrors) {
  ExampleRig rig;
  EXPECT_EQ(rig.call("Teleport", hibre::empty_t{}).exception, exc::kUnknownService);
  // The payload of another type (wrong fingerprint).
  hibre::example_wait_t w{};
  EXPECT_EQ(rig.call("MoveTo", w).exception, exc::kBadPayload);
  EXPECT_EQ(rig.call("Echo", hibre::empty_t{}).exception, exc::kBadPayload);
  // A truncated payload of the right type.
  auto bytes = encode(move(1, 1));
  bytes.resize(bytes.size() - 3);
  EXPECT_EQ(rig.wait(rig.client.send("example", "MoveTo", bytes)).exception, exc::kBadPayload);
  EXPECT_EQ(rig.wait(rig.client.send("example", "GetState", std::vector<uint8_t>{})).exception,
            exc::kBadPayload);
}

TEST(Runtime, MessagesThatAreNotRequestsAreCountedAndIgnored) {
  ExampleRig rig;
  const std::string channel = request_channel("example");
  const uint8_t garbage[] = {1, 2, 3};
  rig.bus.publish(channel, garbage, sizeof garbage);
  rig.bus.publish(channel, move(1, 1));  // an LCM message of the wrong type
  auto req = encode(hibre::request_t{});
  req.resize(req.size() / 2);
  rig.bus.publish(channel, req.data(), req.size());
  rig.client.spin(0);
  EXPECT_EQ(rig.module.status().undecodable, 3);
  EXPECT_EQ(rig.module.status().requests, 0);
  // And the module goes on answering.
  EXPECT_EQ(rig.call("GetState", hibre::empty_t{}).status, S::Done);
}

TEST(Runtime, ARequestWithANegativeArrayLengthIsCountedNotFatal) {
  ExampleRig rig;
  hibre::request_t req{};
  req.header.client = "evil";
  req.service = "GetState";
  auto bytes = encode(req);  // payload_size = 0 is the last 4 bytes
  for (size_t i = bytes.size() - 4; i < bytes.size(); ++i) bytes[i] = 0xff;  // -1
  rig.bus.publish(request_channel("example"), bytes.data(), bytes.size());
  rig.client.spin(0);
  EXPECT_EQ(rig.module.status().undecodable, 1);
  EXPECT_EQ(rig.call("GetState", hibre::empty_t{}).status, S::Done);
}

TEST(Runtime, AFunctionCanInterruptActivitiesAndSendOnAnOutput) {
  ExampleRig rig;
  std::vector<hibre::example_state_t> halted;
  rig.bus.subscribe("HIBRE_EXAMPLE/halted", [&](const Message& m) {
    hibre::example_state_t s{};
    if (decode(m.data, m.size, s)) halted.push_back(s);
  });
  const int64_t id = rig.client.send("example", "MoveTo", move(5, 1));
  rig.wait(id, false);
  rig.periods(4);
  EXPECT_EQ(rig.call("Halt", hibre::empty_t{}).status, S::Done);
  Reply r = rig.wait(id);
  EXPECT_EQ(r.status, S::Interrupted);
  EXPECT_NE(r.message.find("Halt"), std::string::npos);
  ASSERT_EQ(halted.size(), 1u);
  EXPECT_NEAR(halted[0].position, 0.04, 1e-12);
}

TEST(Runtime, DuplicateRequestsAreAnsweredNotExecutedTwice) {
  ExampleRig rig;
  // The same request (same client and id) three times, as a resend would.
  hibre::request_t req;
  req.header.client = "test";
  req.header.request_id = 42;
  req.service = "MoveTo";
  req.payload = encode(move(0.05, 1));
  req.payload_size = static_cast<int32_t>(req.payload.size());
  int replies = 0;
  std::vector<int8_t> statuses;
  rig.bus.subscribe(reply_channel("example"), [&](const Message& m) {
    hibre::reply_t r;
    if (decode(m.data, m.size, r)) statuses.push_back(r.header.status), ++replies;
  });
  for (int i = 0; i < 3; ++i) rig.bus.publish(request_channel("example"), req);
  rig.client.spin(0);
  EXPECT_EQ(rig.module.status().duplicates, 2);
  EXPECT_EQ(rig.module.status().n_activities, 1);  // started once
  EXPECT_EQ(statuses, (std::vector<int8_t>{1, 1, 1}));  // ACCEPTED, answered again twice
  rig.periods(5);
  rig.bus.publish(request_channel("example"), req);  // after DONE: DONE again, no rerun
  rig.client.spin(0);
  const int8_t done = hibre::reply_header_t::DONE;  // a copy: lcm-gen constants have no definition
  EXPECT_EQ(statuses.back(), done);
  EXPECT_EQ(rig.module.status().n_activities, 0);
  EXPECT_EQ(std::count(statuses.begin(), statuses.end(), done), 2);
}

TEST(Runtime, ParametersAreValidatedBySetParameter) {
  ExampleRig rig;
  hibre::set_parameter_t p{};
  p.name = "speed_limit";
  p.value_json = "-1";
  EXPECT_EQ(rig.call("SetParameter", p).exception, exc::kInvalidArgument);
  p.value_json = "\"fast\"";
  EXPECT_EQ(rig.call("SetParameter", p).exception, exc::kInvalidArgument);
  p.value_json = "{not json";
  EXPECT_EQ(rig.call("SetParameter", p).exception, exc::kInvalidArgument);
  p.name = "no_such";
  p.value_json = "1";
  EXPECT_EQ(rig.call("SetParameter", p).exception, exc::kInvalidArgument);
  p.name = "speed_limit";
  p.value_json = "0.5";
  EXPECT_EQ(rig.call("SetParameter", p).status, S::Done);
  Reply r = rig.call("GetParameters", hibre::empty_t{});
  hibre::text_t t;
  ASSERT_TRUE(decode(r.payload.data(), r.payload.size(), t));
  EXPECT_EQ(nlohmann::json::parse(t.text)["speed_limit"], 0.5);
  // The new limit is in force.
  EXPECT_EQ(rig.call("MoveTo", move(1, 1.0)).exception, exc::kInvalidArgument);
}

TEST(Runtime, InterfaceDescribesServicesPostersAndExceptions) {
  ExampleRig rig;
  Reply r = rig.call("Interface", hibre::empty_t{});
  hibre::text_t t;
  ASSERT_TRUE(decode(r.payload.data(), r.payload.size(), t));
  auto j = nlohmann::json::parse(t.text);
  EXPECT_EQ(j["module"], "example");
  bool found = false;
  for (const auto& s : j["services"])
    if (s["name"] == "MoveTo") {
      found = true;
      EXPECT_EQ(s["kind"], "activity");
      EXPECT_EQ(s["input"], "hibre.example_move_t");
      EXPECT_EQ(s["raises"][0], "too_far");
    }
  EXPECT_TRUE(found);
  EXPECT_EQ(j["posters"][0]["channel"], "HIBRE/example/state");
}

TEST(Runtime, PostersCarryHeaderSequenceStampAndSource) {
  ExampleRig rig;
  std::vector<hibre::example_state_t> seen;
  rig.bus.subscribe("HIBRE/example/state", [&](const Message& m) {
    hibre::example_state_t s;
    if (decode(m.data, m.size, s)) seen.push_back(s);
  });
  rig.periods(3);
  ASSERT_EQ(seen.size(), 3u);
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].header.sequence, static_cast<int64_t>(i + 1));
    EXPECT_EQ(seen[i].header.source, "example");
    EXPECT_EQ(seen[i].header.utime, static_cast<int64_t>(i + 1) * 10000);
  }
}

TEST(Runtime, ShutdownInterruptsRunningActivities) {
  ExampleRig rig;
  const int64_t id = rig.client.send("example", "MoveTo", move(5, 1));
  rig.wait(id, false);
  rig.module.shutdown("test over");
  Reply r = rig.wait(id);
  EXPECT_EQ(r.status, S::Interrupted);
  EXPECT_EQ(r.message, "test over");
}

TEST(Runtime, ClientTimesOutWhenNoModuleAnswers) {
  Bus bus("memq://");
  Client client(bus, "lonely");
  Reply r = client.call("nobody", "GetState", encode(hibre::empty_t{}), 0.2);
  EXPECT_EQ(r.status, S::Timeout);
}

}  // namespace
}  // namespace hibre::rt::testing
