# pancomp: pan compensation (eq. 10, 17, 18) and the mu-blend (eq. 11-12).
# hibre_pancomp_core is the pure core (Eigen and libs/checks); hibre_pancomp_law
# adds q^rep (repulsive_command.hpp), which needs the interaction matrix of the
# servo's core and the robot's Jacobian; hibre-pancomp is the process.
add_library(hibre_pancomp_core STATIC
  mu_blend.cpp
  pan_compensation.cpp)
# Headers are included as "pancomp/<name>.hpp".
target_include_directories(hibre_pancomp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hibre_pancomp_core PUBLIC Eigen3::Eigen PRIVATE hibre_checks)
hibre_warnings(hibre_pancomp_core)

add_library(hibre_pancomp_law STATIC repulsive_command.cpp)
target_link_libraries(hibre_pancomp_law PUBLIC hibre_pancomp_core hibre_servo_core hibre_robot)
hibre_warnings(hibre_pancomp_law)

add_library(hibre_pancomp_module STATIC pancomp_module.cpp)
target_link_libraries(hibre_pancomp_module PUBLIC hibre_pancomp_law hibre_robot_parameter hibre_runtime)
hibre_warnings(hibre_pancomp_module)

add_executable(hibre-pancomp main.cpp)
target_link_libraries(hibre-pancomp PRIVATE hibre_pancomp_module)
hibre_warnings(hibre-pancomp)

hibre_gtest(hibre_pancomp_test
  test/test_pan_compensation.cpp
  test/test_mu_blend.cpp)
target_link_libraries(hibre_pancomp_test PRIVATE hibre_pancomp_core hibre_servo_core)

hibre_gtest(hibre_pancomp_module_test test/test_pancomp_module.cpp)
target_link_libraries(hibre_pancomp_module_test PRIVATE hibre_pancomp_module hibre_runtime_testing)
