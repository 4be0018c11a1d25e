#include "sick/sick_module.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <hibre/empty_t.hpp>
#include <hibre/rate_t.hpp>
#include <hibre/scan_t.hpp>
#include <hibre/text_t.hpp>

#include "runtime/context.hpp"
#include "sick/scan_filter.hpp"

namespace hibre::sick {

namespace {

constexpr double kPeriodS = 0.025;
constexpr double kMaxRateHz = 1 / kPeriodS;  // one scan per period at most
constexpr double kMinRateHz = 1e-3;          // one scan in 1000 s
constexpr int64_t kNever = INT64_MIN / 4;    // no publication yet: the next sweep goes out

// The module's state. The filter is configured from the parameters by
// configure(), when they change.
struct State {
  ScanFilter filter{FilterConfig{}};
  std::string config_error;  // a combination of parameters the filter refused (the last one)
  bool publishing = true;
  Scan scan;                  // the latest accepted sweep, filtered
  int64_t scan_laser_utime = 0;
  bool scan_pending = false;  // accepted but not published yet
  int64_t published = 0;
  int64_t published_utime = kNever;  // module time of the last publication
};
State& sick(rt::Context& ctx) { return ctx.state<State>(); }

// The handles of what make_spec() declares.
struct Ports {
  rt::Param<double> range_min, range_max;
  rt::Param<int64_t> beams;
  rt::Param<double> fov, rate_hz;
  rt::Poster<hibre::scan_t> scan;
  rt::Input<hibre::hw_laser_t> laser;
};

void configure(rt::Context& ctx, const Ports& io) {
  State& st = sick(ctx);
  FilterConfig c;
  c.range_min = io.range_min.get();
  c.range_max = io.range_max.get();
  c.beams = static_cast<int>(io.beams.get());
  c.fov = io.fov.get();
  try {
    st.filter.set_config(c);
    st.config_error.clear();
  } catch (const std::invalid_argument& e) {
    // Each parameter was validated alone; together they may still clash
    // (range_max <= range_min). Keep the last good configuration, and say so.
    st.config_error = e.what();
  }
}

// Periods between two publications: the rate is rounded down to 40/k Hz, so
// that "at most rate_hz" holds whatever the clock's jitter.
int64_t periods_per_scan(double rate_hz, double period_s) {
  return std::max<int64_t>(1, static_cast<int64_t>(std::ceil(1 / (rate_hz * period_s) - 1e-9)));
}

// The least time between two publications. The rate counts in time, not in
// steps: a sweep triggers a step of its own (ModuleSpec::trigger), so on the
// wall clock steps come more often than periods. Half a period of slack
// absorbs the sweeps' jitter; in lockstep, where steps are whole periods
// apart, this is "k periods since the last publication", as before.
int64_t min_gap_us(const Ports& io, const rt::Context& ctx) {
  const auto period_us = static_cast<int64_t>(std::llround(ctx.period_s() * 1e6));
  return periods_per_scan(io.rate_hz.get(), ctx.period_s()) * period_us - period_us / 2;
}

void publish(const Ports& io, State& st, int64_t now_utime) {
  hibre::scan_t s{};
  s.laser_utime = st.scan_laser_utime;
  s.angle_min = st.scan.angle_min;
  s.angle_increment = st.scan.angle_increment;
  s.range_max = st.scan.range_max;
  s.n = static_cast<int16_t>(st.scan.ranges.size());
  s.ranges = st.scan.ranges;
  s.valid = st.scan.valid;
  s.n_invalid = static_cast<int16_t>(st.scan.n_invalid);
  io.scan.publish(s);
  ++st.published;
  st.published_utime = now_utime;
  st.scan_pending = false;
}

void every_period(rt::Context& ctx, const Ports& io) {
  State& st = sick(ctx);
  // Taken even when not publishing, so that Start does not publish a stale sweep.
  if (const hibre::hw_laser_t* raw = io.laser.take_new(); raw && st.publishing) {
    if (!st.filter.filter(raw->angle_min, raw->angle_increment, raw->range_max, raw->n, raw->ranges,
                          st.scan)) {
      st.scan_laser_utime = raw->utime;
      st.scan_pending = true;
    }
  }
  // The rate in time, not in steps: a sweep triggers a step of its own.
  if (st.publishing && st.scan_pending && ctx.now_utime() - st.published_utime >= min_gap_us(io, ctx))
    publish(io, st, ctx.now_utime());
}

nlohmann::json statistics(const State& st, const Ports& io) {
  const double rate_hz = io.rate_hz.get();
  const FilterCounts& c = st.filter.counts();
  return {{"publishing", st.publishing},
          {"rate_hz", rate_hz},
          {"published_rate_hz", 1 / (kPeriodS * static_cast<double>(periods_per_scan(rate_hz, kPeriodS)))},
          {"sweeps", c.sweeps},
          {"missed", io.laser.skipped()},
          {"refused", c.refused},
          {"last_refusal", st.filter.last_refusal()},
          {"published", st.published},
          {"readings", c.readings},
          {"invalid", {{"nan", c.nan},
                       {"inf", c.inf},
                       {"nonpositive", c.nonpositive},
                       {"below_range_min", c.too_short},
                       {"beyond_range_max", c.too_long}}},
          {"config_error", st.config_error}};
}

using Empty = hibre::empty_t;

}  // namespace

rt::ModuleSpec make_spec() {
  rt::ModuleSpec spec("sick",
                      "the laser driver: each raw sweep validated (NaN, inf, <= 0, below range_min, "
                      "beyond range_max: flagged invalid with range 0; a sweep of the wrong size or "
                      "angles refused whole), published as the scan poster");
  spec.state(std::make_shared<State>()).period(kPeriodS);
  namespace v = rt::validators;
  auto io = std::make_shared<const Ports>(Ports{
      spec.param<double>("range_min", 0.05, "readings below are invalid (m)", v::in_range(0, 100)),
      spec.param<double>("range_max", 0.0, "readings beyond are invalid (m); 0: the sweep's own range_max",
                         v::in_range(0, 1000)),
      spec.param<int64_t>("beams", 361, "readings a sweep must have (0: any); 361 for 180 degrees at 0.5 degree",
                          v::in_range(0, kMaxBeams)),
      spec.param<double>("fov", M_PI, "span a sweep must have, first to last beam (rad; 0: any)",
                         v::in_range(0, 2 * M_PI)),
      spec.param<double>("rate_hz", kMaxRateHz, "publish at most this often (Hz; rounded down to 40/k, k whole)",
                         v::in_range(kMinRateHz, kMaxRateHz)),
      spec.poster<hibre::scan_t>("scan", "the latest validated sweep, when a new one came"),
      spec.input<hibre::hw_laser_t>("laser", kDefaultLaserChannel, "raw sweeps (hardware)"),
  });
  // A sweep is filtered and published when it comes, not at the next period.
  spec.trigger(io->laser);
  spec.on_parameters([io](rt::Context& ctx) { configure(ctx, *io); });
  spec.function<Empty, Empty>("Start", "publish scans (the default)",
                              [](rt::Context& ctx, const Empty&, Empty&) {
                                State& s = sick(ctx);
                                if (!s.publishing) s.published_utime = kNever;
                                s.publishing = true;
                                return rt::Outcome::Ok();
                              });
  spec.function<Empty, Empty>("Stop", "stop publishing scans (sweeps are ignored until Start)",
                              [](rt::Context& ctx, const Empty&, Empty&) {
                                State& s = sick(ctx);
                                s.publishing = false;
                                s.scan_pending = false;
                                return rt::Outcome::Ok();
                              });
  spec.function<hibre::rate_t, Empty>(
      "SetRate", "publish at most hz scans per second (0 < hz <= 40, rounded down to 40/k)",
      [io](rt::Context&, const hibre::rate_t& in, Empty&) {
        // The service's own range is the parameter's, so that its message,
        // not the parameter's, says what is wrong (1e-300 is > 0 but no rate).
        if (!std::isfinite(in.hz) || !(in.hz >= kMinRateHz) || in.hz > kMaxRateHz)
          return rt::Outcome::Error(
              rt::exc::kInvalidArgument,
              fmt::format("hz must be finite, >= {:g} and <= {:g} (one scan per period), got {:g}",
                          kMinRateHz, kMaxRateHz, in.hz));
        if (auto err = io->rate_hz.set(in.hz))
          return rt::Outcome::Error(rt::exc::kInvalidArgument, *err);
        return rt::Outcome::Ok();
      });
  spec.function<Empty, hibre::text_t>(
      "Statistics", "sweeps seen, missed, refused (and why, the last), published; invalid readings by cause",
      [io](rt::Context& ctx, const Empty&, hibre::text_t& out) {
        out.text = statistics(sick(ctx), *io).dump();
        return rt::Outcome::Ok();
      });
  spec.every_period([io](rt::Context& ctx) { every_period(ctx, *io); });
  return spec;
}

}  // namespace hibre::sick
