# pancomp: pan compensation (eq. 10, 17, 18) and the mu-blend (eq. 11-12).
# hibre_pancomp_core is the pure core (Eigen and libs/checks).
add_library(hibre_pancomp_core STATIC
  mu_blend.cpp
  pan_compensation.cpp)
# Headers are included as "pancomp/<name>.hpp".
target_include_directories(hibre_pancomp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hibre_pancomp_core PUBLIC Eigen3::Eigen PRIVATE hibre_checks)
hibre_warnings(hibre_pancomp_core)

hibre_gtest(hibre_pancomp_test
  test/test_pan_compensation.cpp
  test/test_mu_blend.cpp)
target_link_libraries(hibre_pancomp_test PRIVATE hibre_pancomp_core hibre_servo_core)
