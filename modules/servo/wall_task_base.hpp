#pragma once
// What FollowWall and TurnCorner share (wall_tasks.hpp): their handles, the
// inputs as the cores see them, the pose and the path driven, the blend with
// AVOID and the end of a task. Internal to the servo module.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <hibre/line_t.hpp>
#include <hibre/wall_result_t.hpp>
#include <hibre/wall_state_t.hpp>

#include "robot/geometry.hpp"
#include "runtime/activity.hpp"
#include "runtime/context.hpp"
#include "runtime/spec.hpp"
#include "servo/line_interaction.hpp"
#include "servo/qrep_blend.hpp"
#include "servo/wall_tasks.hpp"

namespace hibre::servo {

// What one task remembers for the next: the corner FollowWall saw, the
// wall's direction (odometry frame), when.
struct WallMemory {
  bool corner_seen = false;
  Eigen::Vector2d corner{0, 0};
  bool direction_known = false;
  Eigen::Vector2d wall_direction{1, 0};
  int64_t utime = 0;
};

struct WallIO {
  ServoHandles s;
  rt::Param<double> max_line_age_s, max_line_gap_s;
  rt::Input<hibre::line_t> line;
  rt::Poster<hibre::wall_state_t> wall;
  std::shared_ptr<WallMemory> memory;
};
using WallIOPtr = std::shared_ptr<const WallIO>;

// The robot as the tasks see it every period: the odometry's pose and pan.
struct Pose {
  Eigen::Vector3d xyt{0, 0, 0};
  double pan = 0;
  int64_t utime = 0;
};

// The shared part of a line task's period: the clock, the odometry and the
// path length, the poster, the blend and the end.
class WallTaskCore {
 public:
  explicit WallTaskCore(WallIOPtr io, const char* task) : io_(std::move(io)) { poster_.task = task; }
  // Loads the geometry; returns "" or why not.
  std::string start(rt::Context& ctx);
  double elapsed(const rt::Context& ctx) const;
  // The odometry's problem ("" when usable); updates pose() and covered_m().
  std::string read_odometry(const rt::Context& ctx);
  // The line poster if it is valid, recent and of the task's side (the
  // tracker's TrackLine may have been asked another), else null;
  // line_problem() says why.
  const hibre::line_t* usable_line(const rt::Context& ctx, const std::string& side);
  const std::string& line_problem() const { return line_problem_; }
  // The line's normalized (rho, theta) are the poster's; a pixel with its intrinsics.
  static Eigen::Vector2d normalized(const hibre::line_t& l, double u, double v);
  // The floor point behind the line's end pixel, odometry frame, from the
  // pose and pan when the frame was taken (the pan may turn fast: a frame
  // is up to a camera period old).
  std::optional<Eigen::Vector2d> corner_of(const hibre::line_t& l) const;
  // The odometry sample at or just before utime (the oldest kept if none).
  const Pose& pose_at(int64_t utime) const;
  // A floor line seen now: its nearest point to C in the base frame, its
  // direction (of travel, x > 0 in the base frame) in the odometry frame.
  // Seen in the frame of frame_utime; also fills the poster's estimate.
  std::optional<FloorLine> floor_line(const ImageLine& s, int64_t frame_utime);
  // Twist -> wheels, the blend with AVOID (task_mu: the task's weight), the
  // soft start, the command and the poster.
  void drive(rt::Context& ctx, const Eigen::Vector3d& twist, double task_mu, double ramp);
  // Zero command, the final poster, the output's common fields.
  rt::Step end(rt::Context& ctx, const char* state, rt::Step how, hibre::wall_result_t& out);
  void stop(rt::Context& ctx);

  const robot::Geometry& geometry() const { return geometry_; }
  const Pose& pose() const { return pose_; }
  double covered_m() const { return covered_; }
  double turned() const { return turned_; }
  hibre::wall_state_t& poster() { return poster_; }
  const WallIO& io() const { return *io_; }

 private:
  WallIOPtr io_;
  robot::Geometry geometry_;
  hibre::wall_state_t poster_{};
  int64_t start_utime_ = 0;
  Pose pose_;
  std::deque<Pose> history_;  // the last kHistoryS of odometry samples
  bool have_pose_ = false;
  double covered_ = 0, turned_ = 0;
  std::string line_problem_;
  int64_t periods_ = 0;
};

// The activity of a line task (FollowWall, TurnCorner): the shared core, the
// end, the stop, and a core's std::invalid_argument (an input no check
// foresaw) ending the task with an exception, never the module. Each task
// writes its period().
template <class Input>
class LineTask : public rt::Activity<Input, hibre::wall_result_t> {
 public:
  LineTask(WallIOPtr io, const char* task) : core_(std::move(io), task) {}

  rt::Step step(rt::Context& ctx) override {
    try {
      return period(ctx);
    } catch (const std::invalid_argument& e) {
      return finish(ctx, "failed", rt::Step::Fail(kLineLost, std::string("unusable input: ") + e.what()));
    }
  }
  void stop(rt::Context& ctx) override { core_.stop(ctx); }

 protected:
  virtual rt::Step period(rt::Context& ctx) = 0;
  rt::Step finish(rt::Context& ctx, const char* state, rt::Step how) {
    return core_.end(ctx, state, how, this->output);
  }

  WallTaskCore core_;
};

// Each declares its activity (follow_wall_task.cpp, turn_corner_task.cpp).
void declare_follow_wall(rt::ModuleSpec& spec, const WallIOPtr& io);
void declare_turn_corner(rt::ModuleSpec& spec, const WallIOPtr& io);

}  // namespace hibre::servo
