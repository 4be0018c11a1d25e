// The scan filter: invalid readings (NaN, inf, <= 0, short, long) flagged in
// place, sweeps of the wrong size or angles refused whole, never a crash.
#include "sick/scan_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace hibre::sick {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();

// A LMS200-like sweep: 361 beams, -90 to +90 degrees, 8 m.
struct Sweep {
  float angle_min = static_cast<float>(-M_PI / 2);
  float angle_increment = static_cast<float>(M_PI / 360);
  float range_max = 8.0f;
  std::vector<float> ranges = std::vector<float>(361, 2.0f);
  int n() const { return static_cast<int>(ranges.size()); }
};

std::optional<std::string> run(ScanFilter& f, const Sweep& s, Scan& out) {
  return f.filter(s.angle_min, s.angle_increment, s.range_max, s.n(), s.ranges, out);
}

TEST(ScanFilter, ACleanSweepPassesUnchanged) {
  ScanFilter f(FilterConfig{});
  Sweep s;
  for (size_t i = 0; i < s.ranges.size(); ++i) s.ranges[i] = 0.1f + 0.02f * static_cast<float>(i);
  Scan out;
  ASSERT_FALSE(run(f, s, out));
  EXPECT_EQ(out.ranges, s.ranges);
  EXPECT_EQ(out.valid, std::vector<int8_t>(361, 1));
  EXPECT_EQ(out.n_invalid, 0);
  EXPECT_EQ(out.angle_min, s.angle_min);
  EXPECT_EQ(out.angle_increment, s.angle_increment);
  EXPECT_EQ(out.range_max, 8.0f);
}

TEST(ScanFilter, InvalidReadingsAreFlaggedInPlaceWithRangeZero) {
  FilterConfig c;
  c.range_min = 0.05;
  ScanFilter f(c);
  Sweep s;
  struct Case {
    size_t beam;
    float range;
    bool valid;
  };
  const Case cases[] = {
      {0, kNaN, false},   {1, kInf, false},     {2, -kInf, false}, {3, 0.0f, false},
      {4, -1.0f, false},  {5, 0.01f, false},    {6, 8.5f, false},  {7, 8.0f, true},  // range_max: "nothing"
      {8, 0.05f, true},   {360, 1e30f, false},  {180, 3.0f, true},
  };
  for (const auto& k : cases) s.ranges[k.beam] = k.range;
  Scan out;
  ASSERT_FALSE(run(f, s, out));
  int invalid = 0;
  for (const auto& k : cases) {
    EXPECT_EQ(out.valid[k.beam], k.valid ? 1 : 0) << "beam " << k.beam << " range " << k.range;
    EXPECT_EQ(out.ranges[k.beam], k.valid ? k.range : 0.0f) << "beam " << k.beam;
    invalid += k.valid ? 0 : 1;
  }
  EXPECT_EQ(out.n_invalid, invalid);
  EXPECT_EQ(out.ranges[100], 2.0f);  // the others untouched
  const FilterCounts& n = f.counts();
  EXPECT_EQ(n.nan, 1);
  EXPECT_EQ(n.inf, 2);
  EXPECT_EQ(n.nonpositive, 2);
  EXPECT_EQ(n.too_short, 1);
  EXPECT_EQ(n.too_long, 2);
  EXPECT_EQ(n.readings, 361);
}

TEST(ScanFilter, AConfiguredRangeMaxBelowTheLasersCapsTheScan) {
  FilterConfig c;
  c.range_max = 5.0;
  ScanFilter f(c);
  Sweep s;
  s.ranges[10] = 5.5f;
  s.ranges[11] = 5.0f;
  Scan out;
  ASSERT_FALSE(run(f, s, out));
  EXPECT_EQ(out.range_max, 5.0f);
  EXPECT_EQ(out.valid[10], 0);
  EXPECT_EQ(out.valid[11], 1);
  // One above the laser's own does not extend it.
  c.range_max = 20;
  f.set_config(c);
  s.ranges[10] = 9.0f;
  ASSERT_FALSE(run(f, s, out));
  EXPECT_EQ(out.range_max, 8.0f);
  EXPECT_EQ(out.valid[10], 0);
}

TEST(ScanFilter, SweepsOfTheWrongSizeAreRefusedWhole) {
  ScanFilter f(FilterConfig{});
  Scan out;
  Sweep good;
  ASSERT_FALSE(run(f, good, out));
  const Scan before = out;
  Sweep s;
  s.ranges.resize(360);
  s.angle_increment = static_cast<float>(M_PI / 359);
  auto why = run(f, s, out);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("size"), std::string::npos) << *why;
  EXPECT_EQ(out.ranges, before.ranges);  // unchanged
  // n that is not the number of ranges.
  why = f.filter(good.angle_min, good.angle_increment, good.range_max, 362, good.ranges, out);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("size"), std::string::npos) << *why;
  EXPECT_TRUE(f.filter(good.angle_min, good.angle_increment, good.range_max, -1, good.ranges, out));
  // Empty.
  Sweep empty;
  empty.ranges.clear();
  EXPECT_TRUE(run(f, empty, out));
  EXPECT_EQ(f.counts().sweeps, 5);
  EXPECT_EQ(f.counts().refused, 4);
  EXPECT_NE(f.last_refusal().find("size"), std::string::npos);
}

TEST(ScanFilter, AnySizeWhenBeamsAndFovAreZero) {
  FilterConfig c;
  c.beams = 0;
  c.fov = 0;
  ScanFilter f(c);
  Sweep s;
  s.ranges.assign(181, 1.0f);
  s.angle_increment = static_cast<float>(M_PI / 180);
  Scan out;
  EXPECT_FALSE(run(f, s, out));
  EXPECT_EQ(out.ranges.size(), 181u);
  s.ranges.clear();
  EXPECT_TRUE(run(f, s, out));  // but never empty
}

TEST(ScanFilter, SweepsWithBadAnglesOrRangeMaxAreRefusedWhole) {
  ScanFilter f(FilterConfig{});
  Scan out;
  auto refused = [&](const Sweep& s, const char* word) {
    auto why = run(f, s, out);
    if (!why) return ::testing::AssertionFailure() << "accepted";
    if (why->find(word) == std::string::npos) return ::testing::AssertionFailure() << *why;
    return ::testing::AssertionSuccess();
  };
  Sweep s;
  s.angle_min = kNaN;
  EXPECT_TRUE(refused(s, "angles"));
  s = Sweep{};
  s.angle_increment = kInf;
  EXPECT_TRUE(refused(s, "angles"));
  s.angle_increment = 0;
  EXPECT_TRUE(refused(s, "angles"));
  s.angle_increment = static_cast<float>(-M_PI / 360);
  EXPECT_TRUE(refused(s, "angles"));
  s = Sweep{};
  s.angle_increment = static_cast<float>(M_PI / 180);  // 1 degree steps: 360 degrees
  EXPECT_TRUE(refused(s, "angles"));
  s = Sweep{};
  s.angle_min = -2.0f;  // -115 to +65 degrees: the right span, within +-pi: fine
  EXPECT_FALSE(run(f, s, out));
  s.angle_min = -3.5f;  // starts behind the robot, beyond -pi
  EXPECT_TRUE(refused(s, "pi"));
  s = Sweep{};
  s.angle_increment = static_cast<float>(M_PI / 400);  // 160 degrees, not the 180 expected
  EXPECT_TRUE(refused(s, "fov"));
  s = Sweep{};
  s.range_max = kNaN;
  EXPECT_TRUE(refused(s, "range_max"));
  s.range_max = 0;
  EXPECT_TRUE(refused(s, "range_max"));
}

TEST(ScanFilter, ConfigurationIsValidated) {
  auto bad = [](FilterConfig c, const char* field) {
    try {
      ScanFilter f(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  FilterConfig c;
  c.range_min = -1;
  EXPECT_TRUE(bad(c, "range_min"));
  c = {};
  c.range_max = 0.01;  // below range_min
  EXPECT_TRUE(bad(c, "range_max"));
  c = {};
  c.beams = -3;
  EXPECT_TRUE(bad(c, "beams"));
  c = {};
  c.fov = 7;
  EXPECT_TRUE(bad(c, "fov"));
  c = {};
  c.range_min = std::nan("");
  EXPECT_TRUE(bad(c, "range_min"));
}

// Random sweeps with arbitrary bit patterns: never a crash, and every output
// agrees with a reading-by-reading oracle written independently.
TEST(ScanFilter, ArbitraryBitPatternsNeverBreakIt) {
  FilterConfig c;
  c.beams = 0;
  c.fov = 0;
  ScanFilter f(c);
  std::mt19937 rng(7);
  std::uniform_int_distribution<uint32_t> bits;
  std::uniform_int_distribution<int> size(0, 400);
  Scan out;
  int accepted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Sweep s;
    s.ranges.resize(static_cast<size_t>(size(rng)));
    for (auto& r : s.ranges) {
      if (rng() % 2) {
        const uint32_t b = bits(rng);
        std::memcpy(&r, &b, sizeof r);
      } else {
        r = static_cast<float>(rng() % 1000) / 100.0f - 1.0f;  // -1 .. 9 m
      }
    }
    if (trial % 3 == 0) {
      const uint32_t b = bits(rng);
      std::memcpy(&s.angle_increment, &b, sizeof b);
    } else {
      s.angle_increment = static_cast<float>(M_PI / std::max<size_t>(1, s.ranges.size()));
    }
    if (run(f, s, out)) continue;
    ++accepted;
    ASSERT_EQ(out.ranges.size(), s.ranges.size());
    int invalid = 0;
    for (size_t i = 0; i < s.ranges.size(); ++i) {
      const double r = s.ranges[i];
      const bool ok = r == r && r > 0 && r >= 0.05f && r <= 8.0 && r != HUGE_VAL;
      ASSERT_EQ(out.valid[i] == 1, ok) << "range " << r;
      ASSERT_EQ(out.ranges[i], ok ? s.ranges[i] : 0.0f);
      invalid += ok ? 0 : 1;
    }
    ASSERT_EQ(out.n_invalid, invalid);
  }
  EXPECT_GT(accepted, 100);
  EXPECT_EQ(f.counts().sweeps, 300);
}

}  // namespace
}  // namespace hibre::sick
