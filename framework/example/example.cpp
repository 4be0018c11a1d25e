#include "example/example.hpp"

#include <cmath>
#include <memory>

#include <hibre/empty_t.hpp>
#include <hibre/example_move_t.hpp>
#include <hibre/example_wait_t.hpp>
#include <hibre/text_t.hpp>

#include "runtime/context.hpp"

namespace hibre::example {

bool step_toward(Point& p, double target, double speed, double dt) {
  const double gap = target - p.position;
  const double max_step = speed * dt;
  if (std::abs(gap) <= max_step * (1 + 1e-9)) {  // sums of steps are not exact
    p.position = target;
    p.velocity = 0;
    return true;
  }
  p.velocity = std::copysign(speed, gap);
  p.position += p.velocity * dt;
  return false;
}

namespace {

// The module's state, shared by its codels.
struct State {
  Point point;
  double target = 0;
};
State& line(rt::Context& ctx) { return ctx.state<State>(); }

// The handles of what make_spec() declares, given to the codels.
struct Ports {
  rt::Param<double> speed_limit;
  rt::Param<double> max_target;
  rt::Poster<hibre::example_state_t> state;
  rt::Output<hibre::example_state_t> halted;
  rt::Input<hibre::example_state_t> upstream;
};

void fill(rt::Context& ctx, const Ports& io, hibre::example_state_t& s) {
  s.header.source = ctx.module();
  s.header.utime = ctx.now_utime();
  s.position = line(ctx).point.position;
  s.velocity = line(ctx).point.velocity;
  s.target = line(ctx).target;
  if (const auto* up = io.upstream.latest()) {
    s.upstream_position = up->position;
    s.upstream_sequence = up->header.sequence;
  }
}

class MoveTo : public rt::Activity<hibre::example_move_t, hibre::example_state_t> {
 public:
  explicit MoveTo(std::shared_ptr<const Ports> io) : io_(std::move(io)) {}
  rt::Outcome start(rt::Context& ctx) override {
    if (!std::isfinite(input.target) || !std::isfinite(input.speed))
      return rt::Outcome::Error(rt::exc::kInvalidArgument, "target and speed must be finite");
    if (!(input.speed > 0) || input.speed > io_->speed_limit.get())
      return rt::Outcome::Error(rt::exc::kInvalidArgument,
                                "speed must be in (0, speed_limit = " +
                                    std::to_string(io_->speed_limit.get()) + "]");
    if (std::abs(input.target) > io_->max_target.get())
      return rt::Outcome::Error("too_far", "target " + std::to_string(input.target) +
                                               " is beyond max_target");
    line(ctx).target = input.target;
    return rt::Outcome::Ok();
  }
  rt::Step step(rt::Context& ctx) override {
    if (!step_toward(line(ctx).point, input.target, input.speed, ctx.period_s()))
      return rt::Step::Continue();
    fill(ctx, *io_, output);
    return rt::Step::Done();
  }
  void stop(rt::Context& ctx) override { line(ctx).point.velocity = 0; }
  std::string state() const override { return "moving"; }

 private:
  std::shared_ptr<const Ports> io_;
};

class Wait : public rt::Activity<hibre::example_wait_t, hibre::empty_t> {
 public:
  rt::Outcome start(rt::Context&) override {
    if (!(input.duration_s >= 0) || !std::isfinite(input.duration_s))
      return rt::Outcome::Error(rt::exc::kInvalidArgument, "duration_s must be finite and >= 0");
    return rt::Outcome::Ok();
  }
  rt::Step step(rt::Context& ctx) override {
    elapsed_ += ctx.period_s();
    return elapsed_ + 1e-9 >= input.duration_s ? rt::Step::Done() : rt::Step::Continue();
  }
  std::string state() const override { return "waiting"; }

 private:
  double elapsed_ = 0;
};


}  // namespace

rt::ModuleSpec make_spec() {
  rt::ModuleSpec spec("example", "a point moving on a line: the runtime's example module");
  spec.state(std::make_shared<State>());
  spec.period(0.01);
  auto io = std::make_shared<const Ports>(Ports{
      spec.param<double>("speed_limit", 2.0, "highest speed MoveTo accepts (m/s)",
                         rt::validators::in_range(1e-6, 100)),
      spec.param<double>("max_target", 100.0, "farthest target MoveTo accepts (m)",
                         rt::validators::positive()),
      spec.poster<hibre::example_state_t>("state", "position, velocity and target, every period"),
      spec.output<hibre::example_state_t>("halted", "HIBRE_EXAMPLE/halted",
                                          "the state where Halt stopped the point"),
      spec.input<hibre::example_state_t>("upstream", "HIBRE/upstream/state",
                                         "another module's state, copied into ours (for lockstep tests)"),
  });
  spec.exception("too_far", "the target is beyond max_target");
  spec.function<hibre::empty_t, hibre::example_state_t>(
      "GetState", "the current state",
      [io](rt::Context& ctx, const hibre::empty_t&, hibre::example_state_t& out) {
        fill(ctx, *io, out);
        return rt::Outcome::Ok();
      });
  spec.function<hibre::text_t, hibre::text_t>(
      "Echo", "answers its input (for round-trip benchmarks)",
      [](rt::Context&, const hibre::text_t& in, hibre::text_t& out) {
        out = in;
        return rt::Outcome::Ok();
      });
  spec.function<hibre::empty_t, hibre::empty_t>("Reset", "back to position 0 (refused while moving)",
                                                [](rt::Context& ctx, const hibre::empty_t&, hibre::empty_t&) {
                                                  if (line(ctx).point.velocity != 0)
                                                    return rt::Outcome::Error(
                                                        rt::exc::kInvalidArgument,
                                                        "cannot reset while moving");
                                                  line(ctx) = State{};
                                                  return rt::Outcome::Ok();
                                                });
  spec.function<hibre::empty_t, hibre::example_state_t>(
        "Halt", "stop any motion now; sends the state where it stopped on the `halted` output",
        [io](rt::Context& ctx, const hibre::empty_t&, hibre::example_state_t& out) {
          line(ctx).point.velocity = 0;
          fill(ctx, *io, out);
          io->halted.send(out);
          return rt::Outcome::Ok();
        })
      .interrupts({"MoveTo", "Wait"});
  spec.activity<MoveTo>("MoveTo", "move to a target at a speed; DONE when reached",
                        [io] { return std::make_unique<MoveTo>(io); })
      .interrupts({"Wait"})
      .raises({"too_far"});
  spec.activity<Wait>("Wait", "wait for a duration (periods of the module's clock)");
  spec.every_period([io](rt::Context& ctx) {
    hibre::example_state_t s{};
    fill(ctx, *io, s);
    io->state.publish(s);
  });
  return spec;
}

}  // namespace hibre::example
