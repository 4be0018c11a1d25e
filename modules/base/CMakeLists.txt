# base: the robot's wheel and pan driver (issue 3). hibre_base_core is the pure
# core (limits, watchdog, odometry, command arbitration: no LCM, no clock);
# hibre_base declares the module on the runtime; hibre-base is the process.
add_library(hibre_base_core STATIC limiter.cpp odometry.cpp safety.cpp driver.cpp)
# Headers are included as "base/<name>.hpp".
target_include_directories(hibre_base_core PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_link_libraries(hibre_base_core PUBLIC hibre_robot)
hibre_warnings(hibre_base_core)

add_library(hibre_base STATIC base_module.cpp)
target_link_libraries(hibre_base PUBLIC hibre_base_core hibre_robot_parameter hibre_runtime)
hibre_warnings(hibre_base)

add_executable(hibre-base main.cpp)
target_link_libraries(hibre-base PRIVATE hibre_base CLI11::CLI11)
hibre_warnings(hibre-base)

hibre_gtest(hibre_base_test
  test/limiter_test.cpp
  test/odometry_test.cpp
  test/driver_test.cpp
  test/safety_test.cpp
  test/base_module_test.cpp)
target_link_libraries(hibre_base_test PRIVATE hibre_base hibre_runtime_testing)
