// The BARN protocol: meta file, outcome rules, score.
#include <gtest/gtest.h>

#include <fstream>

#include "barn/protocol.hpp"
#include "strict_yaml/error.hpp"

namespace hibre::barn {
namespace {

const std::string kData = HIBRE_BARN_DATA_DIR;

TEST(BarnProtocol, MetaFileGivesTheProtocol) {
  const Protocol p = load_protocol(kData + "/barn_meta.json");
  EXPECT_EQ(p.start, Eigen::Vector2d(-2.25, 3.0));
  EXPECT_DOUBLE_EQ(p.start_heading, 1.57);
  EXPECT_EQ(p.goal, Eigen::Vector2d(-2.25, 13.0));
  EXPECT_DOUBLE_EQ(p.success_radius, 1.0);
  EXPECT_DOUBLE_EQ(p.timeout, 100);
  ASSERT_EQ(p.eval_worlds.size(), 50u);
  EXPECT_EQ(p.eval_worlds[1], 6);
  EXPECT_EQ(p.eval_worlds.back(), 294);
  ASSERT_EQ(p.path_length.size(), 300u);
  EXPECT_DOUBLE_EQ(p.path_length[0], 13.5923);
}

TEST(BarnProtocol, BadMetaFilesSayWhy) {
  const std::string path = ::testing::TempDir() + "/bad_meta.json";
  for (const char* text : {"{", "{\"start\": [1, 2]}", "[]", "{\"start\": \"x\"}"}) {
    std::ofstream(path) << text;
    try {
      load_protocol(path);
      ADD_FAILURE() << text;
    } catch (const strict_yaml::Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(load_protocol("/nonexistent/meta.json"), strict_yaml::Error);
}

TEST(BarnProtocol, OutcomeRules) {
  const Protocol p;
  Outcome o;
  TrialState s;
  s.position = {-2.25, 11.5};  // 1.5 m short
  s.time = 50;
  EXPECT_FALSE(decided(p, s, &o));
  s.position = {-2.25, 12.0};  // exactly on the success circle
  ASSERT_TRUE(decided(p, s, &o));
  EXPECT_EQ(o, Outcome::success);
  s.collided = true;  // a touch on the circle is still a collision
  ASSERT_TRUE(decided(p, s, &o));
  EXPECT_EQ(o, Outcome::collision);
  s.collided = false;
  s.position = {-2.25, 5};
  s.time = 100;
  ASSERT_TRUE(decided(p, s, &o));
  EXPECT_EQ(o, Outcome::timeout);
}

TEST(BarnProtocol, ScoreClipsAtTwoAndEightOptimalTimes) {
  // L = 10 m: opt_t = 5 s.
  EXPECT_DOUBLE_EQ(score(true, 5, 10), 0.5);    // faster than 2 opt_t counts as 2 opt_t
  EXPECT_DOUBLE_EQ(score(true, 20, 10), 0.25);  // t = 4 opt_t
  EXPECT_DOUBLE_EQ(score(true, 100, 10), 0.125);  // slower than 8 opt_t counts as 8 opt_t
  EXPECT_DOUBLE_EQ(score(false, 20, 10), 0);
  EXPECT_DOUBLE_EQ(score(true, 5, 10, 4.0), 0.25);  // the 2022-2024 rule
}

}  // namespace
}  // namespace hibre::barn
