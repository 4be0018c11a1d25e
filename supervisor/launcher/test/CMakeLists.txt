hibre_gtest(hibre_launcher_test
  process_helpers.cpp
  restart_policy_test.cpp
  launcher_test.cpp
  restart_test.cpp
  orphan_test.cpp)
target_link_libraries(hibre_launcher_test PRIVATE hibre_launcher)
