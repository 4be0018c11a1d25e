# hibre-cli: status, list, call, watch, publish, clock, bench.
add_executable(hibre-cli
  main.cpp cli_common.cpp cmd_status.cpp cmd_list.cpp cmd_call.cpp cmd_watch.cpp
  cmd_publish.cpp cmd_clock.cpp cmd_bench.cpp)
target_link_libraries(hibre-cli PRIVATE hibre_runtime hibre_lcm_schema hibre_safe_text CLI11::CLI11)
target_compile_definitions(hibre-cli PRIVATE HIBRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(hibre-cli PRIVATE ${PROJECT_SOURCE_DIR}/tools)
hibre_warnings(hibre-cli)
