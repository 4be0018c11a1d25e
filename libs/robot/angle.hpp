#pragma once
// Angles: the one wrapping every part of hibre uses (poses, pan, image lines).
#include <cmath>

namespace hibre::robot {

// An angle wrapped into (-pi, pi]: pi stays pi, -pi becomes pi.
inline double wrap_angle(double a) {
  a = std::remainder(a, 2 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2 * M_PI : a;
}

}  // namespace hibre::robot
