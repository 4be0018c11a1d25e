#include "app/truth_message.hpp"

#include "image_codec/image_codec.hpp"

#include <cstring>

namespace hibre::sim {

hibre::ground_truth_t to_message(const GroundTruth& t) {
  hibre::ground_truth_t m{};
  m.utime = t.utime;
  m.x = t.state.x;
  m.y = t.state.y;
  m.theta = t.state.theta;
  m.pan = t.state.pan;
  m.v = t.v;
  m.w = t.w;
  m.min_clearance = std::isfinite(t.min_clearance) ? t.min_clearance : 1e9;
  m.collision = t.collision;
  m.collided_with = t.collided_with;
  m.n_points = static_cast<int16_t>(t.points.size());
  for (const auto& p : t.points) {
    m.points_px.push_back({p.u, p.v});
    m.points_in_view.push_back(p.in_view);
  }
  return m;
}

hibre::hw_encoders_t to_message(const Encoders& e) {
  hibre::hw_encoders_t m{};
  m.utime = e.utime;
  m.right_wheel_angle = e.right_wheel_angle;
  m.left_wheel_angle = e.left_wheel_angle;
  m.pan_angle = e.pan_angle;
  m.right_wheel_speed = e.right_wheel_speed;
  m.left_wheel_speed = e.left_wheel_speed;
  m.pan_rate = e.pan_rate;
  return m;
}

void to_message(const world::LaserScan& scan, float range_max, int64_t utime, hibre::hw_laser_t& out) {
  out.utime = utime;
  out.angle_min = static_cast<float>(scan.angle_min);
  out.angle_increment = static_cast<float>(scan.angle_step);
  out.range_max = range_max;
  out.n = static_cast<int16_t>(scan.ranges.size());
  out.ranges.resize(scan.ranges.size());
  for (size_t i = 0; i < scan.ranges.size(); ++i) out.ranges[i] = static_cast<float>(scan.ranges[i]);
}

void to_message(const render::Image8& frame, int64_t utime, const std::string& format,
                hibre::image_t& out) {
  out.utime = utime;
  out.width = frame.width;
  out.height = frame.height;
  out.format = format;
  if (format == image_codec::kPng) {
    out.data = image_codec::encode_png(frame.data.data(), frame.width, frame.height);
  } else {
    out.data.resize(frame.data.size());
    std::memcpy(out.data.data(), frame.data.data(), frame.data.size());
  }
  out.size = static_cast<int32_t>(out.data.size());
}

}  // namespace hibre::sim
