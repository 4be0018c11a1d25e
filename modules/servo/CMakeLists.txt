# servo: the gain-scheduled IBVS law of the paper's Section II.
# hibre_servo_core is the pure core (Eigen only); the LCM module wires it later.
add_library(hibre_servo_core STATIC
  depth_estimate.cpp
  gain_schedule.cpp
  interaction.cpp
  servo_law.cpp
  task_guard.cpp)
# Headers are included as "servo/<name>.hpp".
target_include_directories(hibre_servo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hibre_servo_core PUBLIC Eigen3::Eigen hibre_checks hibre_safe_text)
hibre_warnings(hibre_servo_core)

# The module process: the core behind the component runtime (servo_module.hpp).
add_library(hibre_servo_module STATIC goto_request.cpp servo_module.cpp)
target_link_libraries(hibre_servo_module PUBLIC hibre_servo_core hibre_pancomp_core hibre_robot_parameter hibre_runtime)
hibre_warnings(hibre_servo_module)

add_executable(hibre-servo main.cpp)
target_link_libraries(hibre-servo PRIVATE hibre_servo_module)
hibre_warnings(hibre-servo)

# ViSP is the oracle of the tests only (the benchmark is in bench/servo). Its
# package config adds -fopenmp (and more) to CMAKE_CXX_FLAGS of the directory
# that finds it, which would make the core's Eigen products multi-threaded and
# its users need libgomp: finding it inside a function keeps that change local.
function(hibre_servo_visp_targets)
  find_package(VISP REQUIRED)


  hibre_gtest(hibre_servo_test
    test/visp_oracle.cpp
    test/test_depth_estimate.cpp
    test/test_gain_schedule.cpp
    test/test_interaction.cpp
    test/test_servo_law.cpp
    test/test_closed_loop.cpp
    test/test_task_guard.cpp)
  target_link_libraries(hibre_servo_test PRIVATE hibre_servo_core ${VISP_LIBRARIES})
  target_include_directories(hibre_servo_test SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
endfunction()
hibre_servo_visp_targets()

hibre_gtest(hibre_servo_module_test test/test_servo_module.cpp test/test_servo_tasks.cpp test/test_servo_blend.cpp)
target_link_libraries(hibre_servo_module_test PRIVATE hibre_servo_module hibre_runtime_testing)
