#include "servo/wall_tasks.hpp"

#include <algorithm>
#include <memory>

#include "servo/wall_task_base.hpp"

namespace hibre::servo {

std::vector<std::string> servo_tasks_but(const std::string& self) {
  std::vector<std::string> all{"GotoObject", "FollowWall", "TurnCorner"};
  all.erase(std::remove(all.begin(), all.end(), self), all.end());
  return all;
}

void declare_wall_tasks(rt::ModuleSpec& spec, const ServoHandles& handles) {
  namespace v = rt::validators;
  auto io = std::make_shared<WallIO>(WallIO{
      handles,
      spec.param<double>("max_line_age_s", 0.5, "a line poster older than this is not used", v::positive()),
      spec.param<double>("max_line_gap_s", 0.6,
                         "FollowWall goes on with its last command through a gap in the line this long, then "
                         "line_lost",
                         v::positive()),
      spec.input<hibre::line_t>("line", kDefaultLineChannel, "the line tracker's poster: the wall/floor boundary"),
      spec.poster<hibre::wall_state_t>("wall", "FollowWall's and TurnCorner's line, goal, estimates and command"),
      std::make_shared<WallMemory>(),
  });
  spec.exception(kLineLost, "the line tracker lost the wall's line (or its poster stopped coming)")
      .exception(kNoCorner, "TurnCorner: no wall's end known; FollowWall: none seen within distance_m")
      .exception(kLineNotFound, "TurnCorner: no line along the next face after the turn");
  declare_follow_wall(spec, io);
  declare_turn_corner(spec, io);
}

}  // namespace hibre::servo
