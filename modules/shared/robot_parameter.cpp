#include "shared/robot_parameter.hpp"

#include <exception>
#include <optional>

#include "robot/geometry_yaml.hpp"

namespace hibre::robot {

rt::Param<std::string> declare_robot_parameter(rt::ModuleSpec& spec, const std::string& doc) {
  return spec.param<std::string>(
      "robot", kDefaultRobot, doc, [](const nlohmann::json& v) -> std::optional<std::string> {
        try {
          load_robot(v.get<std::string>());
          return std::nullopt;
        } catch (const std::exception& e) {
          return std::string("is not a usable robot: ") + e.what();
        }
      });
}

}  // namespace hibre::robot
