# Input checks shared by the servo and pancomp cores (a pure library).
add_library(hibre_checks STATIC checks.cpp)
# Included as "checks/checks.hpp".
target_include_directories(hibre_checks PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(hibre_checks PUBLIC Eigen3::Eigen)
hibre_warnings(hibre_checks)

hibre_gtest(hibre_checks_test test/test_checks.cpp)
target_link_libraries(hibre_checks_test PRIVATE hibre_checks)
