// A mission checked against its modules' interfaces, and a task's JSON
// arguments encoded into the service's input type, with lcm-gen's own C++
// types as the oracle of the encoding.
#include "run/interface_book.hpp"

#include <gtest/gtest.h>

#include <hibre/base_velocity_t.hpp>
#include <hibre/text_t.hpp>

#include "runtime/bus.hpp"
#include "mission/mission_parser.hpp"

namespace hibre::supervisor {
namespace {

using mission::MissionError;
using nlohmann::json;

const lcmschema::Registry& registry() {
  static const lcmschema::Registry r = lcmschema::Registry::hibre();
  return r;
}

// What `hibre-base --interface` prints, cut to what the book reads.
json base_interface() {
  return json::parse(R"({
    "module": "base",
    "services": [
      {"name": "SetVelocity", "kind": "activity", "input": "hibre.base_velocity_t", "output": "hibre.text_t"},
      {"name": "Stop", "kind": "function", "input": "hibre.empty_t", "output": "hibre.empty_t"},
      {"name": "Disable", "kind": "function", "input": "hibre.empty_t", "output": "hibre.empty_t"}
    ],
    "parameters": [
      {"name": "max_v", "type": "number", "default": 0.0},
      {"name": "robot", "type": "string", "default": "hibre2bis"},
      {"name": "watchdog_ticks", "type": "integer", "default": 5},
      {"name": "enabled", "type": "boolean", "default": true}
    ]
  })");
}

const char* kMission = R"(world: empty_room
timeout_s: 60
clock: wall
modules:
  - name: base
    binary: hibre-base
    parameters: {max_v: 0.5, robot: pioneer_pan, watchdog_ticks: 3, enabled: false}
tasks:
  - name: side
    module: base
    service: SetVelocity
    args: {v: 0.25, w: -0.5, duration_s: 4}
    timeout_s: 6
)";

mission::Mission parse(const std::string& text) { return mission::parse_mission_text(text, "m.yaml"); }

InterfaceBook book() {
  InterfaceBook b(registry());
  b.add("base", base_interface(), {"m.yaml", 5, 5});
  return b;
}

void expect_refused(const InterfaceBook& b, const std::string& text, int line,
                    const std::string& words) {
  try {
    b.check(parse(text));
    ADD_FAILURE() << "not refused; expected: " << words;
  } catch (const MissionError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(InterfaceBook, AValidMissionPasses) {
  const InterfaceBook b = book();
  EXPECT_NO_THROW(b.check(parse(kMission)));
  ASSERT_NE(b.service("base", "SetVelocity"), nullptr);
  EXPECT_EQ((*b.service("base", "SetVelocity"))["kind"], "activity");
  EXPECT_EQ(b.service("base", "Fly"), nullptr);
  EXPECT_EQ(b.service("sick", "Stop"), nullptr);
}

TEST(InterfaceBook, ArgumentsEncodeAsLcmGenDecodesThem) {
  const InterfaceBook b = book();
  const mission::Mission m = parse(kMission);
  const std::vector<uint8_t> bytes = b.encode(m.tasks[0].request);
  hibre::base_velocity_t v{};
  ASSERT_TRUE(rt::decode(bytes.data(), bytes.size(), v));
  EXPECT_EQ(v.v, 0.25);
  EXPECT_EQ(v.w, -0.5);
  EXPECT_EQ(v.duration_s, 4.0) << "an integer in YAML is a double field's value";
  EXPECT_EQ(v.pan_rate, 0.0) << "a missing member is zero";
  EXPECT_THROW(b.encode({"base", "Fly", json::object()}), std::out_of_range);
}

TEST(InterfaceBook, DoneOutputsDecodeByTheServicesOutputType) {
  const InterfaceBook b = book();
  hibre::text_t t{};
  t.text = "final pose";
  EXPECT_EQ(b.decode_output("base", "SetVelocity", rt::encode(t)), json({{"text", "final pose"}}));
  EXPECT_TRUE(b.decode_output("base", "SetVelocity", {1, 2, 3}).is_null()) << "garbage: no output";
  EXPECT_TRUE(b.decode_output("base", "Fly", rt::encode(t)).is_null());
}

TEST(InterfaceBook, WrongServicesArgumentsAndParametersAreRefusedAtTheirLine) {
  const InterfaceBook b = book();
  expect_refused(b, replaced(kMission, "service: SetVelocity", "service: SetVelocty"), 9,
                 "tasks[0].service: module 'base' has no service 'SetVelocty'; did you mean "
                 "'SetVelocity'?");
  expect_refused(b, replaced(kMission, "v: 0.25", "vv: 0.25"), 9, "tasks[0].args");
  expect_refused(b, replaced(kMission, "v: 0.25", "vv: 0.25"), 9, "vv");
  expect_refused(b, replaced(kMission, "v: 0.25", "v: fast"), 9, "hibre.base_velocity_t");
  expect_refused(b, replaced(kMission, "max_v: 0.5", "max_vel: 0.5"), 5,
                 "modules[0].parameters: module 'base' has no parameter 'max_vel'; did you mean "
                 "'max_v'?");
  expect_refused(b, replaced(kMission, "max_v: 0.5", "max_v: \"0.5\""), 5,
                 "modules[0].parameters.max_v: must be of type number, got \"0.5\"");
  expect_refused(b, replaced(kMission, "watchdog_ticks: 3", "watchdog_ticks: 3.5"), 5,
                 "must be of type integer");
  expect_refused(b, replaced(kMission, "enabled: false", "enabled: 0"), 5, "must be of type boolean");
  expect_refused(b, replaced(kMission, "robot: pioneer_pan", "robot: 7"), 5, "must be of type string");
  expect_refused(b, std::string(kMission) + "stop: {module: base, service: Halt}\n", 14,
                 "stop.service: module 'base' has no service 'Halt'");
}

TEST(InterfaceBook, ModulesWithoutAnInterfaceAreNotChecked) {
  InterfaceBook b(registry());
  EXPECT_NO_THROW(b.check(parse(replaced(kMission, "service: SetVelocity", "service: Anything"))));
}

TEST(InterfaceBook, WhatIsNotAnInterfaceIsRefused) {
  InterfaceBook b(registry());
  const mission::SourceLocation where{"m.yaml", 7, 5};
  for (const char* text : {R"([1, 2])", R"({"module": "x"})", R"({"services": [{"name": "A"}]})",
                           R"({"services": [], "parameters": 3})"}) {
    try {
      b.add("x", json::parse(text), where);
      ADD_FAILURE() << text;
    } catch (const MissionError& e) {
      EXPECT_EQ(e.where().line, 7);
      EXPECT_NE(std::string(e.what()).find("--interface"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(b.has("x"));
}

}  // namespace
}  // namespace hibre::supervisor
