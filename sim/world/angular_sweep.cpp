#include "world/angular_sweep.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::world {

namespace {

constexpr double kTwoPi = 2 * M_PI;
// Angular margin added to every interval: covers fast_atan2's 2e-8 error and
// rounding; a beam inside the margin only costs one more exact test.
constexpr double kAngleMargin = 1e-6;
// Distance margin of the occlusion tests: a shape is skipped for a beam only
// if its nearest point is farther than the beam's hit by this much, which
// dwarfs the rounding between "nearest point" and the exact ray test.
constexpr double kNearMargin = 1e-9;
constexpr int kBuckets = 64;
constexpr int kGroup = 8;

// Half-width asin(x) of the cone of directions meeting a circle seen at
// x = radius / distance < 1, rounded up: x + 0.2 x^3 bounds it for x <= 0.5.
double half_width(double x) { return x <= 0.5 ? x + 0.2 * x * x * x : std::asin(x); }

// For each circle: nearest distance, direction relative to the first beam
// (fast_atan2, written without branches) and x = r / distance.
// Flat arrays and no branches, so that the compiler vectorizes it.
void circle_pass(int count, const double* __restrict cx, const double* __restrict cy,
                 const double* __restrict cr, double ox, double oy, double first, double* __restrict near,
                 double* __restrict angle, double* __restrict ratio) {
  for (int j = 0; j < count; ++j) {
    const double dx = cx[j] - ox, dy = cy[j] - oy;
    const double dist = std::sqrt(dx * dx + dy * dy);
    near[j] = dist - cr[j];
    ratio[j] = cr[j] / dist;  // inf or NaN at the centre
    const double ax = std::abs(dx), ay = std::abs(dy);
    const double big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
    const double z = small / big, z2 = z * z;
    double a = 0.0028662257;
    a = a * z2 - 0.0161657367;
    a = a * z2 + 0.0429096138;
    a = a * z2 - 0.0752896400;
    a = a * z2 + 0.1065626393;
    a = a * z2 - 0.1420889944;
    a = a * z2 + 0.1999355085;
    a = a * z2 - 0.3333314528;
    a = (a * z2 + 1.0) * z;
    const double a1 = ay > ax ? M_PI / 2 - a : a;
    const double a2 = dx < 0 ? M_PI - a1 : a1;
    angle[j] = (dy < 0 ? -a2 : a2) - first;
  }
}

}  // namespace

double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  if (big == 0) return 0;
  const double z = small / big, z2 = z * z;
  // Abramowitz & Stegun 4.4.49: atan(z) on [0, 1], |error| <= 2e-8.
  double a = 0.0028662257;
  a = a * z2 - 0.0161657367;
  a = a * z2 + 0.0429096138;
  a = a * z2 - 0.0752896400;
  a = a * z2 + 0.1065626393;
  a = a * z2 - 0.1420889944;
  a = a * z2 + 0.1999355085;
  a = a * z2 - 0.3333314528;
  a = (a * z2 + 1.0) * z;
  if (ay > ax) a = M_PI / 2 - a;
  if (x < 0) a = M_PI - a;
  return y < 0 ? -a : a;
}

// Calls f(k0, k1) for the runs of beams whose angle relative to the first
// beam lies in [lo, hi] (an interval shorter than 2 pi that may wrap around),
// until f returns false. Returns nothing; f carries the result.
template <class F>
void AngularSweep::for_each_beam_range(double lo, double hi, F f) const {
  while (lo < 0) lo += kTwoPi, hi += kTwoPi;
  while (lo >= kTwoPi) lo -= kTwoPi, hi -= kTwoPi;
  for (int piece = 0; piece < 2; ++piece, lo -= kTwoPi, hi -= kTwoPi) {
    const double a = std::max(lo, 0.0), b = std::min(hi, span_);
    if (a > b) continue;
    // Truncation floors these non-negative values; both ends are rounded
    // outward (k0 may take one beam before the interval, k1 one after when
    // b * inv_step_ falls a rounding short of a whole beam), which only costs
    // one more exact test.
    const int k0 = static_cast<int>(a * inv_step_);
    const int k1 = std::min(n_ - 1, static_cast<int>(b * inv_step_ + 1e-6));
    if (!f(k0, k1)) return;
  }
}

// True if every beam in [lo, hi] already has a hit at or before threshold.
bool AngularSweep::hidden(double lo, double hi, double threshold) {
  bool all = true;
  for_each_beam_range(lo, hi, [&](int k0, int k1) {
    for (int g = k0 / kGroup; g <= k1 / kGroup; ++g) {
      if (group_max_[g] <= threshold) continue;
      const int g0 = g * kGroup, g1 = std::min(n_ - 1, g0 + kGroup - 1);
      double m = best_[g0];
      for (int k = g0 + 1; k <= g1; ++k) m = std::max(m, best_[k]);
      group_max_[g] = m;  // best_ only decreases: still an upper bound later
      if (m <= threshold) continue;
      for (int k = std::max(k0, g0); k <= std::min(k1, g1); ++k) {
        if (best_[k] > threshold) return all = false;
      }
    }
    return true;
  });
  return all;
}

template <class Ray>
void AngularSweep::test_beams(int k0, int k1, double near, const Ray& ray) {
  const double skip_beyond = near - kNearMargin;
  double* best = best_.data();
  for (int k = k0; k <= k1; ++k) {
    if (best[k] > skip_beyond) best[k] = std::min(best[k], ray(fan_->dirs[k]));
  }
}

// The circles of one visible block. First every circle's nearest distance,
// direction and angular half-width in a branch-free loop over flat arrays
// (the compiler vectorizes it), then the exact tests. (Sorting a block's few
// circles by distance saved fewer tests than it cost.)
void AngularSweep::cast_block_circles(uint32_t begin, uint32_t end) {
  const uint32_t count = end - begin;
  near_of_.resize(count);
  angle_of_.resize(count);
  ratio_of_.resize(count);
  const double* cx = map_->block_circle_x().data() + begin;
  const double* cy = map_->block_circle_y().data() + begin;
  const double* cr = map_->block_circle_r().data() + begin;
  circle_pass(static_cast<int>(count), cx, cy, cr, fan_->origin.x(), fan_->origin.y(), first_, near_of_.data(),
              angle_of_.data(), ratio_of_.data());
  const Vec2 o = fan_->origin;
  const double reach = fan_->max_range + kNearMargin;
  for (uint32_t j = 0; j < count; ++j) {
    const double near = near_of_[j];
    if (near > reach) continue;  // out of range
    const Circle s{Vec2(cx[j], cy[j]), cr[j]};
    auto ray = [&](const Vec2& dir) { return ray_circle(o, dir, s); };
    const double x = ratio_of_[j];
    if (!(x < 1 - 1e-9)) {
      test_beams(0, n_ - 1, near, ray);  // origin inside or on it: every beam meets it
      continue;
    }
    const double half = half_width(x) + kAngleMargin;
    for_each_beam_range(angle_of_[j] - half, angle_of_[j] + half, [&](int k0, int k1) {
      test_beams(k0, k1, near, ray);
      return true;
    });
  }
}

void AngularSweep::cast_edge(uint32_t i) {
  if (edge_stamp_[i] == stamp_) return;  // already cast from another block
  edge_stamp_[i] = stamp_;
  const auto& e = map_->edges()[i];
  const Vec2 o = fan_->origin;
  const Vec2 pa = e.a - o, pb = e.b - o;
  if (half_plane_ && pa.dot(mid_) < -kNearMargin && pb.dot(mid_) < -kNearMargin) return;
  const double near = point_segment_distance(o, e.a, e.b);
  if (near - kNearMargin > fan_->max_range) return;
  auto ray = [&](const Vec2& dir) { return ray_segment(o, dir, e.a, e.b); };
  // Near-collinear with the origin: the short-way interval below is unreliable.
  if (std::abs(cross(pa, pb)) <= 1e-6 * pa.norm() * pb.norm()) {
    test_beams(0, n_ - 1, near, ray);
    return;
  }
  double ga = fast_atan2(pa.y(), pa.x()), gb = fast_atan2(pb.y(), pb.x());
  if (ga > gb) std::swap(ga, gb);
  if (gb - ga > M_PI) {  // a segment subtends less than pi: go the short way
    std::swap(ga, gb);
    gb += kTwoPi;
  }
  for_each_beam_range(ga - first_ - kAngleMargin, gb - first_ + kAngleMargin, [&](int k0, int k1) {
    test_beams(k0, k1, near, ray);
    return true;
  });
}

void AngularSweep::cast(const ObstacleMap& map, const Fan& fan, double* ranges) {
  n_ = fan.beams;
  if (n_ <= 0) return;
  map_ = &map;
  fan_ = &fan;
  step_ = n_ > 1 ? fan.step : 1.0;
  inv_step_ = 1 / step_;
  span_ = (n_ - 1) * step_;
  // Angles relative to the first beam, itself brought into [-pi, pi]: every
  // interval bound then lies within (-3 pi, 3 pi).
  first_ = std::remainder(fan.first_angle, kTwoPi);
  const double mid_angle = fan.first_angle + span_ / 2;
  mid_ = Vec2(std::cos(mid_angle), std::sin(mid_angle));
  half_plane_ = span_ <= M_PI;  // then no beam points into the half-plane behind mid_
  // Slightly above max_range: a hit at exactly max_range still counts.
  const double no_hit = std::nextafter(fan.max_range, kNoHit);
  best_.assign(n_, no_hit);
  group_max_.assign((n_ + kGroup - 1) / kGroup, no_hit);
  if (edge_stamp_.size() != map.edges().size()) edge_stamp_.assign(map.edges().size(), stamp_ = 0);
  if (++stamp_ == 0) {  // wrapped: old stamps could collide
    std::fill(edge_stamp_.begin(), edge_stamp_.end(), 0);
    stamp_ = 1;
  }

  // The blocks within range and in front, near to far (a bucket sort).
  near_.resize(map.blocks().size());
  std::size_t in_range = 0;
  const Vec2 reach = Vec2::Constant(fan.max_range + map.max_circle_radius() + 1e-6);
  map.for_each_block_in_box(fan.origin - reach, fan.origin + reach, [&](uint32_t b) {
    const auto& block = map.blocks()[b];
    if (block.circle_begin == block.circle_end && block.edge_begin == block.edge_end) return;
    const Vec2 d = block.centre - fan.origin;
    if (half_plane_ && d.dot(mid_) < -block.radius) return;
    const double dist = d.norm();
    const double near = dist - block.radius;
    if (near - kNearMargin > fan.max_range) return;
    Near& n = near_[in_range++];
    n.near = near;
    n.inv_dist = dist > 0 ? 1 / dist : kNoHit;
    n.block = b;
  });
  near_.resize(in_range);
  bucket_start_.assign(kBuckets + 1, 0);
  const double scale = kBuckets / fan.max_range;
  auto bucket = [&](double near) { return std::clamp(static_cast<int>(near * scale), 0, kBuckets - 1); };
  for (const auto& b : near_) ++bucket_start_[bucket(b.near) + 1];
  for (int k = 0; k < kBuckets; ++k) bucket_start_[k + 1] += bucket_start_[k];
  ordered_.resize(near_.size());
  for (const auto& b : near_) ordered_[bucket_start_[bucket(b.near)]++] = b;

  for (const Near& b : ordered_) {
    const auto& block = map.blocks()[b.block];
    const double x = block.radius * b.inv_dist;
    if (x < 1 - 1e-9) {
      // Skip the block if all beams toward its bounding circle are blocked before it.
      const Vec2 d = block.centre - fan.origin;
      const double centre = fast_atan2(d.y(), d.x()) - first_;
      const double half = half_width(x) + kAngleMargin;
      if (hidden(centre - half, centre + half, b.near - kNearMargin)) continue;
    }
    cast_block_circles(block.circle_begin, block.circle_end);
    for (uint32_t k = block.edge_begin; k < block.edge_end; ++k) cast_edge(map.block_edges()[k]);
  }
  for (int k = 0; k < n_; ++k) ranges[k] = best_[k] <= fan.max_range ? best_[k] : kNoHit;
}

}  // namespace hibre::world
