#pragma once
// Collision test and clearance of the robot's footprint (robot::Footprint, a
// circle or a simple polygon in the base frame) placed at a pose, against every
// obstacle of an ObstacleMap. Contact counts as collision: the BARN protocol
// fails a run on "any contact with an obstacle".
#include <optional>
#include <vector>

#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"
#include "world/obstacle_map.hpp"

namespace hibre::world {

struct ObstacleRef {
  enum class Kind { circle, polygon } kind = Kind::circle;
  int index = -1;  // into ObstacleMap::circles() or ::polygons()
};

// The footprint in world coordinates.
struct PlacedFootprint {
  bool is_circle = true;
  Vec2 centre{0, 0};  // C
  double radius = 0;
  std::vector<Vec2> polygon;
  Vec2 lo{0, 0}, hi{0, 0};  // bounding box
};
PlacedFootprint place(const robot::Footprint& footprint, const robot::BasePose& pose);

// Distance between the footprint's area and an obstacle's area (0 when they overlap).
double distance_to_circle(const PlacedFootprint& f, const Circle& c);
double distance_to_polygon(const PlacedFootprint& f, const std::vector<Vec2>& polygon);

// The first obstacle found touching the footprint, if any (uses the grid).
std::optional<ObstacleRef> first_collision(const ObstacleMap& map, const robot::Footprint& footprint,
                                           const robot::BasePose& pose);
inline bool collides(const ObstacleMap& map, const robot::Footprint& footprint,
                     const robot::BasePose& pose) {
  return first_collision(map, footprint, pose).has_value();
}

// Smallest distance from the footprint to any obstacle (0 in collision,
// kNoHit in a world without obstacles), and which obstacle it is.
struct Clearance {
  double distance = kNoHit;
  std::optional<ObstacleRef> nearest;
};
Clearance clearance(const ObstacleMap& map, const robot::Footprint& footprint,
                    const robot::BasePose& pose);

}  // namespace hibre::world
