// FollowWall (wall_tasks.hpp): the follow-wall law (wall_law.hpp) on the line
// tracker's poster, every period, until the corner or the distance.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <hibre/follow_wall_t.hpp>

#include "servo/servo_module.hpp"
#include "servo/task_guard.hpp"
#include "servo/wall_request.hpp"
#include "servo/wall_task_base.hpp"

namespace hibre::servo {

namespace {

class FollowWall : public LineTask<hibre::follow_wall_t> {
 public:
  explicit FollowWall(WallIOPtr io) : LineTask(std::move(io), "FollowWall") {}

  rt::Outcome start(rt::Context& ctx) override {
    try {
      task_ = make_follow_wall_task(input);
    } catch (const std::exception& e) {
      return rt::Outcome::Error(rt::exc::kInvalidArgument, e.what());
    }
    const std::string problem = core_.start(ctx);
    if (!problem.empty()) return rt::Outcome::Error(rt::exc::kInvalidArgument, problem);
    try {
      s_star_ = wall_line_goal(core_.geometry(), task_.side, task_.wall_distance, task_.pan);
    } catch (const std::invalid_argument& e) {
      return rt::Outcome::Error(rt::exc::kInvalidArgument, std::string("FollowWall: no goal line: ") + e.what());
    }
    hibre::wall_state_t& p = core_.poster();
    p.side = to_string(task_.side);
    p.rho_star = s_star_.rho;
    p.theta_star = s_star_.theta;
    return rt::Outcome::Ok();
  }

 private:
  rt::Step period(rt::Context& ctx) override {
    const double elapsed = core_.elapsed(ctx);
    if (elapsed >= task_.timeout_s)
      return finish(ctx, "failed", rt::Step::Fail(kTimeout, "still following after " + format(task_.timeout_s) +
                                                                " s, " + format(core_.covered_m()) + " m covered"));
    const std::string odometry = core_.read_odometry(ctx);
    const hibre::line_t* line = core_.usable_line(ctx, to_string(task_.side));
    if (!following_) {
      switch (acquire(line ? "" : core_.line_problem(), odometry, elapsed, core_.io().s.acquire_s.get())) {
        case Acquisition::Servo:
          following_ = true;
          follow_start_s_ = elapsed;
          break;
        case Acquisition::NoOdometry: return finish(ctx, "failed", rt::Step::Fail(kNoOdometry, odometry));
        case Acquisition::FeaturesLost:
          return finish(ctx, "failed", rt::Step::Fail(kLineLost, "no line: " + core_.line_problem()));
        case Acquisition::Wait:
          core_.drive(ctx, Eigen::Vector3d::Zero(), 1, 0);
          return rt::Step::Continue();
      }
    }
    if (!odometry.empty()) return finish(ctx, "failed", rt::Step::Fail(kNoOdometry, odometry));
    hibre::wall_state_t& p = core_.poster();
    if (line != nullptr) {
      last_line_s_ = elapsed;
      const ImageLine s = same_line_nearest({line->rho, line->theta}, s_star_);
      p.rho = s.rho;
      p.theta = s.theta;
      const auto floor = core_.floor_line(s, line->frame_utime);
      if (floor) {
        core_.io().memory->direction_known = true;
        core_.io().memory->wall_direction = floor->direction;
      }
      FollowWallInput in;
      in.s = s;
      in.s_star = s_star_;
      in.pan = core_.pose().pan;
      in.speed = task_.speed;
      in.lambda = task_.lambda;
      in.pan_rate_max = core_.geometry().pan_rate_max;
      // What the wheels leave for the rotation at v*, with a margin.
      const robot::Geometry& g = core_.geometry();
      in.omega_max = std::max(0.05, (0.9 * g.wheel_speed_max * g.wheel_radius - task_.speed) / g.half_axle);
      const FollowWallOutput out = follow_wall_law(g, in);
      p.e[0] = out.error(0);
      p.e[1] = out.error(1);
      p.inverse_condition = out.inverse_condition;
      if (out.singular)
        return finish(ctx, "failed", rt::Step::Fail(kSingular, "L J_2 is singular: sigma_min / sigma_max = " +
                                                                   format(out.inverse_condition)));
      twist_ = out.twist;
      if (task_.until == WallUntil::corner) {
        const auto corner = core_.corner_of(*line);
        // Only a corner ahead of the base counts (an end behind is the start
        // of the wall), and only within corner_ahead_m: the tracker sees an
        // end from far away, and the wall is followed best up to near it.
        const double heading = core_.pose().xyt.z();
        const double ahead = corner ? (*corner - core_.pose().xyt.head<2>())
                                          .dot(Eigen::Vector2d(std::cos(heading), std::sin(heading)))
                                    : -1;
        if (corner && ahead > 0 && (task_.corner_ahead <= 0 || ahead <= task_.corner_ahead)) {
          WallMemory& m = *core_.io().memory;
          m.corner_seen = true;
          m.corner = *corner;
          m.utime = ctx.now_utime();
          p.corner_seen = true;
          p.corner_x = corner->x();
          p.corner_y = corner->y();
          output.reason = "corner";
          output.corner_seen = true;
          output.corner_x = corner->x();
          output.corner_y = corner->y();
          return finish(ctx, "done", rt::Step::Done());
        }
      }
    } else if (elapsed - last_line_s_ > core_.io().max_line_gap_s.get()) {
      return finish(ctx, "failed", rt::Step::Fail(kLineLost, core_.line_problem()));
    }
    // A short gap in the line: the last command goes on.
    if (task_.until == WallUntil::distance && core_.covered_m() >= task_.distance) {
      output.reason = "distance";
      return finish(ctx, "done", rt::Step::Done());
    }
    if (task_.until == WallUntil::corner && task_.distance > 0 && core_.covered_m() >= task_.distance)
      return finish(ctx, "failed", rt::Step::Fail(kNoCorner, "no corner seen in " + format(task_.distance) + " m"));
    p.state = "following";
    // The task's weight in eq. 11 is mu_max, bounded only by the clearance:
    // eq. 12 on the line's error would give AVOID the whole say once the line
    // is settled, and AVOID alone (no goal in repulse mode) does not advance.
    core_.drive(ctx, twist_, core_.io().s.mu_max.get(), soft_start(elapsed - follow_start_s_, task_.ramp_s));
    return rt::Step::Continue();
  }


 public:
  std::string state() const override { return following_ ? "following" : "acquiring"; }

 private:
  FollowWallTask task_;
  ImageLine s_star_;
  Eigen::Vector3d twist_{0, 0, 0};
  bool following_ = false;
  double follow_start_s_ = 0, last_line_s_ = 0;
};

}  // namespace

void declare_follow_wall(rt::ModuleSpec& spec, const WallIOPtr& io) {
  spec.activity<FollowWall>("FollowWall",
                            "keep wall_distance_m to the wall, parallel, advancing at speed (follow_wall_t); DONE at "
                            "the corner or the distance, with why",
                            [io] { return std::make_unique<FollowWall>(io); })
      .interrupts(servo_tasks_but("FollowWall"))
      .raises({kLineLost, kNoOdometry, kTimeout, kSingular, kNoCorner});
}

}  // namespace hibre::servo
