#pragma once
// Conversions between the simulator's plain outputs and their LCM messages.
#include <hibre/ground_truth_t.hpp>
#include <hibre/hw_encoders_t.hpp>
#include <hibre/hw_laser_t.hpp>
#include <hibre/image_t.hpp>

#include <string>

#include "app/simulator.hpp"

namespace hibre::sim {

hibre::ground_truth_t to_message(const GroundTruth& t);
hibre::hw_encoders_t to_message(const Encoders& e);
void to_message(const world::LaserScan& scan, float range_max, int64_t utime, hibre::hw_laser_t& out);
// format: image_codec::kGray8 (the pixels as they are) or kPng (compressed).
void to_message(const render::Image8& frame, int64_t utime, const std::string& format,
                hibre::image_t& out);

}  // namespace hibre::sim
