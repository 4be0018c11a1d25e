// TurnCorner (wall_tasks.hpp): round the wall's end on the arc of
// turn_corner.hpp, the pan looking at the next face, until the line tracker
// holds a line along that face.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <hibre/turn_corner_t.hpp>

#include "servo/servo_module.hpp"
#include "servo/task_guard.hpp"
#include "servo/wall_request.hpp"
#include "servo/wall_task_base.hpp"

namespace hibre::servo {

namespace {

// A corner FollowWall saw this long ago at most still counts.
constexpr double kCornerMemoryS = 5.0;
// The next line must run along the next face within this angle (rad), and
// the arc have swept this share of the turn, before the task ends on it.
constexpr double kLineAngleTolerance = 0.35;
constexpr double kMinSweptShare = 0.8;
// A new sighting of the corner further than this from the planned one is another end.
constexpr double kCornerMoveMax = 0.5;
// The next line is at least this share of the radius away, on the turn's side.
constexpr double kMinLineDistanceShare = 0.5;

class TurnCorner : public LineTask<hibre::turn_corner_t> {
 public:
  explicit TurnCorner(WallIOPtr io) : LineTask(std::move(io), "TurnCorner") {}

  rt::Outcome start(rt::Context& ctx) override {
    const std::string problem = core_.start(ctx);
    if (!problem.empty()) return rt::Outcome::Error(rt::exc::kInvalidArgument, problem);
    try {
      task_ = make_turn_corner_task(input, core_.geometry());
    } catch (const std::exception& e) {
      return rt::Outcome::Error(rt::exc::kInvalidArgument, e.what());
    }
    core_.poster().side = to_string(task_.side);
    return rt::Outcome::Ok();
  }

 private:
  rt::Step period(rt::Context& ctx) override {
    const double elapsed = core_.elapsed(ctx);
    if (elapsed >= task_.timeout_s)
      return finish(ctx, "failed", rt::Step::Fail(kTimeout, "still turning after " + format(task_.timeout_s) + " s"));
    const std::string odometry = core_.read_odometry(ctx);
    if (!odometry.empty()) {
      if (elapsed < core_.io().s.acquire_s.get() && !planned_) {
        core_.drive(ctx, Eigen::Vector3d::Zero(), 1, 0);
        return rt::Step::Continue();
      }
      return finish(ctx, "failed", rt::Step::Fail(kNoOdometry, odometry));
    }
    const hibre::line_t* line = core_.usable_line(ctx, to_string(task_.side));
    if (!planned_) {
      // The tracker may show the end only in its next frames: wait for it up to acquire_s.
      const std::string why = plan(ctx, line);
      if (!why.empty() && elapsed < core_.io().s.acquire_s.get()) {
        core_.drive(ctx, Eigen::Vector3d::Zero(), 1, 0);
        return rt::Step::Continue();
      }
      if (!why.empty()) return finish(ctx, "failed", rt::Step::Fail(kNoCorner, why));
    }
    hibre::wall_state_t& p = core_.poster();
    // Nearer, the end is seen better: the latest sighting moves the corner.
    // Only the same wall's end counts: a line along the followed wall, an end
    // near the one planned (not the next face's far end, once it is tracked).
    if (line != nullptr && state_.phase == TurnPhase::approach) {
      const auto f = core_.floor_line({line->rho, line->theta}, line->frame_utime);
      const auto c = core_.corner_of(*line);
      if (f && c && std::abs(f->direction.dot(plan_.wall_dir)) > std::cos(kLineAngleTolerance) &&
          (*c - plan_.corner).norm() < kCornerMoveMax)
        plan_.corner = *c;
    }
    const TurnCommand c = turn_corner_step(plan_, task_.options, core_.geometry(), core_.pose().xyt,
                                           core_.pose().pan, state_);
    p.state = to_string(state_.phase);
    p.swept = state_.swept;
    p.lateral_error = c.lateral_error;
    p.heading_error = c.heading_error;
    p.pan_target = c.pan_target;
    p.corner_x = plan_.corner.x();
    p.corner_y = plan_.corner.y();
    if (state_.phase == TurnPhase::exit && exit_start_m_ < 0) exit_start_m_ = core_.covered_m();
    if (line != nullptr && state_.swept >= kMinSweptShare * task_.angle) {
      const ImageLine s{line->rho, line->theta};
      p.rho = s.rho;
      p.theta = s.theta;
      const auto f = core_.floor_line(s, line->frame_utime);
      // Along the next face, on the turn's side and not under the robot (the
      // followed face's line, still tracked, passes near the base at the
      // turn's half-way point of a U turn).
      const double sigma = task_.side == WallSide::left ? 1 : -1;
      if (f && std::abs(f->direction.dot(next_wall_direction(plan_))) > std::cos(kLineAngleTolerance) &&
          sigma * f->point.y() > kMinLineDistanceShare * task_.radius) {
        output.reason = "acquired";
        output.corner_seen = true;
        output.corner_x = plan_.corner.x();
        output.corner_y = plan_.corner.y();
        return finish(ctx, "done", rt::Step::Done());
      }
    }
    if (exit_start_m_ >= 0 && core_.covered_m() - exit_start_m_ > task_.exit_m)
      return finish(ctx, "failed",
                    rt::Step::Fail(kLineNotFound, "no line along the next face " + format(task_.exit_m) +
                                                      " m after the turn: " + core_.line_problem()));
    // The path's own weight in eq. 11, bounded by the clearance (as FollowWall's).
    core_.drive(ctx, c.twist, core_.io().s.mu_max.get(), 1);
    return rt::Step::Continue();
  }


 public:
  std::string state() const override { return planned_ ? to_string(state_.phase) : "acquiring"; }

 private:
  // The corner from the line seen now, else from the FollowWall that just
  // ended on it; the wall's direction likewise, else the heading.
  std::string plan(const rt::Context& ctx, const hibre::line_t* line) {
    const WallMemory& m = *core_.io().memory;
    const bool recent = static_cast<double>(ctx.now_utime() - m.utime) * 1e-6 <= kCornerMemoryS;
    std::optional<Eigen::Vector2d> corner = line ? core_.corner_of(*line) : std::nullopt;
    if (!corner && m.corner_seen && recent) corner = m.corner;
    if (!corner)
      return "no wall's end in view (the line tracker's end_visible) nor from a FollowWall in the last " +
             format(kCornerMemoryS) + " s";
    const double heading = core_.pose().xyt.z();
    Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
    if (m.direction_known && recent) dir = m.wall_direction;
    try {
      plan_ = plan_corner(heading, *corner, dir, task_.side, task_.radius, task_.angle);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    core_.poster().corner_seen = true;
    planned_ = true;
    return "";
  }

  TurnCornerTask task_;
  CornerPlan plan_;
  TurnState state_;
  bool planned_ = false;
  double exit_start_m_ = -1;
};

}  // namespace

void declare_turn_corner(rt::ModuleSpec& spec, const WallIOPtr& io) {
  spec.activity<TurnCorner>("TurnCorner",
                            "round the wall's end on an arc of radius_m, the pan on the next face (turn_corner_t); "
                            "DONE when the line along it is held",
                            [io] { return std::make_unique<TurnCorner>(io); })
      .interrupts(servo_tasks_but("TurnCorner"))
      .raises({kNoCorner, kLineNotFound, kLineLost, kNoOdometry, kTimeout});
}

}  // namespace hibre::servo
