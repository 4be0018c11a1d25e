#pragma once
// The sick module ("sick", executable hibre-sick): the laser driver. Its
// declaration is make_spec() in sick_module.cpp; the logic is the pure core
// scan_filter.hpp.
//
//   input    laser  hibre.hw_laser_t  HIBRE_HW/laser
//   poster   scan   hibre.scan_t      HIBRE/sick/scan, when a new sweep came (at most rate_hz)
//   period   25 ms (the SICK LMS200's cycle in the paper)
#include <string>

#include <hibre/hw_laser_t.hpp>

#include "runtime/spec.hpp"

namespace hibre::sick {

inline const char* const kDefaultLaserChannel = "HIBRE_HW/laser";

rt::ModuleSpec make_spec();

}  // namespace hibre::sick
