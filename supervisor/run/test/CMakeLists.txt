hibre_gtest(hibre_run_test
  run_plan_test.cpp
  interface_book_test.cpp
  liveness_test.cpp
  lockstep_follower_test.cpp
  figures_test.cpp
  summary_test.cpp
  progress_test.cpp
  run_state_test.cpp
  run_waits_test.cpp
  log_filter_test.cpp)
target_link_libraries(hibre_run_test PRIVATE hibre_run hibre_runtime)
target_compile_definitions(hibre_run_test PRIVATE
  HIBRE_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/supervisor/missions"
  HIBRE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/sim/worlds")
