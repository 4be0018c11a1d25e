// The driver's command arbitration on plain data: drives, stops, the
// watchdog, refusals. (The same behaviour through the module: base_module_test.)
#include "base/driver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robot/geometry_yaml.hpp"

namespace hibre::base {
namespace {

constexpr double kDt = 0.01;
constexpr int64_t kDtUs = 10000;

struct Bench {
  robot::Geometry g = robot::load_preset("hibre2bis");
  Driver d{g, 0.1};
  int64_t now = 0;
  double distance = 0, turned = 0;  // what the commands sent drive, integrated
  PeriodOutput period() {
    now += kDtUs;
    PeriodOutput out = d.period(now, kDt);
    const robot::BaseTwist t = robot::to_twist(g, out.motors);
    distance += t.v * kDt;
    turned += t.omega * kDt;
    return out;
  }
};

TEST(Driver, ADriveCoversVelocityTimesDurationBecauseTheRampDownMirrorsTheRampUp) {
  Bench b;
  const uint64_t token = b.d.start_drive({0.25, 0.3, 0, 2.0});
  int periods = 0;
  while (b.d.drive_status(token).phase != DrivePhase::Finished) {
    const auto out = b.period();
    EXPECT_EQ(out.source, CommandSource::Drive);
    ASSERT_LT(++periods, 1000);
  }
  EXPECT_NEAR(b.distance, 0.25 * 2.0, 1e-9);
  EXPECT_NEAR(b.turned, 0.3 * 2.0, 1e-9);
  EXPECT_TRUE(b.d.last_command().q_ri == 0 && b.d.last_command().q_le == 0);
  // 200 periods at speed, then the ramp down of the faster wheel (3.25 rad/s at 10 rad/s^2).
  EXPECT_EQ(periods, 200 + 33);
  b.d.end_drive(token);
  EXPECT_EQ(b.period().source, CommandSource::None);
}

TEST(Driver, DurationsAreRoundedToTheNearestWholeNumberOfPeriods) {
  // Half a period rounds down.
  const std::pair<double, int> cases[] = {{0.0, 0},    {0.004, 0},  {0.006, 1},
                                          {0.05, 5},   {0.0549, 5}, {0.0551, 6}};
  for (const auto& [duration, periods] : cases) {
    Bench b;
    ASSERT_TRUE(b.d.on_encoders({}));  // the pan angle is known: the pan may move
    const uint64_t token = b.d.start_drive({0.0, 0.0, 0.5, duration});
    int driven = 0;
    while (b.d.drive_status(token).phase != DrivePhase::Finished) {
      if (b.period().motors.q_pl != 0) ++driven;  // the pan has no ramp
      ASSERT_LT(driven, 100);
    }
    EXPECT_EQ(driven, periods) << "duration " << duration;
  }
}

TEST(Driver, StopEndsTheDriveWithARampedStop) {
  Bench b;
  const uint64_t token = b.d.start_drive({0.3, 0, 0, 10});
  for (int i = 0; i < 50; ++i) b.period();
  b.d.stop();
  EXPECT_EQ(b.d.drive_status(token).phase, DrivePhase::Cancelled);
  EXPECT_EQ(b.d.drive_status(token).reason, "stopped");
  b.d.end_drive(token);
  const auto out = b.period();
  EXPECT_NEAR(out.motors.q_ri, 3.0 - 0.1, 1e-12);
  EXPECT_EQ(out.source, CommandSource::None);
}

TEST(Driver, StopDropsTheInputCommandUntilANewerOne) {
  Bench b;
  b.d.on_command({2, 2, 0}, b.now + kDtUs);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(b.period().source, CommandSource::Input);
  b.d.stop();
  // The command is only 50 ms old, yet the base stops, ramped.
  const auto out = b.period();
  EXPECT_EQ(out.source, CommandSource::None);
  EXPECT_FALSE(out.watchdog_tripped);
  EXPECT_NEAR(out.motors.q_ri, 0.4, 1e-12);
  b.d.on_command({1, 1, 0}, b.now + kDtUs);
  EXPECT_EQ(b.period().source, CommandSource::Input);
}

TEST(Driver, DisableIsImmediateAndRefusesDrives) {
  Bench b;
  const uint64_t token = b.d.start_drive({0.5, 0, 0, 10});
  for (int i = 0; i < 100; ++i) b.period();
  ASSERT_GT(b.d.last_command().q_ri, 4);
  b.d.disable();
  EXPECT_EQ(b.d.drive_status(token).reason, "disabled");
  const auto out = b.period();
  EXPECT_EQ(out.motors.q_ri, 0);
  EXPECT_EQ(out.motors.q_le, 0);
  auto refusal = b.d.check_drive({0.1, 0, 0, 1});
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->kind, Refusal::Kind::Disabled);
  b.d.on_command({3, 3, 0}, b.now);
  EXPECT_EQ(b.period().motors.q_ri, 0);  // disabled: zero whatever comes
  b.d.enable();
  EXPECT_NEAR(b.period().motors.q_ri, 0.1, 1e-12);  // that command is fresh: it drives, ramped
}

TEST(Driver, AbortedDriveStopsRampedAndAReplacedOneSaysSo) {
  Bench b;
  const uint64_t first = b.d.start_drive({0.5, 0, 0, 10});
  for (int i = 0; i < 100; ++i) b.period();
  const uint64_t second = b.d.start_drive({0.2, 0, 0, 10});
  EXPECT_EQ(b.d.drive_status(first).reason, "replaced");
  b.d.end_drive(first);  // the runtime stops the interrupted one: no effect on the new one
  EXPECT_EQ(b.d.drive_status(second).phase, DrivePhase::Driving);
  for (int i = 0; i < 100; ++i) b.period();
  EXPECT_NEAR(b.d.last_command().q_ri, 2.0, 1e-12);
  b.d.end_drive(second);  // aborted while driving
  const auto out = b.period();
  EXPECT_NEAR(out.motors.q_ri, 1.9, 1e-12);
  EXPECT_EQ(out.source, CommandSource::None);
}

TEST(Driver, WatchdogStopsAStaleCommand) {
  Bench b;
  b.d.on_command({1, 1, 0}, b.now + kDtUs);  // seen at the first period
  int driven = 0;
  for (int i = 0; i < 30; ++i) {
    const auto out = b.period();
    if (out.source == CommandSource::Input) {
      ++driven;
      EXPECT_FALSE(out.watchdog_tripped);
    } else {
      EXPECT_TRUE(out.watchdog_tripped);
    }
  }
  EXPECT_EQ(driven, 10);  // ages 0, 10, ..., 90 ms
  EXPECT_TRUE(b.d.last_command().q_ri == 0);
}

TEST(Driver, RefusesDrivesBeyondTheLimitsOrNotFinite) {
  Bench b;
  // hibre2bis: 6 rad/s wheels, r = 0.1, DY = 0.25: 0.6 m/s straight, 2.4 rad/s on the spot.
  EXPECT_FALSE(b.d.check_drive({0.6, 0, 0, 1}));
  EXPECT_EQ(b.d.check_drive({0.61, 0, 0, 1})->kind, Refusal::Kind::Limit);
  EXPECT_EQ(b.d.check_drive({0.0, 2.5, 0, 1})->kind, Refusal::Kind::Limit);
  EXPECT_EQ(b.d.check_drive({0.5, 1.0, 0, 1})->kind, Refusal::Kind::Limit);  // 7 rad/s outside wheel
  EXPECT_EQ(b.d.check_drive({0, 0, 1.3, 1})->kind, Refusal::Kind::Limit);
  EXPECT_EQ(b.d.check_drive({0, 0, 0, -1})->kind, Refusal::Kind::Invalid);
  EXPECT_EQ(b.d.check_drive({std::nan(""), 0, 0, 1})->kind, Refusal::Kind::Invalid);
  EXPECT_EQ(b.d.check_drive({0, 0, 0, std::numeric_limits<double>::infinity()})->kind,
            Refusal::Kind::Invalid);
  EXPECT_THROW(b.d.start_drive({1, 0, 0, 1}), std::invalid_argument);
}

TEST(Driver, BadInputsAreIgnored) {
  Bench b;
  EXPECT_FALSE(b.d.on_command({std::nan(""), 0, 0}, 0));
  EXPECT_FALSE(b.d.on_encoders({0, 0, std::numeric_limits<double>::infinity(), 0, 0, 0}));
  EXPECT_FALSE(b.d.encoders());
  EXPECT_EQ(b.period().source, CommandSource::None);
  EXPECT_THROW(b.d.set_watchdog(0), std::invalid_argument);
  Limits l = b.d.limits();
  l.wheel_speed_max = 100;
  EXPECT_THROW(b.d.set_limits(l), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::base
