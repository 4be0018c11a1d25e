// A wrong mission file is refused with the file, the line and what is wrong.
// Each case breaks one line of a valid mission; the expected line is found
// in the broken text itself (line_of), not written down by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mission/mission_parser.hpp"
#include "mission_text.hpp"

namespace hibre::mission {
namespace {

using test::kValidMission;
using test::line_of;
using test::replaced;

struct BrokenCase {
  const char* title;
  const char* from;     // text of the valid mission to replace...
  const char* to;       // ...by this
  const char* at;       // the error's line is the first line of the result containing this
  const char* message;  // the error's message contains this
};

class MissionErrors : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(MissionErrors, NameTheFileTheLineAndTheProblem) {
  const BrokenCase c = GetParam();
  const std::string text = replaced(kValidMission, c.from, c.to);
  try {
    parse_mission_text(text, "broken.yaml");
    FAIL() << c.title << ": accepted";
  } catch (const MissionError& e) {
    EXPECT_EQ(e.where().file, "broken.yaml");
    EXPECT_EQ(e.where().line, line_of(text, c.at)) << c.title << ": " << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.title << ": " << e.what();
    const std::string prefix = "broken.yaml:" + std::to_string(e.where().line) + ":";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

const BrokenCase kCases[] = {
    {"unknown top-level key", "seed: 7", "sede: 7",
     "sede:", "unknown key 'sede' (did you mean 'seed'?)"},
    {"unknown task key", "    timeout_s: 20", "    timout_s: 20", "timout_s",
     "unknown key 'timout_s' (did you mean 'timeout_s'?)"},
    {"unknown module key", "    binary: hibre-sim", "    binary: hibre-sim\n    param: {}",
     "param: {}", "unknown key 'param' (did you mean 'parameters'?)"},
    {"task naming a module not in the list", "    module: servo", "    module: servoo",
     "module: servoo",
     "'servoo' is not in the module list (sim, base, servo); did you mean 'servo'?"},
    {"negative task timeout", "timeout_s: 20", "timeout_s: -2", "timeout_s: -2", "must be > 0"},
    {"zero mission timeout", "timeout_s: 30", "timeout_s: 0", "timeout_s: 0", "must be > 0"},
    {"timeout of the wrong type", "timeout_s: 20", "timeout_s: soon", "timeout_s: soon",
     "expected a number, got \"soon\""},
    {"quoted number", "timeout_s: 20", "timeout_s: \"20\"", "timeout_s: \"20\"", "(quoted)"},
    {"infinite timeout", "timeout_s: 20", "timeout_s: .inf", "timeout_s: .inf", "finite"},
    {"missing required key", "    service: FollowWall\n", "", "- name: follow-wall",
     "missing required key 'service'"},
    {"missing world", "world: empty-room\n", "", "name: unit", "missing required key 'world'"},
    {"key without a value", "world: empty-room", "world:", "world:", "has no value"},
    // An optional key written empty was taken as absent: the seed silently
    // fell back to the default.
    {"optional key without a value", "seed: 7", "seed:", "seed:", "seed: has no value"},
    {"bad clock", "clock: wall", "clock: fast", "clock: fast", "expected sim (lockstep) or wall"},
    {"duplicate module", "  - name: servo\n    binary: hibre-servo",
     "  - name: base\n    binary: hibre-servo", "  - name: base\n    binary: hibre-servo",
     "'base' is already listed at line"},
    {"duplicate task name", "  - module: base\n    service: SetVelocity\n    args",
     "  - name: follow-wall\n    module: base\n    service: SetVelocity\n    args",
     "  - name: follow-wall\n    module: base", "task name 'follow-wall' is already used"},
    {"repeated key", "seed: 7", "seed: 7\nseed: 8", "seed: 8", "key 'seed' appears twice"},
    {"bad module name", "  - name: servo", "  - name: 9servo", "9servo", "not a valid name"},
    {"bad service name", "service: FollowWall", "service: Follow Wall", "Follow Wall",
     "not a valid name"},
    {"args not a map", "args: {distance: 0.8}", "args: [0.8]", "args: [0.8]", "expected a map"},
    {"parameters not a map", "parameters: {max_v: 0.5, mode: \"fast\", limits: [1, 2]}",
     "parameters: fast", "parameters: fast", "expected a map"},
    {"unknown policy", "obstacle: skip", "obstacle: ignore", "obstacle: ignore",
     "expected abort, skip or {retry: N}"},
    {"retry without count", "obstacle: skip", "obstacle: retry", "obstacle: retry",
     "retry needs a count"},
    {"retry zero", "timeout: {retry: 1}", "timeout: {retry: 0}", "timeout: {retry: 0}",
     "must be between 1 and 1000"},
    {"retry then retry", "{retry: 2, then: skip}", "{retry: 2, then: retry}", "then: retry",
     "expected abort or skip"},
    {"bad restart", "restart: always", "restart: sometimes", "restart: sometimes",
     "expected never, on_failure or always"},
    {"negative restarts", "max_restarts: 2", "max_restarts: -1", "max_restarts: -1",
     "must be 0..1000"},
    {"bad delays", "max_delay_s: 4", "max_delay_s: 0.1", "max_delay_s: 0.1",
     "max_delay_s is less than initial_delay_s"},
    {"unknown success key", "max_collisions: 1", "max_colisions: 1", "max_colisions",
     "did you mean 'max_collisions'?"},
    {"negative clearance", "min_clearance_m: 0.1", "min_clearance_m: -0.1", "min_clearance_m: -0.1",
     "must be >= 0"},
    {"stop naming an unknown module", "success:", "stop: {module: arm, service: Stop}\nsuccess:",
     "stop: {module: arm", "'arm' is not in the module list"},
    {"not valid YAML", "    binary: hibre-servo", "    binary: hibre: servo", "hibre: servo",
     "YAML syntax error"},
    {"task is not a map", "  - module: base\n    service: SetVelocity\n    timeout_s: 3.5",
     "  - base.SetVelocity", "  - base.SetVelocity", "expected a map"},
};

INSTANTIATE_TEST_SUITE_P(Cases, MissionErrors, ::testing::ValuesIn(kCases), [](const auto& p) {
  std::string n;
  for (const char* c = p.param.title; *c; ++c)
    n += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return n;
});

int error_line(const std::string& text, std::string* message = nullptr) {
  try {
    parse_mission_text(text, "s.yaml");
  } catch (const MissionError& e) {
    if (message) *message = e.message();
    return e.where().line;
  }
  return -1;
}

TEST(MissionErrorsFile, ListsMustBeNonEmptyLists) {
  const std::string head = "world: w\ntimeout_s: 5\n";
  std::string message;
  EXPECT_EQ(error_line(head + "modules: sim\ntasks: [{module: sim, service: S, timeout_s: 1}]\n",
                       &message),
            3);
  EXPECT_NE(message.find("expected a list"), std::string::npos) << message;
  EXPECT_EQ(error_line(head + "modules: [{name: sim, binary: s}]\ntasks: []\n", &message), 4);
  EXPECT_NE(message.find("must not be empty"), std::string::npos) << message;
  EXPECT_EQ(error_line(head + "modules: [{name: sim, binary: s}]\n", &message), 1);
  EXPECT_NE(message.find("missing required key 'tasks'"), std::string::npos) << message;
}

TEST(MissionErrorsFile, EmptyAndMissingFiles) {
  EXPECT_THROW(parse_mission_text("", "e.yaml"), MissionError);
  EXPECT_THROW(parse_mission_text("# only a comment\n", "e.yaml"), MissionError);
  EXPECT_THROW(parse_mission_text("- a list\n", "e.yaml"), MissionError);
  try {
    parse_mission_file("/no/such/mission.yaml");
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_EQ(e.where().file, "/no/such/mission.yaml");
    EXPECT_NE(e.message().find("cannot read"), std::string::npos);
  }
}

TEST(MissionErrorsFile, ABillionLaughsIsRefusedWhenTheFileIsRead) {
  std::string laughs = "      l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string p = "*l" + std::to_string(i - 1);
    laughs += "      l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 10; ++k) laughs += ", " + p;
    laughs += "]\n";
  }
  const std::string text = "world: w\ntimeout_s: 5\nmodules: [{name: sim, binary: s}]\n"
                           "tasks:\n  - module: sim\n    service: S\n    timeout_s: 1\n"
                           "    args:\n" + laughs;
  std::string message;
  EXPECT_EQ(error_line(text, &message), 13) << message;  // l4: the first over the bound
  EXPECT_NE(message.find("tasks[0].args.l4["), std::string::npos) << message;
  EXPECT_NE(message.find("expands to more than 100000 nodes"), std::string::npos) << message;
}

const char* kServo = R"(world: w
timeout_s: 5
modules: [{name: tracker, binary: t}, {name: servo, binary: s}]
tasks:
  - {module: tracker, service: Track, args: {n_dots: 4}, timeout_s: 1}
  - module: servo
    service: GotoObject
    args: {s_star_px: POINTS}
    timeout_s: 1
)";

TEST(MissionErrorsFile, DesiredPointsAreOnePerTrackedDot) {
  const std::string square = "[[1, 2], [3, 4], [5, 6], [7, 8]]";
  EXPECT_EQ(error_line(replaced(kServo, "POINTS", square)), -1);
  std::string message;
  EXPECT_EQ(error_line(replaced(kServo, "POINTS", "[]"), &message), 6);
  EXPECT_NE(message.find("tasks[1].args.s_star_px: bad argument: no desired point"),
            std::string::npos)
      << message;
  EXPECT_EQ(error_line(replaced(kServo, "POINTS", "[[1, 2], [3, 4], [5, 6]]"), &message), 6);
  EXPECT_NE(message.find("3 desired points, but tasks[0] (tracker.Track) tracks 4 dots"),
            std::string::npos)
      << message;
  // Without a tracker task, any number of points is the servo's business.
  const std::string alone = replaced(replaced(kServo, "POINTS", "[[1, 2]]"),
                                     "  - {module: tracker, service: Track, args: {n_dots: 4}, timeout_s: 1}\n", "");
  EXPECT_EQ(error_line(alone, &message), -1) << message;
}

}  // namespace
}  // namespace hibre::mission
