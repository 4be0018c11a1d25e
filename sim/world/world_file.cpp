#include "world/world_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <system_error>

#include "robot/geometry_yaml.hpp"
#include "strict_yaml/load.hpp"
#include "strict_yaml/map.hpp"
#include "world/barn.hpp"
#include "world/collision.hpp"

namespace hibre::world {

namespace {

using strict_yaml::Error;
using strict_yaml::Map;
namespace fs = std::filesystem;

std::string item(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

uint8_t gray(const Map& m, const std::string& key, uint8_t fallback) {
  return static_cast<uint8_t>(m.optional_integer_in(key, 0, 255).value_or(fallback));
}

// Relative paths in a world file are relative to the file itself, so that a
// world and its data (e.g. barn/) move together.
std::string resolve(const std::string& path, const std::string& world_file) {
  const fs::path p(path);
  return p.is_absolute() ? path : (fs::path(world_file).parent_path() / p).lexically_normal().string();
}

// Far-away geometry is a typo (1e30 for 1.3): beyond this the obstacle grid
// and the laser's 8 m would make no sense, and doubles lose the millimetres.
constexpr double kMaxExtent = 10000;  // m from the origin

void check_extent(const Map& m, const std::string& key, const Vec2& p) {
  if (std::abs(p.x()) > kMaxExtent || std::abs(p.y()) > kMaxExtent) {
    m.fail(key, "is more than " + std::to_string(static_cast<int>(kMaxExtent)) +
                    " m from the origin: a world must fit within 10 km");
  }
}

void check_boundary_visible(const Map& m, uint8_t g, const Appearance& a) {
  if (std::abs(int(g) - int(a.floor_gray)) < kMinBoundaryContrast) {
    m.fail("gray", "is " + std::to_string(g) + ", too close to floor_gray " + std::to_string(a.floor_gray) +
                       ": the wall/floor boundary must be visible (|difference| >= " +
                       std::to_string(kMinBoundaryContrast) + ")");
  }
}

RobotSetup read_robot(const Map& m, const std::string& file) {
  RobotSetup r;
  const bool preset = m.has("preset"), geometry_file = m.has("file");
  if (preset && geometry_file) m.fail("file", "cannot be given together with 'preset'");
  if (geometry_file) {
    r.preset.clear();
    r.file = resolve(m.text("file"), file);
    r.geometry = robot::load_geometry(r.file);
  } else {
    r.preset = m.optional_text("preset").value_or(r.preset);
    try {
      r.geometry = robot::load_preset(r.preset);
    } catch (const std::invalid_argument& e) {
      m.fail("preset", std::string("names no usable robot preset: ") + e.what());
    }
  }
  const Map start = m.map("start", {"x", "y", "theta", "pan"});
  r.start.x = start.number("x");
  r.start.y = start.number("y");
  r.start.theta = start.optional_number("theta").value_or(0);
  r.start_pan = start.optional_number("pan").value_or(0);
  check_extent(start, "x", Vec2(r.start.x, 0));
  check_extent(start, "y", Vec2(0, r.start.y));
  if (r.start_pan < r.geometry.pan_min || r.start_pan > r.geometry.pan_max) {
    start.fail("pan", "is outside the robot's pan limits");
  }
  return r;
}

Wall read_wall(const Map& m, const Appearance& a) {
  Wall w;
  w.from = m.vec2("from");
  w.to = m.vec2("to");
  check_extent(m, "from", w.from);
  check_extent(m, "to", w.to);
  if ((w.to - w.from).norm() < 1e-9) m.fail("to", "must differ from 'from'");
  w.thickness = m.optional_positive("thickness").value_or(w.thickness);
  w.height = m.optional_positive("height").value_or(w.height);
  w.gray = gray(m, "gray", w.gray);
  check_boundary_visible(m, w.gray, a);
  return w;
}

PolygonObstacle read_polygon(const Map& m, const Appearance& a) {
  PolygonObstacle p;
  p.vertices = m.points("vertices");
  for (const Vec2& v : p.vertices) check_extent(m, "vertices", v);
  if (p.vertices.size() < 3) m.fail("vertices", "needs at least 3 vertices");
  if (!is_simple(p.vertices)) m.fail("vertices", "must form a simple polygon (no crossing or repeated edges)");
  if (std::abs(signed_area(p.vertices)) < 1e-12) m.fail("vertices", "enclose no area");
  if (signed_area(p.vertices) < 0) std::reverse(p.vertices.begin(), p.vertices.end());
  p.height = m.optional_positive("height").value_or(p.height);
  p.gray = gray(m, "gray", p.gray);
  check_boundary_visible(m, p.gray, a);
  return p;
}

CircleObstacle read_circle(const Map& m) {
  CircleObstacle c;
  c.circle.centre = m.vec2("centre");
  c.circle.radius = m.positive("radius");
  check_extent(m, "centre", c.circle.centre);
  check_extent(m, "radius", Vec2(c.circle.radius, 0));
  c.height = m.optional_positive("height").value_or(c.height);
  c.gray = gray(m, "gray", c.gray);
  return c;
}

void read_barn(const Map& m, const std::string& file, World& w) {
  BarnSource b;
  b.grids_file = resolve(m.text("grids"), file);
  b.index = static_cast<int>(m.integer_in("world", 0, std::numeric_limits<int>::max()));
  b.containment = m.optional_boolean("containment").value_or(true);
  const double height = m.optional_positive("height").value_or(1.0);
  const uint8_t g = gray(m, "gray", 90);
  BarnGrid grid;
  try {
    grid = load_barn_grid(b.grids_file, b.index);
  } catch (const Error& e) {
    m.fail_here(e.what());  // which world file asked for it, and where
  }
  auto add = [&](const Vec2& centre) { w.circles.push_back({Circle{centre, kBarnRadius}, height, g}); };
  for (const auto& c : barn_cylinder_centres(grid)) add(c);
  if (b.containment) {
    for (const auto& c : barn_containment_centres()) add(c);
  }
  w.barn = b;
}

Target read_target(const Map& m) {
  Target t;
  t.centre = m.vec3("centre");
  check_extent(m, "centre", t.centre.head<2>());
  t.yaw = m.number("yaw");
  t.width = m.optional_positive("width").value_or(t.width);
  t.height = m.optional_positive("height").value_or(t.height);
  t.gray = gray(m, "gray", t.gray);
  if (t.centre.z() - t.height / 2 < 0) m.fail("centre", "puts the plate below the floor (z - height/2 < 0)");
  if (!m.has("dots") || m.node("dots").IsMap()) {
    // The paper's target: 4 dots on a square.
    double spacing = 0.2, radius = 0.02;
    uint8_t dot_gray = 20;
    if (m.has("dots")) {
      const Map d = m.map("dots", {"spacing", "radius", "gray"});
      spacing = d.optional_positive("spacing").value_or(spacing);
      radius = d.optional_positive("radius").value_or(radius);
      dot_gray = gray(d, "gray", dot_gray);
    }
    const double s = spacing / 2;
    for (const Vec2& c : {Vec2(-s, -s), Vec2(s, -s), Vec2(s, s), Vec2(-s, s)}) {
      t.dots.push_back({c, radius, dot_gray});
    }
  } else {
    const YAML::Node list = m.list("dots");
    if (list.size() == 0) m.fail("dots", "needs at least one dot");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Map d(list[i], m.file(), m.path(item("dots", i)), {"at", "radius", "gray"});
      t.dots.push_back({d.vec2("at"), d.optional_positive("radius").value_or(0.02), gray(d, "gray", 20)});
    }
  }
  for (std::size_t i = 0; i < t.dots.size(); ++i) {
    const auto& d = t.dots[i];
    if (std::abs(d.centre.x()) + d.radius > t.width / 2 || std::abs(d.centre.y()) + d.radius > t.height / 2) {
      m.fail("dots", "dot " + std::to_string(i) + " does not fit on the plate");
    }
  }
  return t;
}

// Each item of the list `key` (if written), read as a map of `known` keys.
template <class F>
void read_list(const Map& top, const std::string& key, const std::vector<std::string>& known,
               F read_one) {
  if (!top.has(key)) return;
  const YAML::Node list = top.list(key);
  for (std::size_t i = 0; i < list.size(); ++i) read_one(Map(list[i], top.file(), item(key, i), known));
}

// A world file is a few kB; thousands of obstacles belong in a grids file
// (barn:). The limit keeps a wrong file (a log, a 100 MB dump) from being
// parsed for minutes before it is refused.
constexpr std::uintmax_t kMaxFileBytes = 1u << 20;

// Refuses, before parsing, a file too large to be a world.
void check_size(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return;  // missing or unreadable: load_file says which
  if (size > kMaxFileBytes) {
    throw Error({path, 0, 0}, "is " + std::to_string(size / 1000000) + " MB: a world file may have at most " +
                                 std::to_string(kMaxFileBytes >> 20) +
                                 " MB (many obstacles belong in a grids file, see 'barn')");
  }
}

// Refuses a file that is not a mapping at all, saying so in words.
void check_top(const YAML::Node& top, const std::string& path) {
  if (top.IsNull() || !top.IsDefined()) {
    throw Error({path, 1, 0}, "is empty: a world file needs at least 'robot:' (see sim/worlds/*.yaml)");
  }
  if (!top.IsMap()) {
    throw Error(strict_yaml::mark_of(top, path),
                "must be a mapping of the world's keys (robot:, walls:, targets:, ...)");
  }
}

// A heading (rad) along which a ray from `from` hits nothing, if there is
// one: the walls do not enclose that point. 0.5 degree steps see a 0.8 m
// door from 90 m away.
std::optional<double> open_heading(const ObstacleMap& map, const Vec2& from) {
  constexpr int kRays = 720;
  for (int i = 0; i < kRays; ++i) {
    const double a = 2 * M_PI * i / kRays;
    if (map.raycast(from, Vec2(std::cos(a), std::sin(a)), 1e6) == kNoHit) return a;
  }
  return std::nullopt;
}

std::string obstacle_name(const World& w, const ObstacleRef& ref) {
  if (ref.kind == ObstacleRef::Kind::circle) {
    const Circle& c = w.circles[ref.index].circle;
    return "the cylinder at (" + std::to_string(c.centre.x()) + ", " + std::to_string(c.centre.y()) + ")";
  }
  if (ref.index < static_cast<int>(w.walls.size())) return item("walls", ref.index);
  return item("polygons", ref.index - w.walls.size());
}

}  // namespace

World load_world(const std::string& path) {
  check_size(path);
  const YAML::Node root = strict_yaml::load_file(path);
  check_top(root, path);
  const Map top(root, path, "",
                {"name", "appearance", "robot", "walls", "polygons", "circles", "barn", "targets", "goal"});
  World w;
  w.file = path;
  w.name = top.optional_text("name").value_or(fs::path(path).stem().string());
  if (top.has("appearance")) {
    const Map a = top.map("appearance", {"floor_gray", "background_gray"});
    w.appearance.floor_gray = gray(a, "floor_gray", w.appearance.floor_gray);
    w.appearance.background_gray = gray(a, "background_gray", w.appearance.background_gray);
  }
  const Map robot = top.map("robot", {"preset", "file", "start"});
  w.robot = read_robot(robot, path);
  read_list(top, "walls", {"from", "to", "thickness", "height", "gray"},
            [&](const Map& m) { w.walls.push_back(read_wall(m, w.appearance)); });
  read_list(top, "polygons", {"vertices", "height", "gray"},
            [&](const Map& m) { w.polygons.push_back(read_polygon(m, w.appearance)); });
  read_list(top, "circles", {"centre", "radius", "height", "gray"},
            [&](const Map& m) { w.circles.push_back(read_circle(m)); });
  if (top.has("barn")) read_barn(top.map("barn", {"grids", "world", "containment", "height", "gray"}), path, w);
  read_list(top, "targets", {"centre", "yaw", "width", "height", "gray", "dots"},
            [&](const Map& m) { w.targets.push_back(read_target(m)); });
  if (top.has("goal")) {
    const Map g = top.map("goal", {"position", "radius"});
    w.goal = Goal{g.vec2("position"), g.optional_positive("radius").value_or(1.0)};
    check_extent(g, "position", w.goal->position);
  }

  // A run that starts in collision would fail at once: say so here instead.
  const ObstacleMap map = build_obstacle_map(w);
  if (const auto hit = first_collision(map, w.robot.geometry.footprint, w.robot.start)) {
    robot.fail("start", "puts the robot's footprint in collision with " + obstacle_name(w, *hit));
  }
  // A start outside the walls (a wrong coordinate, most often) lets the robot
  // leave the world. A room with a door is open too, and legitimate: a
  // warning. Worlds without walls (BARN's cylinders) are open by design.
  if (!w.walls.empty()) {
    if (const auto heading = open_heading(map, Vec2(w.robot.start.x, w.robot.start.y))) {
      const Error warning(robot.where("start"),  // formatted as errors are
                          robot.path("start") + ": is not enclosed by the walls: nothing stops the robot heading " +
                              std::to_string(*heading) + " rad (is it outside the room, or the room open?)");
      w.warnings.push_back(warning.what());
    }
  }
  return w;
}

}  // namespace hibre::world
