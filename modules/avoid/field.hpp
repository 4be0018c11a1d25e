#pragma once
// The potential fields and the geometric checks on obstacle points (base
// frame), as free functions on plain data.
//
// Repulsion (Khatib 1986): each obstacle point at distance d < d0 from the
// footprint pushes the robot away from it with eta (1/d - 1/d0) / d^2, the
// gradient of U = eta/2 (1/d - 1/d0)^2. Two changes make it usable on a laser:
//  - one point per angular sector around C (the nearest), so that a wall
//    seen by 100 beams weighs like a post seen by 5, and the force does not
//    depend on the laser's resolution;
//  - the extended field of Khatib and Chatila (1995): a point's weight grows
//    with how much the robot moves toward it, (1 + cos(bearing - motion))/2,
//    so that what is behind a robot driving forward does not hold it back.
#include <vector>

#include "avoid/config.hpp"
#include "avoid/points.hpp"

namespace hibre::avoid {

struct Repulsion {
  Vec2 force{0, 0};         // m/s, base frame
  bool any = false;         // some point within the influence distance
  bool seen = false;        // some point at all
  double nearest = 0;       // footprint-to-point distance of the nearest point (m)
  double nearest_bearing = 0;  // its bearing from C (rad)
  Vec2 nearest_point{0, 0};
};

// motion: the direction the robot moves in, base frame (0 forward, pi backward).
// bearings: atan2 of each point, if the caller has them (computed here otherwise).
Repulsion repulsion(const std::vector<Vec2>& points, const Outline& outline, const Config& c,
                    double motion = 0, const std::vector<double>* bearings = nullptr);

// VFH+-style open distances: for `directions` headings phi_k = -pi + k 2pi/K,
// how far a disc of `radius` centred on C travels along phi_k before it touches
// a point, capped at max_distance. `out` is resized.
void open_distances(const std::vector<Vec2>& points, double radius, int directions, double max_distance,
                    std::vector<double>& out, const std::vector<double>* bearings = nullptr);
inline double direction_angle(int k, int directions) { return -M_PI + (2 * M_PI * k) / directions; }
int direction_index(double angle, int directions);

// Time (s) until the footprint grown by `margin`, driven at (v, omega) from
// the current pose, first comes within margin of a point while getting closer
// to it, checked every `step` seconds up to horizon; horizon + 1 when it never
// does. A point already within margin blocks at once (0) unless the motion
// takes the footprint away from it: wedged closer than the margin (laser
// noise, a turn that swept a corner in), the way out is a motion that gains
// clearance, and a check that refuses every motion leaves none (fig13's U,
// nav-field's posts). The base's safety layer judges the same way.
double time_to_contact(const std::vector<Vec2>& points, const Outline& outline, double v, double omega,
                       double margin, double horizon, double step = 0.05);

}  // namespace hibre::avoid
