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

#include "spec.hpp"

namespace hibre::sick {

inline const char* const kDefaultLaserChannel = "HIBRE_HW/laser";

// hibre.hw_laser_t, decoded without throwing. lcm-gen's decode resizes the
// ranges to n before it checks the buffer, so a message with n < 0 throws
// std::length_error from inside the bus callback, which would end the
// process; this one refuses it like any malformed message.
struct GuardedLaser : hibre::hw_laser_t {
  int decode(const void* buf, int offset, int maxlen) {
    try {
      return hibre::hw_laser_t::decode(buf, offset, maxlen);
    } catch (const std::exception&) {
      return -1;
    }
  }
};

rt::ModuleSpec make_spec();

}  // namespace hibre::sick
