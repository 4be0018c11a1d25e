#include "lines/boundary.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hibre::lines {

LineFrame line_frame(const PixelLine& line, const Eigen::Vector2d& seed) {
  LineFrame f;
  f.n = Eigen::Vector2d(line.A, line.B);
  // t toward the far end: up in the image (t.y() < 0); rightward when the
  // line is horizontal.
  f.t = line.A < 0 ? Eigen::Vector2d(-line.B, line.A) : Eigen::Vector2d(line.B, -line.A);
  if (line.A == 0) f.t = Eigen::Vector2d(1, 0);
  f.p0 = seed - (line.A * seed.x() + line.B * seed.y() + line.C) * f.n;
  return f;
}

namespace {

// Bilinear gray at (u, v), clamped to the image.
double sample(const GrayView& img, double u, double v) {
  u = std::clamp(u, 0.0, img.width - 1.0);
  v = std::clamp(v, 0.0, img.height - 1.0);
  // The top-left of the 2x2 neighbourhood (a 1-pixel-wide frame has none).
  const int u0 = std::max(0, std::min(static_cast<int>(u), img.width - 2));
  const int v0 = std::max(0, std::min(static_cast<int>(v), img.height - 2));
  const int u1 = std::min(u0 + 1, img.width - 1), v1 = std::min(v0 + 1, img.height - 1);
  const double fu = u - u0, fv = v - v0;
  const double top = img.at(u0, v0) * (1 - fu) + img.at(u1, v0) * fu;
  const double bottom = img.at(u0, v1) * (1 - fu) + img.at(u1, v1) * fu;
  return top * (1 - fv) + bottom * fv;
}

// Mean gray over offsets [from, to] (1 px apart) along n at s.
double side_mean(const GrayView& img, const LineFrame& f, double s, double from, double to) {
  const Eigen::Vector2d p = f.at(s);
  double sum = 0;
  int n = 0;
  for (double o = from; o <= to + 1e-9; o += 1.0, ++n) {
    const Eigen::Vector2d q = p + o * f.n;
    sum += sample(img, q.x(), q.y());
  }
  return n > 0 ? sum / n : 0;
}

}  // namespace

double signed_contrast(const GrayView& img, const LineFrame& f, double s, const ProbeConfig& c) {
  return side_mean(img, f, s, c.offset_min, c.offset_max) - side_mean(img, f, s, -c.offset_max, -c.offset_min);
}

double floor_side_gray(const GrayView& img, const LineFrame& f, double s, const ProbeConfig& c) {
  return side_mean(img, f, s, -c.offset_max, -c.offset_min);
}

Interval probe_interval(const LineFrame& f, int width, int height, double v0, const ProbeConfig& c) {
  const double m = c.border_margin_px + c.offset_max;  // the side samples stay inside too
  const double lo_u = m, hi_u = width - 1 - m;
  const double lo_v = std::max(m, v0 + c.horizon_margin_px + c.offset_max), hi_v = height - 1 - m;
  Interval r{-1e18, 1e18};
  // Clip p0 + s t to lo <= coordinate <= hi, one axis at a time.
  auto clip = [&r](double p, double t, double lo, double hi) {
    if (std::abs(t) < 1e-12) {
      if (p < lo || p > hi) r = Interval{};
      return;
    }
    double a = (lo - p) / t, b = (hi - p) / t;
    if (a > b) std::swap(a, b);
    r.lo = std::max(r.lo, a);
    r.hi = std::min(r.hi, b);
  };
  clip(f.p0.x(), f.t.x(), lo_u, hi_u);
  clip(f.p0.y(), f.t.y(), lo_v, hi_v);
  if (!(lo_u <= hi_u && lo_v <= hi_v)) return Interval{};
  return r;
}

Extent find_extent(const GrayView& img, const LineFrame& f, double sign, double threshold, double v0,
                   const ProbeConfig& c, double max_seed_px) {
  Extent e;
  e.area = probe_interval(f, img.width, img.height, v0, c);
  if (e.area.empty()) return e;
  // Runs of hits, 1 px apart, tolerating gaps of max_gap_px.
  struct Run { double lo, hi; int hits; };
  std::vector<Run> runs;
  const double first = std::ceil(e.area.lo), last = std::floor(e.area.hi);
  for (double s = first; s <= last; s += 1.0) {
    if (sign * signed_contrast(img, f, s, c) < threshold) continue;
    if (!runs.empty() && s - runs.back().hi <= c.max_gap_px + 1.0) {
      runs.back().hi = s;
      ++runs.back().hits;
    } else {
      runs.push_back({s, s, 1});
    }
  }
  // The run at the seed (s = 0), or the nearest one.
  int best = -1;
  double best_dist = max_seed_px;
  for (size_t i = 0; i < runs.size(); ++i) {
    const double d = runs[i].lo > 0 ? runs[i].lo : (runs[i].hi < 0 ? -runs[i].hi : 0.0);
    if (d <= best_dist) {
      best_dist = d;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return e;
  double lo = runs[static_cast<size_t>(best)].lo, hi = runs[static_cast<size_t>(best)].hi;
  int hits = 0;
  for (const Run& r : runs) {
    const bool joined = &r == &runs[static_cast<size_t>(best)] || r.hi - r.lo + 1 >= c.min_run_px;
    if (!joined) continue;
    lo = std::min(lo, r.lo);
    hi = std::max(hi, r.hi);
    hits += r.hits;
  }
  e.found = true;
  e.s_near = lo;
  e.s_far = hi;
  e.near = f.at(lo);
  e.far = f.at(hi);
  e.length = hi - lo;
  e.hits = hits;
  return e;
}

std::optional<EdgeFit> fit_edge(const GrayView& img, const LineFrame& f, const Extent& e, double sign,
                                int range, double step, int min_points) {
  if (!e.found || step <= 0 || range < 2) return std::nullopt;
  std::vector<cv::Point2f> pts;
  std::vector<double> g(static_cast<size_t>(2 * range + 1));
  for (double s = e.s_near; s <= e.s_far + 1e-9; s += step) {
    const Eigen::Vector2d p = f.at(s);
    for (int o = -range; o <= range; ++o) {
      const Eigen::Vector2d q = p + o * f.n;
      g[static_cast<size_t>(o + range)] = sign * sample(img, q.x(), q.y());
    }
    // The mid-gray between the two flat sides, and its crossing nearest the
    // line (floor side below it, wall side above, in `sign`'s sense).
    const double floor_side = (g[0] + g[1]) / 2, wall_side = (g[g.size() - 1] + g[g.size() - 2]) / 2;
    if (wall_side - floor_side <= 0) continue;
    const double mid = (floor_side + wall_side) / 2;
    double best = 1e9;
    for (size_t i = 0; i + 1 < g.size(); ++i) {
      if (g[i] < mid && g[i + 1] >= mid) {
        const double o = static_cast<double>(i) - range + (mid - g[i]) / (g[i + 1] - g[i]);
        if (std::abs(o) < std::abs(best)) best = o;
      }
    }
    if (best > range) continue;
    const Eigen::Vector2d q = p + best * f.n;
    pts.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
  }
  if (static_cast<int>(pts.size()) < min_points) return std::nullopt;
  cv::Vec4f l;
  cv::fitLine(pts, l, cv::DIST_HUBER, 0, 0.01, 0.01);
  // Direction (l0, l1) through (l2, l3); the normal oriented as f.n.
  Eigen::Vector2d n(-l[1], l[0]);
  if (n.dot(f.n) < 0) n = -n;
  n.normalize();
  EdgeFit fit;
  fit.line = {n.x(), n.y(), -(n.x() * l[2] + n.y() * l[3])};
  double ss = 0;
  for (const cv::Point2f& p : pts) {
    const double r = fit.line.A * p.x + fit.line.B * p.y + fit.line.C;
    ss += r * r;
  }
  fit.points = static_cast<int>(pts.size());
  fit.rms_px = std::sqrt(ss / static_cast<double>(pts.size()));
  return fit;
}

Eigen::Vector2d close_far_end(const GrayView& img, const LineFrame& f, const Extent& e, double sign,
                              double threshold) {
  if (!e.found) return e.far;
  ProbeConfig near_line;
  near_line.offset_min = 1;
  near_line.offset_max = 2;
  double last = e.s_far;
  bool any = false;
  for (double s = e.s_far - 4; s <= e.s_far + 1e-9; s += 0.25) {
    if (sign * signed_contrast(img, f, s, near_line) >= threshold) {
      last = s;
      any = true;
    }
  }
  return any ? f.at(last) : e.far;
}

std::optional<Eigen::Vector2d> refine_end(const GrayView& img, const LineFrame& f, const Extent& e, double sign,
                                          double mid_gray, double search_px) {
  if (!e.found || std::abs(f.t.x()) < 0.1) return std::nullopt;
  const double du = f.t.x() > 0 ? 1.0 : -1.0;  // from the wall toward beyond its end
  double sum = 0;
  int rows = 0;
  for (int k = 2; k <= 5; ++k) {
    const double v = e.far.y() - k;
    if (v < 1) break;
    double prev = sign * (sample(img, e.far.x() - du * search_px, v) - mid_gray);
    if (prev <= 0) continue;  // not on the wall there
    for (double o = -search_px + 1; o <= search_px; o += 1.0) {
      const double g = sign * (sample(img, e.far.x() + du * o, v) - mid_gray);
      if (g < 0) {
        sum += e.far.x() + du * (o - 1 + prev / (prev - g));
        ++rows;
        break;
      }
      prev = g;
    }
  }
  if (rows < 2) return std::nullopt;
  const double u = sum / rows;
  const Eigen::Vector2d end = f.at((u - f.p0.x()) / f.t.x());
  if ((end - e.far).norm() > search_px) return std::nullopt;
  return end;
}

}  // namespace hibre::lines
