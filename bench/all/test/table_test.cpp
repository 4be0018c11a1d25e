// bench all's table: sections combined, the Markdown rows, and the whole
// system's figures from a summary.json.
#include "all/table.hpp"

#include <gtest/gtest.h>

namespace hibre::bench {
namespace {

using nlohmann::json;

TEST(BenchAllTable, EveryFigureOfEverySectionIsARowWithItsAnchorAndRatio) {
  const json runtime = json::parse(R"({"benchmark": "runtime", "figures": [
      {"name": "request round trip p50", "value": 61.5, "unit": "us",
       "anchor": {"name": "raw LCM", "value": 50.0}, "ratio": 1.23, "target": "ratio <= 1.5"},
      {"name": "ticks | per second", "value": 4300, "unit": "ticks/s"}]})");
  const json combined = combine({{"runtime", runtime}, {"sim", json::object()}});
  ASSERT_EQ(combined["sections"].size(), 2u);
  EXPECT_EQ(combined["sections"][1]["figures"], json::array());
  const std::string md = to_markdown(combined, "t");
  EXPECT_NE(md.find("| runtime | request round trip p50 | 61.5 | us | 50 | raw LCM | 1.23 | ratio <= 1.5 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| runtime | ticks   per second | 4300 | ticks/s | - |  | - |  |"), std::string::npos) << md;
}

TEST(BenchAllTable, MissionFiguresComeFromTheSummary) {
  const json summary = json::parse(R"({"success": true, "real_time_factor": 21.5,
      "log": {"bytes_per_sim_s": 265000.0},
      "modules": [{"name": "sim", "peak_rss_mb": 14.2}, {"name": "base"}]})");
  const json f = mission_figures("fig14", summary);
  ASSERT_EQ(f.size(), 3u);  // base has no peak size: no row
  EXPECT_EQ(f[0]["name"], "fig14: real-time factor, lockstep");
  EXPECT_EQ(f[0]["target"], ">= 30");
  EXPECT_EQ(f[1]["value"], 265000.0);
  EXPECT_EQ(f[2]["name"], "fig14: peak resident size of sim");
  const json failed = mission_figures("fig05", json::parse(R"({"success": false, "real_time_factor": 3})"));
  EXPECT_EQ(failed[0]["name"], "fig05 (FAILED): real-time factor, lockstep");
  EXPECT_FALSE(failed[0].contains("target"));
}

}  // namespace
}  // namespace hibre::bench
