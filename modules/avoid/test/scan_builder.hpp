#pragma once
// Hand-made scans for the avoid tests: a 361-beam, 180-degree, 8 m scan
// (the SICK of the paper) in which obstacles are placed by their exact ranges,
// so that expected forces can be worked out by hand.
#include <vector>

#include "avoid/points.hpp"

namespace hibre::avoid::test {

struct ScanBuilder {
  explicit ScanBuilder(int beams = 361, double range_max = 8.0);
  std::vector<float> ranges;
  std::vector<int8_t> valid;
  double angle_min, angle_increment, range_max;

  // The beam nearest the bearing of p (laser frame) reads |p|, if nearer.
  ScanBuilder& point(double x, double y);
  // A wall along the line x = x0 (x0 > 0: across the way ahead), every beam.
  ScanBuilder& wall_across(double x0);
  // A wall along the line y = y0 (parallel to the laser's x axis).
  ScanBuilder& wall_along(double y0);
  ScanView view() const;
};

}  // namespace hibre::avoid::test
