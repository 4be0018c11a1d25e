# hibre-supervisor: the LCM side of the supervisor (bus, recorder, requests,
# the run loop); the logic is in ../mission and ../run.
add_library(hibre_supervisor_app STATIC
  console.cpp
  recorder.cpp
  interface_probe.cpp
  request_link.cpp
  mission_run.cpp
  mission_run_io.cpp
  mission_run_report.cpp
  run_folder.cpp)
target_include_directories(hibre_supervisor_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(spdlog REQUIRED)
target_link_libraries(hibre_supervisor_app PUBLIC hibre_run hibre_runtime spdlog::spdlog)
hibre_warnings(hibre_supervisor_app)

add_executable(hibre-supervisor main.cpp)
# The world's loader (sim/world) checks the world before anything starts.
target_link_libraries(hibre-supervisor PRIVATE hibre_supervisor_app hibre_sim_world CLI11::CLI11)
target_compile_definitions(hibre-supervisor PRIVATE HIBRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hibre_warnings(hibre-supervisor)

hibre_gtest(hibre_supervisor_app_test test/interface_probe_test.cpp test/run_folder_test.cpp)
target_link_libraries(hibre_supervisor_app_test PRIVATE hibre_supervisor_app)
