# hibre-supervisor: the LCM side of the supervisor (bus, recorder, requests,
# the run loop); the logic is in ../mission and ../run.
add_executable(hibre-supervisor
  main.cpp
  console.cpp
  recorder.cpp
  interface_probe.cpp
  request_link.cpp
  mission_run.cpp
  mission_run_io.cpp
  mission_run_report.cpp)
target_include_directories(hibre-supervisor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hibre-supervisor PRIVATE hibre_run hibre_runtime CLI11::CLI11)
target_compile_definitions(hibre-supervisor PRIVATE HIBRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hibre_warnings(hibre-supervisor)
