// The BARN campaign as plain data: which worlds, which shard holds which
// trial, BARN's judgement of a run's ground truth, barn.json and the merge of
// shards (the same figures as one run).
#include "barn/campaign.hpp"

#include <gtest/gtest.h>

#include <set>

namespace hibre::barn {
namespace {

Protocol protocol() { return load_protocol(std::string(HIBRE_BARN_DATA_DIR) + "/barn_meta.json"); }

TEST(Campaign, WorldsDefaultToTheEvaluationSetOnlyForBarnsOwnFile) {
  const Protocol p = protocol();
  EXPECT_EQ(select_worlds("", 300, p), p.eval_worlds);
  EXPECT_EQ(select_worlds("", 7, p).size(), 7u);
  EXPECT_EQ(select_worlds("3,5-7,3", 300, p), (std::vector<int>{3, 5, 6, 7}));
  EXPECT_THROW(select_worlds("eval", 7, p), std::invalid_argument);
  EXPECT_THROW(select_worlds("300", 300, p), std::invalid_argument);
  EXPECT_THROW(select_worlds("2-x", 300, p), std::invalid_argument);
}

TEST(Campaign, ShardsPartitionTheTrials) {
  const std::vector<int> worlds{0, 6, 12, 18, 24};
  std::set<std::string> all;
  size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    const auto part = plan_trials(worlds, 2, 10, parse_shard(std::to_string(k) + "/3"));
    total += part.size();
    for (const auto& t : part) {
      all.insert(t.name);
      EXPECT_EQ(t.seed, 10u + static_cast<uint32_t>(t.trial));
    }
  }
  EXPECT_EQ(total, 10u);
  EXPECT_EQ(all.size(), 10u);
  EXPECT_THROW(parse_shard("4/3"), std::invalid_argument);
  EXPECT_THROW(parse_shard("1-3"), std::invalid_argument);
  EXPECT_THROW(parse_shard("0/3"), std::invalid_argument);
}

std::vector<TruthSample> line(double from_y, double to_y, double speed, bool collide_at_end = false) {
  std::vector<TruthSample> out;
  const Protocol p = protocol();
  for (double t = 0; from_y + speed * t <= to_y; t += 0.1)
    out.push_back({t, p.start.x(), from_y + speed * t, false});
  if (collide_at_end) out.back().collision = true;
  return out;
}

TEST(Campaign, TheJudgeAppliesBarnsRulesToTheTruth) {
  const Protocol p = protocol();
  const RunPlan plan{4, 0, 1, "w4-t0"};
  const RunResult ok = judge(plan, line(3.0, 12.5, 1.0), p, 10.0);
  EXPECT_EQ(ok.outcome, "success");
  EXPECT_NEAR(ok.time, 9.0, 0.11);  // within 1 m of y = 13 at y = 12
  EXPECT_NEAR(ok.path_length, 9.0, 0.11);
  EXPECT_NEAR(ok.score, score(true, ok.time, 10.0), 1e-12);
  EXPECT_EQ(judge(plan, line(3.0, 6.0, 1.0, true), p, 10.0).outcome, "collision");
  const RunResult stuck = judge(plan, line(3.0, 6.0, 1.0), p, 10.0);  // the run ended short of the goal
  EXPECT_EQ(stuck.outcome, "timeout");
  EXPECT_EQ(stuck.score, 0.0);
  EXPECT_EQ(judge(plan, {}, p, 10.0).outcome, "failed");
}

TEST(Campaign, MergingTheShardsGivesTheWholeRunsFigures) {
  const Protocol p = protocol();
  std::vector<RunResult> all;
  std::vector<RunResult> part[2];
  const auto plan = plan_trials({0, 6, 12}, 1, 1, {1, 1});
  for (size_t i = 0; i < plan.size(); ++i) {
    // A success, a timeout, a collision.
    RunResult r = judge(plan[i], line(3.0, i == 0 ? 12.5 : 6.0, 1.0, i == 2), p, 10.0);
    all.push_back(r);
    part[i % 2].push_back(r);
  }
  const nlohmann::json whole = to_json(all, {});
  const nlohmann::json merged = merge({{"a", to_json(part[0], {})}, {"b", to_json(part[1], {})}});
  for (const char* key : {"success_rate", "collision_rate", "timeout_rate", "score"})
    EXPECT_DOUBLE_EQ(merged[key].get<double>(), whole[key].get<double>()) << key;
  EXPECT_EQ(merged["worlds"].size(), 3u);
  for (const char* key : {"success_rate", "collision_rate", "timeout_rate"})
    EXPECT_NEAR(whole[key].get<double>(), 1.0 / 3, 1e-12) << key;
  EXPECT_THROW(merge({{"a", to_json(part[0], {})}, {"again", to_json(part[0], {})}}), std::invalid_argument);
  EXPECT_THROW(merge({{"x", nlohmann::json{{"score", 1}}}}), std::invalid_argument);
}

TEST(Campaign, TheWorldFileNamesTheGridAndTheProtocolsPoses) {
  const Protocol p = protocol();
  const std::string text = world_file_text("/data/my grids.txt", 17, "jackal", p);
  EXPECT_NE(text.find("\"/data/my grids.txt\""), std::string::npos);
  EXPECT_NE(text.find("\"world\": 17"), std::string::npos);
  EXPECT_NE(text.find("\"preset\": \"jackal\""), std::string::npos);
  EXPECT_NE(text.find("\"targets\""), std::string::npos);  // the plate behind the goal
  EXPECT_NE(text.find("14.5"), std::string::npos);            // 1.5 m behind y = 13
}

}  // namespace
}  // namespace hibre::barn
