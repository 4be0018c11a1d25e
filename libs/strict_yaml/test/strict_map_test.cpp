// The two readers of maps share the error type and the "did you mean".
#include <gtest/gtest.h>

#include <string>

#include "strict_yaml/fields.hpp"
#include "strict_yaml/load.hpp"
#include "strict_yaml/strict_map.hpp"

namespace {

using namespace hibre::strict_yaml;

TEST(StrictYamlMap, AnUnknownKeySuggestsTheNearestKnownOne) {
  const YAML::Node n = load_text("x: 1\nradus: 2\n", "p.yaml");
  StrictMap m(n, "p.yaml", "footprint");
  m.number("x");
  m.has("radius");
  try {
    m.finish();
    FAIL() << "accepted";
  } catch (const Error& e) {  // a FileError is the one Error
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("unknown key 'footprint.radus' (did you mean 'radius'?)"),
              std::string::npos)
        << e.what();
  }
}

TEST(StrictYamlMap, FieldsSuggestToo) {
  const YAML::Node n = load_text("name: a\ntimout_s: 2\n", "m.yaml");
  try {
    YamlFields f(n, "m.yaml", "the mission", {"name", "timeout_s"});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().str(), "m.yaml:2:1");
    EXPECT_NE(e.message().find("did you mean 'timeout_s'?"), std::string::npos) << e.what();
  }
}

}  // namespace
