# avoid: AVOID's potential fields (Khatib 1986; Khatib and Chatila 1995) with
# the escapes a reactive field needs, as a pure core (Eigen and the robot model
# only). Its module process comes with the runtime's typed handles; its
# benchmark (bench_avoid) and closed-loop tests in the simulator are in
# bench/barn, the layer that may use the simulator.
add_library(hibre_avoid_core STATIC config.cpp points.cpp field.cpp planner.cpp avoid.cpp recovery.cpp)
# Headers are included as "avoid/<name>.hpp".
target_include_directories(hibre_avoid_core PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_link_libraries(hibre_avoid_core PUBLIC hibre_robot Eigen3::Eigen)
hibre_warnings(hibre_avoid_core)

hibre_gtest(hibre_avoid_test
  test/scan_builder.cpp
  test/points_test.cpp
  test/field_test.cpp
  test/avoid_test.cpp
  test/planner_test.cpp
  test/fast_paths_test.cpp)
target_link_libraries(hibre_avoid_test PRIVATE hibre_avoid_core)

# The module process (avoid_module.hpp): the core behind the runtime.
add_library(hibre_avoid_module STATIC avoid_module.cpp)
target_link_libraries(hibre_avoid_module PUBLIC hibre_avoid_core hibre_robot_parameter hibre_runtime)
hibre_warnings(hibre_avoid_module)

add_executable(hibre-avoid main.cpp)
target_link_libraries(hibre-avoid PRIVATE hibre_avoid_module)
hibre_warnings(hibre-avoid)

hibre_gtest(hibre_avoid_module_test test/avoid_module_test.cpp test/scan_builder.cpp)
target_link_libraries(hibre_avoid_module_test PRIVATE hibre_avoid_module hibre_runtime_testing)
