# The robot model of the paper's Section V: geometry and limits (YAML presets),
# base kinematics (eq. 13), the camera Jacobian (eq. 14-15) and what the
# camera sees of the floor (floor_view.hpp). A pure core.
add_library(hibre_robot STATIC
  floor_view.cpp
  geometry.cpp
  geometry_yaml.cpp
  joint_limits.cpp
  kinematics.cpp)
target_include_directories(hibre_robot PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(hibre_robot PUBLIC hibre_strict_yaml hibre_safe_text Eigen3::Eigen yaml-cpp)
target_compile_definitions(hibre_robot PRIVATE
  HIBRE_ROBOT_PRESETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/presets")
hibre_warnings(hibre_robot)

find_package(VISP REQUIRED)
hibre_gtest(hibre_robot_test
  test/floor_view_test.cpp
  test/kinematics_test.cpp
  test/visp_pioneer_pan_test.cpp
  test/geometry_yaml_test.cpp)
target_link_libraries(hibre_robot_test PRIVATE hibre_robot ${VISP_LIBRARIES})
target_include_directories(hibre_robot_test SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
