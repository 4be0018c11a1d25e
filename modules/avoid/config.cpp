#include "avoid/config.hpp"

#include <cmath>
#include <stdexcept>

namespace hibre::avoid {

namespace {
void positive(double v, const char* name) {
  if (!(std::isfinite(v) && v > 0))
    throw std::invalid_argument(std::string("avoid config: '") + name + "' must be finite and > 0, got " +
                                std::to_string(v));
}
void non_negative(double v, const char* name) {
  if (!(std::isfinite(v) && v >= 0))
    throw std::invalid_argument(std::string("avoid config: '") + name + "' must be finite and >= 0, got " +
                                std::to_string(v));
}
void count(int v, int lo, int hi, const char* name) {
  if (v < lo || v > hi)
    throw std::invalid_argument(std::string("avoid config: '") + name + "' must be in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                std::to_string(v));
}
}  // namespace

void validate(const Config& c) {
  positive(c.influence_distance, "influence_distance");
  positive(c.gain, "gain");
  positive(c.force_max, "force_max");
  count(c.sectors, 4, 720, "sectors");
  positive(c.turn_gain, "turn_gain");
  positive(c.v_max, "v_max");
  positive(c.omega_max, "omega_max");
  positive(c.v_back, "v_back");
  positive(c.accel, "accel");
  non_negative(c.margin, "margin");
  non_negative(c.tight_margin, "tight_margin");
  positive(c.horizon, "horizon");
  positive(c.slow_distance, "slow_distance");
  positive(c.goal_tolerance, "goal_tolerance");
  positive(c.lookahead, "lookahead");
  positive(c.pass_radius, "pass_radius");
  count(c.directions, 8, 720, "directions");
  non_negative(c.cost_goal, "cost_goal");
  non_negative(c.cost_heading, "cost_heading");
  non_negative(c.cost_previous, "cost_previous");
  non_negative(c.repulsion_weight, "repulsion_weight");
  positive(c.goal_heading_limit, "goal_heading_limit");
  non_negative(c.cost_open, "cost_open");
  positive(c.min_open, "min_open");
  positive(c.seen_half_angle, "seen_half_angle");
  positive(c.leave_open, "leave_open");
  positive(c.loop_radius, "loop_radius");
  positive(c.follow_retreat, "follow_retreat");
  positive(c.progress_distance, "progress_distance");
  positive(c.progress_window, "progress_window");
  positive(c.follow_distance, "follow_distance");
  positive(c.follow_max, "follow_max");
  non_negative(c.leave_margin, "leave_margin");
  positive(c.back_up_time, "back_up_time");
  non_negative(c.back_up_loss, "back_up_loss");
  non_negative(c.memory_radius, "memory_radius");
  count(c.memory_max, 0, 100000, "memory_max");
  positive(c.plan_period, "plan_period");
  positive(c.plan_carrot, "plan_carrot");
  positive(c.plan_size, "plan_size");
  if (!(std::abs(c.plan_clearance) <= 1.0))
    throw std::invalid_argument("avoid config: 'plan_clearance' must be within [-1, 1] m");
  if (c.plan_size > 200) throw std::invalid_argument("avoid config: 'plan_size' must be at most 200 m");
}

void validate(const Robot& r) {
  robot::validate(r.geometry);
  if (!std::isfinite(r.laser.x) || !std::isfinite(r.laser.y) || !std::isfinite(r.laser.yaw))
    throw std::invalid_argument("avoid robot: the laser mount must be finite");
}

}  // namespace hibre::avoid
