// YAML -> JSON. The oracle: YAML 1.2 is a superset of JSON, so a JSON text
// read as YAML must give what nlohmann's own JSON parser gives.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "mission/mission_error.hpp"
#include "mission/yaml_json.hpp"

namespace hibre::mission {
namespace {

nlohmann::json convert(const std::string& yaml) {
  return yaml_to_json(YAML::Load(yaml), "t.yaml", "value");
}

TEST(YamlJson, JsonTextsReadAsYamlEqualNlohmannsParse) {
  for (const char* text : {
           R"({"v": 0.25, "w": -0.5, "duration": 4})",
           R"({"a": [1, 2.5, -3e2, "x", true, false, null], "b": {"c": {"d": []}}})",
           R"({"empty": {}, "s": "with spaces", "n": "12", "t": "true"})",
           R"([0, -0, 1.0, 1e-3, 9223372036854775807, -9223372036854775808])",
           R"({"unicode": "caf\u00e9", "quote": "a\"b"})",
       }) {
    EXPECT_EQ(convert(text), nlohmann::json::parse(text)) << text;
  }
}

TEST(YamlJson, PlainScalarsFollowTheCoreSchema) {
  const nlohmann::json j = convert(
      "i: 42\nneg: -7\nf: 2.5\ne: 1e3\nt: true\nT: True\nn: ~\nnull2: null\n"
      "s: hello\nyes: yes\nquoted_number: \"4\"\nsingle: 'false'\ntagged: !!str 5\n");
  EXPECT_EQ(j["i"], 42);
  EXPECT_TRUE(j["i"].is_number_integer());
  EXPECT_EQ(j["neg"], -7);
  EXPECT_DOUBLE_EQ(j["f"].get<double>(), 2.5);
  EXPECT_TRUE(j["e"].is_number_float());
  EXPECT_DOUBLE_EQ(j["e"].get<double>(), 1000.0);
  EXPECT_EQ(j["t"], true);
  EXPECT_EQ(j["T"], true);
  EXPECT_TRUE(j["n"].is_null());
  EXPECT_TRUE(j["null2"].is_null());
  EXPECT_EQ(j["s"], "hello");
  EXPECT_EQ(j["yes"], "yes") << "YAML 1.1's yes is a plain string in 1.2";
  EXPECT_EQ(j["quoted_number"], "4");
  EXPECT_EQ(j["single"], "false");
  EXPECT_EQ(j["tagged"], "5");
}

int error_line(const std::string& yaml) {
  try {
    convert(yaml);
  } catch (const MissionError& e) {
    return e.where().line;
  }
  return -1;
}

TEST(YamlJson, UnrepresentableValuesAreErrorsAtTheirLine) {
  EXPECT_EQ(error_line("a: 1\nb: .inf\n"), 2);
  EXPECT_EQ(error_line("a: 1\nb: 2\nc: .nan\n"), 3);
  EXPECT_EQ(error_line("big: 99999999999999999999\n"), 1);
  EXPECT_EQ(error_line("a: 1\nt: !custom 3\n"), 2);
  EXPECT_EQ(error_line("a: 1\nb: 2\na: 3\n"), 3) << "a repeated key";
  EXPECT_EQ(error_line("? [1, 2]\n: x\n"), 1) << "a non-scalar key";
}

}  // namespace
}  // namespace hibre::mission
