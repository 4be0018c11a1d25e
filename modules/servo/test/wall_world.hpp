// A kinematic robot beside walls, for the line tasks' module tests: the
// robot integrates the servo's command; the "line tracker" publishes the
// projection of the wall face it follows (the first of the faces that is in
// view, as the real one re-detects), with end_visible when the face's far
// end is in the image.
#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hibre/line_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "robot/kinematics.hpp"
#include "servo/line_interaction.hpp"

namespace hibre::servo::testing {

struct Face {
  Eigen::Vector2d from, to;  // on the floor, world frame; `to` is the end the robot heads for
};

struct WallWorld {
  robot::Geometry g;
  robot::BasePose pose;
  double pan = 0;
  std::vector<Face> faces;
  int current = -1;  // the face tracked
  int64_t detections = 0;
  std::string side = "left";  // as TrackLine was asked

  // The face's points ahead of the camera inside the image; the projection of its end if that is in it.
  bool in_view(const Face& f, std::optional<Eigen::Vector2d>* end_px) const {
    const Eigen::Isometry3d c_T_w = robot::world_T_camera(g, pose, pan).inverse();
    auto px_of = [&](const Eigen::Vector2d& p) -> std::optional<Eigen::Vector2d> {
      const Eigen::Vector3d c = c_T_w * Eigen::Vector3d(p.x(), p.y(), 0);
      if (c.z() < 0.3) return std::nullopt;
      const Eigen::Vector2d px(320 + 600 * c.x() / c.z(), 240 + 600 * c.y() / c.z());
      if (px.x() < 10 || px.x() > 630 || px.y() < 260 || px.y() > 470) return std::nullopt;
      return px;
    };
    int seen = 0;  // points 5 cm apart
    const int n = static_cast<int>((f.to - f.from).norm() / 0.05);
    for (int k = 0; k <= n; ++k)
      if (px_of(f.from + (f.to - f.from) * (static_cast<double>(k) / n))) ++seen;
    if (end_px) *end_px = px_of(f.to);
    return seen >= 5;
  }

  hibre::line_t line(int64_t utime) {
    hibre::line_t l{};
    l.header.utime = utime;
    l.frame_utime = utime;
    l.side = side;
    l.px = l.py = 600;
    l.u0 = 320;
    l.v0 = 240;
    if (current >= static_cast<int>(faces.size())) current = -1;
    if (current < 0 || !in_view(faces[static_cast<size_t>(current)], nullptr)) {
      current = -1;
      for (size_t i = 0; i < faces.size() && current < 0; ++i)
        if (in_view(faces[i], nullptr)) {
          current = static_cast<int>(i);
          ++detections;
        }
    }
    l.detections = detections;
    if (current < 0) {
      l.state = "lost";
      l.reason = "no boundary in view";
      return l;
    }
    const Face& f = faces[static_cast<size_t>(current)];
    std::optional<Eigen::Vector2d> end;
    in_view(f, &end);
    // The face in the base frame.
    const Eigen::Rotation2Dd R(pose.theta);
    const Eigen::Vector2d p = R.inverse() * (f.from - Eigen::Vector2d(pose.x, pose.y));
    const Eigen::Vector2d d = R.inverse() * (f.to - f.from);
    const ImageLine s = project_floor_line(g, pan, p, d);
    l.state = "tracking";
    l.valid = true;
    l.rho = s.rho;
    l.theta = s.theta;
    if (end) {
      l.end_visible = true;
      l.end_u = end->x();
      l.end_v = end->y();
    }
    return l;
  }

  hibre::odometry_t odometry(int64_t utime) const {
    hibre::odometry_t o{};
    o.header.utime = utime;
    o.x = pose.x;
    o.y = pose.y;
    o.theta = pose.theta;
    o.pan = pan;
    return o;
  }

  // 50 ms of the command, in 5 ms steps.
  void move(const hibre::wheel_command_t& c) {
    const robot::BaseTwist tw = robot::to_twist(g, {c.q_ri, c.q_le, c.q_pan});
    for (int k = 0; k < 10; ++k) {
      pose.x += tw.v * std::cos(pose.theta) * 0.005;
      pose.y += tw.v * std::sin(pose.theta) * 0.005;
      pose.theta += tw.omega * 0.005;
      pan += tw.pan_rate * 0.005;
    }
  }

  // The distance from C to the face's line.
  double distance_to(const Face& f) const {
    const Eigen::Vector2d d = (f.to - f.from).normalized();
    const Eigen::Vector2d r = Eigen::Vector2d(pose.x, pose.y) - f.from;
    return std::abs(d.x() * r.y() - d.y() * r.x());
  }
};

}  // namespace hibre::servo::testing
