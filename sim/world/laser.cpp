#include "world/laser.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "strict_yaml/map.hpp"

namespace hibre::world {

void validate(const LaserConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("laser: " + what); };
  if (c.beams < 2 || c.beams > 100000) fail("'beams' must be in [2, 100000]");
  if (!(c.fov > 0) || !(c.fov <= 2 * M_PI)) fail("'fov' must be in (0, 2 pi]");
  if (!(c.max_range > 0) || !std::isfinite(c.max_range)) fail("'max_range' must be finite and > 0");
  if (!(c.noise_std >= 0) || !std::isfinite(c.noise_std)) fail("'noise_std' must be finite and >= 0");
  if (!std::isfinite(c.mount_x) || !std::isfinite(c.mount_y) || !std::isfinite(c.mount_yaw)) {
    fail("the mounting offsets must be finite");
  }
}

LaserConfig laser_config_from_yaml(const YAML::Node& node, const std::string& file,
                                   const std::string& where) {
  const strict_yaml::Map m(node, file, where,
                           {"beams", "fov", "max_range", "noise_std", "mount_x", "mount_y", "mount_yaw", "seed"});
  LaserConfig c;
  c.beams = static_cast<int>(m.optional_integer_in("beams", 2, 100000).value_or(c.beams));
  c.fov = m.optional_positive("fov").value_or(c.fov);
  if (c.fov > 2 * M_PI) m.fail("fov", "must be <= 2 pi");
  c.max_range = m.optional_positive("max_range").value_or(c.max_range);
  c.noise_std = m.optional_non_negative("noise_std").value_or(c.noise_std);
  c.mount_x = m.optional_number("mount_x").value_or(c.mount_x);
  c.mount_y = m.optional_number("mount_y").value_or(c.mount_y);
  c.mount_yaw = m.optional_number("mount_yaw").value_or(c.mount_yaw);
  c.seed = static_cast<uint32_t>(m.optional_integer_in("seed", 0, UINT32_MAX).value_or(1));
  return c;
}

Laser::Laser(const LaserConfig& config) : config_(config), rng_(config.seed) {
  validate(config_);
  angle_min_ = -config_.fov / 2;
  angle_step_ = config_.fov / (config_.beams - 1);
  for (int i = 0; i < config_.beams; ++i) {
    cos_.push_back(std::cos(beam_angle(i)));
    sin_.push_back(std::sin(beam_angle(i)));
  }
}

Vec2 Laser::origin(const robot::BasePose& base) const {
  const double cb = std::cos(base.theta), sb = std::sin(base.theta);
  return Vec2(base.x + cb * config_.mount_x - sb * config_.mount_y,
              base.y + sb * config_.mount_x + cb * config_.mount_y);
}

void Laser::directions(const robot::BasePose& base, std::vector<Vec2>& out) const {
  const double heading = base.theta + config_.mount_yaw;
  const double ch = std::cos(heading), sh = std::sin(heading);
  out.resize(cos_.size());
  for (std::size_t i = 0; i < cos_.size(); ++i) {
    // Rotate the fixed beam directions instead of calling cos/sin per beam.
    out[i] = Vec2(ch * cos_[i] - sh * sin_[i], sh * cos_[i] + ch * sin_[i]);
  }
}

void Laser::scan_exact(const ObstacleMap& map, const robot::BasePose& base, LaserScan& out) {
  const std::size_t n = cos_.size();
  directions(base, dirs_);
  Fan fan;
  fan.origin = origin(base);
  fan.first_angle = base.theta + config_.mount_yaw + angle_min_;
  fan.step = angle_step_;
  fan.beams = static_cast<int>(n);
  fan.dirs = dirs_.data();
  fan.max_range = config_.max_range;
  out.ranges.resize(n);
  out.hit.resize(n);
  out.angle_min = angle_min_;
  out.angle_step = angle_step_;
  sweep_.cast(map, fan, out.ranges.data());
  for (std::size_t i = 0; i < n; ++i) {
    const bool hit = out.ranges[i] != kNoHit;
    out.hit[i] = hit;
    if (!hit) out.ranges[i] = config_.max_range;
  }
}

double Laser::standard_normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    // Uniform in (-1, 1) from one 32-bit draw each.
    u = (static_cast<double>(rng_()) + 0.5) * (2.0 / 4294967296.0) - 1.0;
    v = (static_cast<double>(rng_()) + 0.5) * (2.0 / 4294967296.0) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

void Laser::scan(const ObstacleMap& map, const robot::BasePose& base, LaserScan& out) {
  scan_exact(map, base, out);
  if (config_.noise_std == 0) return;
  for (std::size_t i = 0; i < out.ranges.size(); ++i) {
    if (!out.hit[i]) continue;
    out.ranges[i] = std::clamp(out.ranges[i] + config_.noise_std * standard_normal(), 0.0, config_.max_range);
  }
}

}  // namespace hibre::world
