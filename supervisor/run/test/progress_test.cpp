// The progress line and the run folder's name.
#include "run/progress.hpp"

#include <gtest/gtest.h>

#include <set>

#include "run/run_paths.hpp"

namespace hibre::supervisor {
namespace {

TEST(Progress, TheLineShowsTheTaskTheSimulatedTimeAndTheRealTimeFactor) {
  Progress p;
  p.task = "side-2";
  p.task_index = 3;
  p.task_count = 8;
  p.attempt = 1;
  p.sim_s = 12.346;
  p.wall_s = 0.61;
  EXPECT_EQ(progress_line(p), "side-2 (3/8)  sim 12.35 s  wall 0.61 s  x20.2 real time");
  p.attempt = 2;
  p.note = "sick down";
  EXPECT_EQ(progress_line(p),
            "side-2 (3/8, attempt 2)  sim 12.35 s  wall 0.61 s  x20.2 real time  | sick down");
  const std::string cut = progress_line(p, 30);
  EXPECT_EQ(cut.size(), 30u);
  EXPECT_EQ(cut.substr(27), "...");
}

TEST(Progress, WithoutATaskOrASimulatorItSaysLess) {
  Progress p;
  p.phase = "starting";
  p.wall_s = 0.02;
  p.note = "waiting for sim";
  EXPECT_EQ(progress_line(p), "starting  wall 0.02 s  | waiting for sim");
}

TEST(Progress, RealTimeFactor) {
  EXPECT_DOUBLE_EQ(*real_time_factor(30.0, 1.5), 20.0);
  EXPECT_FALSE(real_time_factor(std::nullopt, 1.5));
  EXPECT_FALSE(real_time_factor(0.1, 0.001)) << "too short to say";
}

TEST(RunPaths, DefaultFolderIsRunsMissionTime) {
  std::tm t{};
  t.tm_year = 2024 - 1900;
  t.tm_mon = 2;
  t.tm_mday = 7;
  t.tm_hour = 9;
  t.tm_min = 5;
  t.tm_sec = 3;
  EXPECT_EQ(default_out_dir("/src/hibre", "drive-square", t),
            "/src/hibre/runs/drive-square-20240307-090503");
}

TEST(RunPaths, UniqueDirAddsANumber) {
  std::set<std::string> taken{"/r/a", "/r/a-2"};
  auto exists = [&](const std::string& d) { return taken.count(d) != 0; };
  EXPECT_EQ(unique_dir("/r/b", exists), "/r/b");
  EXPECT_EQ(unique_dir("/r/a", exists), "/r/a-3");
}

}  // namespace
}  // namespace hibre::supervisor
