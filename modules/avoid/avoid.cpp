#include "avoid/avoid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hibre::avoid {

namespace {
double wrap(double a) { return std::remainder(a, 2 * M_PI); }
double sign(double x) { return x < 0 ? -1.0 : 1.0; }

Vec2 goal_in_base(const robot::BasePose& odom, const Vec2& goal) {
  const double c = std::cos(odom.theta), s = std::sin(odom.theta);
  const Vec2 d = goal - Vec2(odom.x, odom.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}
}  // namespace

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::idle: return "idle";
    case Mode::repulse: return "repulse";
    case Mode::goal: return "goal";
    case Mode::follow_left: return "follow_left";
    case Mode::follow_right: return "follow_right";
    case Mode::back_up: return "back_up";
    case Mode::arrived: return "arrived";
  }
  return "?";
}

Avoid::Avoid(const Config& config, const Robot& robot)
    : config_(config), robot_(robot), outline_(robot.geometry.footprint) {
  validate(config_);
  validate(robot_);
  // A heading is open when the body passes, whatever robot the default
  // pass_radius was chosen for (a Jackal's half width plus a margin): a wider
  // robot (hibre2bis, 0.6 m) otherwise takes a 0.5 m gap between posts for a
  // way and wedges itself in it.
  pass_radius_ = std::max(config_.pass_radius, outline_.half_width() + config_.margin);
}

void Avoid::reset() {
  state_ = AvoidState{};
  started_ = false;
}

Output Avoid::step(const Input& in) {
  if (!std::isfinite(in.time) || !std::isfinite(in.odom.x) || !std::isfinite(in.odom.y) ||
      !std::isfinite(in.odom.theta))
    throw std::invalid_argument("avoid: time and odometry pose must be finite");
  if (in.goal && !in.goal->allFinite()) throw std::invalid_argument("avoid: the goal must be finite");
  if (started_ && in.time < last_time_)
    throw std::invalid_argument("avoid: time went back from " + std::to_string(last_time_) + " to " +
                                std::to_string(in.time));
  scan_pts_.clear();
  scan_points(in.scan, robot_.laser, beams_, scan_pts_);
  started_ = true;
  last_time_ = in.time;

  const double fov_min = in.scan.angle_min;
  const double fov_max = in.scan.angle_min + std::max(0, in.scan.n - 1) * in.scan.angle_increment;
  state_.memory.update(in.odom, scan_pts_, robot_.laser, fov_min, fov_max, config_.memory_radius,
                       config_.memory_max);
  // The trail: a point per trail_step of travel, the oldest dropped.
  const Vec2 here(in.odom.x, in.odom.y);
  auto& trail = state_.trail;
  if (trail.empty() || (here - trail.back()).norm() >= 0.05) {
    trail.push_back(here);
    state_.trail_theta.push_back(in.odom.theta);
    if (static_cast<int>(trail.size()) > 60) {
      trail.erase(trail.begin());
      state_.trail_theta.erase(state_.trail_theta.begin());
    }
  }
  all_pts_ = scan_pts_;
  state_.memory.recalled(in.odom, all_pts_);
  if (config_.plan) {
    if (!state_.grid.started()) {
      PlannerConfig pc;
      pc.size = config_.plan_size;
      // Cells nearer an obstacle than the body's half width are priced as
      // lethal: a plan through them asks the reactive layer for a heading it
      // finds shut, and the robot stalls at the gap's mouth.
      pc.lethal = std::max(pc.cell, outline_.half_width() + config_.plan_clearance);
      pc.near = pc.lethal + 0.3;
      state_.grid = GridPlanner(pc);
    }
    state_.grid.add_scan(in.odom, in.scan, robot_.laser, beams_);
  }

  // Extended field: weigh points by the direction of motion (backward while backing up).
  const double motion = state_.mode == Mode::back_up ? M_PI : 0.0;
  // The points' bearings are computed where needed, not per point: the field
  // needs those within the influence distance, the open distances none.
  const Repulsion rep = repulsion(all_pts_, outline_, config_, motion);
  Output out;
  out.active = rep.any;
  out.force = rep.force;
  out.has_nearest = rep.seen;
  out.nearest_range = rep.nearest;
  out.nearest_bearing = rep.nearest_bearing;
  if (in.goal) {
    goal_mode(in, all_pts_, rep, out);
  } else {
    repulse_mode(rep, out);
  }
  state_.mode = out.mode;
  out.q_rep = robot::to_wheels(robot_.geometry, {out.v, out.omega, 0});
  return out;
}

void Avoid::repulse_mode(const Repulsion& rep, Output& out) {
  if (!rep.any) {
    out.mode = Mode::idle;
    return;
  }
  out.mode = Mode::repulse;
  const Vec2 f = rep.force;
  // Head-on, the force has no lateral part and the robot would only stop (and
  // freeze against whatever pulls it forward): turn it around the obstacle,
  // on the side the force last clearly pointed to (hysteresis).
  if (std::abs(f.y()) > 0.2 * f.norm()) state_.tangent_sign = f.y() < 0 ? -1 : 1;
  const double tangential = state_.tangent_sign * std::max(0.0, -f.x());
  out.v = std::clamp(f.x(), -config_.v_max, config_.v_max);
  out.omega = std::clamp(config_.turn_gain * (f.y() + tangential), -config_.omega_max, config_.omega_max);
}

double Avoid::follow_heading(int side, const Repulsion& rep) const {
  const int k_n = config_.directions;
  // From the wall's bearing, turn away from it (clockwise for a wall on the
  // left) to the first heading open for follow_distance: that heading skirts
  // the wall, and wraps around its end when the wall falls behind.
  const double wall = rep.seen && rep.nearest < config_.influence_distance ? rep.nearest_bearing
                                                                            : side * M_PI / 2;
  const int start = direction_index(wall, k_n);
  for (int i = 0; i < k_n; ++i) {
    const int k = (((start - side * i) % k_n) + k_n) % k_n;
    if (choice_open(k) >= config_.follow_distance) return direction_angle(k, k_n);
  }
  return 0;
}

void Avoid::goal_mode(const Input& in, const std::vector<Vec2>& pts, const Repulsion& rep, Output& out) {
  const Config& c = config_;
  AvoidState& s = state_;
  const Vec2 g = goal_in_base(in.odom, *in.goal);
  const double straight = g.norm(), goal_bearing = std::atan2(g.y(), g.x());
  if (straight <= c.goal_tolerance) {
    out.mode = Mode::arrived;
    s.monitoring = false;
    return;
  }
  const Vec2 here(in.odom.x, in.odom.y);
  // With the planner, the pull is along the path (toward a point down it)
  // and progress is the path's length: a way round that first leads away
  // from the goal is progress, and a face already tried is not.
  double dist = straight, gamma = goal_bearing;
  if (c.plan) {
    if (in.time - s.plan_time >= c.plan_period) {
      s.has_plan = s.grid.plan(here, *in.goal);
      s.plan_time = in.time;
    }
    if (s.has_plan) {
      dist = s.grid.remaining(here);
      if (const auto carrot = s.grid.carrot(here, c.plan_carrot)) {
        const Vec2 cb = goal_in_base(in.odom, *carrot);
        if (cb.norm() > 1e-6) gamma = std::atan2(cb.y(), cb.x());
      }
    }
  }
  // Progress monitor: the time since the goal last got progress_distance closer.
  if (!s.monitoring || dist < s.best_distance - c.progress_distance) {
    s.best_distance = dist;
    s.best_time = in.time;
    s.monitoring = true;
  }
  open_distances(pts, pass_radius_, c.directions, c.lookahead, open_);
  // Where the laser does not see the whole swept disc, only the short memory
  // speaks: no farther than it. Near the edge of a 180-degree view the disc's
  // flank is unseen, and a heading there looks open until the robot turns to
  // it, sees it is not, and turns back: the flip-flop this cap prevents.
  const double blind = std::max(0.0, c.memory_radius - pass_radius_);
  for (int k = 0; k < c.directions; ++k) {
    if (std::abs(wrap(direction_angle(k, c.directions) - robot_.laser.yaw)) > c.seen_half_angle)
      open_[static_cast<size_t>(k)] = std::min(open_[static_cast<size_t>(k)], blind);
  }
  // Headings that would take the goal out of the pan's reach are not
  // chosen; they keep their free distance for the speed (the way ahead may
  // be one of them while the robot turns back toward the goal).
  shut_.assign(static_cast<size_t>(c.directions), 0);
  if (c.goal_heading_limit < M_PI) {
    for (int k = 0; k < c.directions; ++k)
      shut_[static_cast<size_t>(k)] =
          std::abs(wrap(direction_angle(k, c.directions) - goal_bearing)) > c.goal_heading_limit;
  }
  const double need = std::min(c.lookahead, straight);
  const bool goal_open =
      open_[static_cast<size_t>(direction_index(gamma, c.directions))] >= std::min(need, c.leave_open);

  Mode mode = s.mode;
  if (mode != Mode::goal && mode != Mode::follow_left && mode != Mode::follow_right && mode != Mode::back_up)
    mode = Mode::goal;
  if (mode == Mode::back_up && in.time - s.back_up_since > c.back_up_time) mode = s.before_back_up;
  if (mode == Mode::goal && in.time - s.best_time > c.progress_window) {
    // A trap: follow the boundary, with the wall on the side it is on now
    // (no U-turn: a robot going round a U's corner goes on round it), the
    // other side trap after trap.
    const bool wall = rep.seen && rep.nearest < c.influence_distance;
    const bool wall_left = wall && rep.nearest_bearing > 0;
    mode = (wall_left != (s.traps % 2 == 1)) ? Mode::follow_left : Mode::follow_right;
    // Only a trap at a wall counts for the alternation. A robot slow in the
    // open (the servo driving while AVOID is inactive) is in no trap;
    // counted, it made the first follow at a real wall take the other side:
    // a U-turn at a U's arm that it was going round (nav_fig13_check).
    if (wall) ++s.traps;
    s.hit_distance = dist;
    s.hit_point = here;
    s.left_hit = false;
    s.follow_since = in.time;
    s.retreat_allowed = c.follow_retreat;
  }
  if ((mode == Mode::follow_left || mode == Mode::follow_right)) {
    if (dist < s.hit_distance - c.leave_margin && goal_open) {
      mode = Mode::goal;
      s.best_distance = dist;
      s.best_time = in.time;
    } else {
      // Around the obstacle and back where it was met (Bug's loop), or too
      // long on one side: the other side.
      const double from_hit = (here - s.hit_point).norm();
      if (from_hit > 2.5 * c.loop_radius) s.left_hit = true;
      // Also when the boundary leads away from the goal: in a walled room (BARN's
      // start area) the boundary is a loop around the room, and the side that
      // retreats is the one that circles it. Each such swap doubles the retreat
      // allowed (a zig-zag search of the boundary): a deep cup's arm, longer
      // than the first allowance, is still gone around on a later try.
      const bool retreat = dist > s.hit_distance + s.retreat_allowed;
      if (retreat) s.retreat_allowed *= 2;
      if ((s.left_hit && from_hit < c.loop_radius) || in.time - s.follow_since > c.follow_max || retreat) {
        mode = mode == Mode::follow_left ? Mode::follow_right : Mode::follow_left;
        s.follow_since = in.time;
        s.left_hit = false;
      }
    }
  }

  double phi = 0;
  if (mode == Mode::follow_left || mode == Mode::follow_right) {
    phi = follow_heading(mode == Mode::follow_left ? 1 : -1, rep);
  } else {
    // VFH+'s choice among the headings open to the lookahead (or the goal):
    // near the goal's bearing, near the current heading, near the last choice
    // (which stops flip-flops between two gaps). In clutter none may be open
    // that far: then the cheapest open min_open, the cost also counting how
    // short it falls (the hysteresis terms still hold the choice); last, the
    // most open heading.
    const double prev = s.has_previous ? wrap(s.previous_heading - in.odom.theta) : gamma;
    double best = 1e18, fallback = 1e18, fallback_phi = 0, most_open = -1, most_open_phi = 0;
    bool found = false, found_fallback = false;
    for (int k = 0; k < c.directions; ++k) {
      const double a = direction_angle(k, c.directions), o = choice_open(k);
      const double cost = c.cost_goal * std::abs(wrap(a - gamma)) + c.cost_heading * std::abs(a) +
                          c.cost_previous * std::abs(wrap(a - prev));
      if (o >= need && cost < best) best = cost, phi = a, found = true;
      const double short_cost = cost + c.cost_open * std::max(0.0, need - o) / need;
      if (o >= std::min(need, c.min_open) && short_cost < fallback)
        fallback = short_cost, fallback_phi = a, found_fallback = true;
      if (o > most_open + 1e-9) most_open = o, most_open_phi = a;
    }
    if (!found) phi = found_fallback ? fallback_phi : most_open_phi;
  }
  s.previous_heading = in.odom.theta + phi;
  s.has_previous = true;
  out.heading = phi;

  if (mode == Mode::back_up) {
    // A back-up is to gain clearance: where it loses some, it is backing into
    // something the laser never saw (behind a 180-degree laser), so it stops.
    if (rep.seen && rep.nearest < s.back_up_nearest - c.back_up_loss) {
      mode = s.before_back_up;
    } else {
      if (back_up(pts, rep, c.margin, in.odom, out)) return;
      mode = s.before_back_up;
    }
  }
  out.mode = mode;
  if (s.spin_sign != 0) s.spin_turned += std::abs(wrap(in.odom.theta - s.spin_theta));
  if (s.spin_turned > 2 * M_PI) s.spin_sign = 0;
  if (drive_toward(phi, pts, rep, c.margin, in.odom, out)) return;
  // Nothing forward or in place is safe: back up, or, wedged, the same with a
  // tighter margin (still no contact), or stand still.
  s.before_back_up = mode;
  s.back_up_since = in.time;
  s.back_up_nearest = rep.seen ? rep.nearest : 0;
  if (back_up(pts, rep, c.margin, in.odom, out)) return;
  if (creep(pts, c.margin, out)) return;
  if (drive_toward(phi, pts, rep, c.tight_margin, in.odom, out)) return;
  if (back_up(pts, rep, c.tight_margin, in.odom, out)) return;
  out.v = out.omega = 0;
}

bool Avoid::drive_toward(double phi, const std::vector<Vec2>& pts, const Repulsion& rep, double margin,
                         const robot::BasePose& odom, Output& out) {
  const Config& c = config_;
  AvoidState& s = state_;
  // The attractive pull along phi, bent by the repulsion (the potential
  // field's sum), gives the heading error to steer.
  const Vec2 f = Vec2(std::cos(phi), std::sin(phi)) + c.repulsion_weight * rep.force / c.v_max;
  const double psi = std::atan2(f.y(), f.x());
  const double omega = std::clamp(c.turn_gain * psi, -c.omega_max, c.omega_max);
  double v = std::abs(psi) > 1.2 ? 0.0 : c.v_max * std::cos(psi);
  const double ahead = open_[static_cast<size_t>(direction_index(0, c.directions))];
  v = std::min(v, std::sqrt(2 * c.accel * std::max(0.0, ahead - margin)));
  if (rep.seen) v *= std::clamp((rep.nearest - margin) / c.slow_distance, 0.3, 1.0);
  // Turning on the spot keeps its way until it has turned a full turn: the
  // wanted heading, seen from a turning 180-degree laser, can swap sides
  // every few degrees, and a robot that follows each swap rocks in place for
  // good. Kept one way, it sweeps every heading once and takes the first one
  // it can drive along.
  const double spin = s.spin_sign != 0 ? s.spin_sign * c.omega_max : sign(psi) * c.omega_max;
  const double tries[][2] = {{v, omega}, {0.5 * v, omega}, {0.25 * v, omega}, {0, s.spin_sign != 0 ? spin : omega},
                             {0, spin}};
  for (const auto& t : tries) {
    if (t[0] == 0 && s.spin_sign != 0 && t[1] * s.spin_sign < 0) continue;
    if (time_to_contact(pts, outline_, t[0], t[1], margin, c.horizon) > c.horizon) {
      out.v = t[0];
      out.omega = t[1];
      if (t[0] > 0) {
        s.spin_sign = 0;
      } else if (s.spin_sign == 0 && std::abs(t[1]) > 1e-9) {
        s.spin_sign = t[1] < 0 ? -1 : 1;
        s.spin_turned = 0;
      }
      s.spin_theta = odom.theta;
      return true;
    }
  }
  return false;
}

}  // namespace hibre::avoid
