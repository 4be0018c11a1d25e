// The one reader of maps: every refusal is "file:line:col: path: what" at
// the value to fix.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "strict_yaml/load.hpp"
#include "strict_yaml/map.hpp"
#include "strict_yaml/node.hpp"

namespace {

using namespace hibre::strict_yaml;

const std::vector<std::string> kKeys = {"radius", "centre", "gray", "name", "on"};

// What reading `text` as a map of kKeys with `read` says.
template <class F>
std::string error_of(const std::string& text, F read) {
  try {
    const Map m(load_text(text, "p.yaml"), "p.yaml", "circles[0]", kKeys);
    read(m);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void nothing(const Map&) {}

TEST(StrictYamlMap, AnUnknownKeySuggestsTheNearestKnownOneBeforeAnyRead) {
  // The misspelt key is named, not the required key it hides.
  EXPECT_EQ(error_of("centre: [1, 2]\nradus: 2\n", [](const Map& m) { m.positive("radius"); }),
            "p.yaml:2:1: circles[0]: unknown key 'radus' (did you mean 'radius'?); known keys: "
            "radius, centre, gray, name, on");
}

TEST(StrictYamlMap, RefusalsNameThePathAndTheValue) {
  EXPECT_EQ(error_of("radius: 2\nradius: 3\n", nothing),
            "p.yaml:2:1: circles[0]: key 'radius' appears twice");
  EXPECT_EQ(error_of("gray: 1\n", [](const Map& m) { m.positive("radius"); }),
            "p.yaml:1:1: circles[0]: missing required key 'radius'");
  EXPECT_EQ(error_of("radius: big\n", [](const Map& m) { m.positive("radius"); }),
            "p.yaml:1:9: circles[0].radius: expected a number, got \"big\"");
  EXPECT_EQ(error_of("radius: \"2\"\n", [](const Map& m) { m.positive("radius"); }),
            "p.yaml:1:9: circles[0].radius: expected a number, got the string \"2\" (quoted)");
  EXPECT_EQ(error_of("radius: -0.5\n", [](const Map& m) { m.positive("radius"); }),
            "p.yaml:1:9: circles[0].radius: must be > 0, got -0.5");
  EXPECT_EQ(error_of("radius: .nan\n", [](const Map& m) { m.number("radius"); }),
            "p.yaml:1:9: circles[0].radius: must be finite, got .nan");
  EXPECT_EQ(error_of("radius: 1e400\n", [](const Map& m) { m.number("radius"); }),
            "p.yaml:1:9: circles[0].radius: is out of range, got 1e400");
  EXPECT_EQ(error_of("gray: 300\n", [](const Map& m) { m.optional_integer_in("gray", 0, 255); }),
            "p.yaml:1:7: circles[0].gray: must be in [0, 255], got 300");
  EXPECT_EQ(error_of("centre: [1]\n", [](const Map& m) { m.vec2("centre"); }),
            "p.yaml:1:9: circles[0].centre: expected a list of 2 numbers");
  EXPECT_EQ(error_of("centre: [1, x]\n", [](const Map& m) { m.vec2("centre"); }),
            "p.yaml:1:13: circles[0].centre[1]: expected a number, got \"x\"");
  EXPECT_EQ(error_of("on: maybe\n", [](const Map& m) { m.optional_boolean("on"); }),
            "p.yaml:1:5: circles[0].on: expected true or false, got \"maybe\"");
  EXPECT_EQ(error_of("name: ''\n", [](const Map& m) { m.text("name"); }),
            "p.yaml:1:7: circles[0].name: must not be empty");
  EXPECT_EQ(error_of("- 1\n", nothing), "p.yaml:1:1: circles[0]: expected a map (key: value lines), got a list");
}

TEST(StrictYamlMap, AKeyWrittenWithoutAValueIsRefusedEvenWhenOptional) {
  // Written empty, an optional key would otherwise fall back to its default unseen.
  EXPECT_EQ(error_of("gray:\n", [](const Map& m) { m.optional_integer("gray"); }),
            "p.yaml:1:1: circles[0].gray: has no value");
  EXPECT_EQ(error_of("radius:\n", [](const Map& m) { m.positive("radius"); }),
            "p.yaml:1:1: circles[0].radius: has no value");
}

TEST(StrictYamlMap, OptionalReadsAreNothingWhenAbsent) {
  const Map m(load_text("radius: 2\non: false\n", "p.yaml"), "p.yaml", "", kKeys);
  EXPECT_EQ(m.positive("radius"), 2);
  EXPECT_FALSE(m.optional_number("gray").has_value());
  EXPECT_EQ(m.optional_integer_in("gray", 0, 255).value_or(90), 90);
  EXPECT_EQ(m.optional_boolean("on"), std::optional<bool>(false));
  EXPECT_TRUE(m.has("radius"));
  EXPECT_FALSE(m.has("name"));
  EXPECT_EQ(m.path("radius"), "radius");  // the document's keys have no prefix
  try {
    m.fail("radius", "is too large");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "p.yaml:1:9: radius: is too large");
  }
}

TEST(StrictYamlMap, ReadingAKeyThatIsNotListedIsABugOfTheReader) {
  const Map m(load_text("radius: 2\n", "p.yaml"), "p.yaml", "", kKeys);
  EXPECT_THROW(m.has("colour"), std::logic_error);
}

TEST(StrictYamlNode, SuggestionsAndScalars) {
  EXPECT_EQ(did_you_mean("param", {"parameters", "name"}), " (did you mean 'parameters'?)");
  EXPECT_EQ(did_you_mean("zzz", {"parameters", "name"}), "");
  const YAML::Node n = load_text("[7, 99999999999999999999]", "l.yaml");
  EXPECT_EQ(as_integer(n[0], "l.yaml", "l[0]"), 7);
  EXPECT_THROW(as_integer(n[1], "l.yaml", "l[1]"), Error);
}

}  // namespace
