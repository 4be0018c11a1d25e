# What a run is made of, as pure code (no LCM, no processes, no clock): the
# run plan (command lines, restart policies, lockstep members), the modules'
# interfaces (checks and argument encoding), liveness, the lockstep follower, the
# figures from the ground truth, the summary, the progress line.
add_library(hibre_run STATIC
  run_plan.cpp
  interface_book.cpp
  liveness.cpp
  lockstep_follower.cpp
  figures.cpp
  summary.cpp
  progress.cpp
  run_paths.cpp
  run_state.cpp
  run_waits.cpp
  log_filter.cpp)
# Included as "run/run_plan.hpp".
target_include_directories(hibre_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hibre_run PUBLIC hibre_mission hibre_launcher hibre_lcm_schema
                      nlohmann_json::nlohmann_json)
hibre_warnings(hibre_run)

add_subdirectory(test)
