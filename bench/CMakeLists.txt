# Benchmarks: the top layer. Every benchmark has one pattern: a function
# `void bench_<name>(hibre::bench::Report&)` in bench/<part>/, compiled into a
# library hibre_bench_<part> that links the parts it measures (and ViSP, LCM...
# as anchors), and an executable hibre-bench-NAME that `./hibre bench NAME`
# runs, gathering those functions and printing one table (--json for figures).
add_library(hibre_bench_report STATIC report/report.cpp)
# Included as "report/report.hpp", "servo/bench_servo.hpp", ...
target_include_directories(hibre_bench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hibre_bench_report PRIVATE nlohmann_json::nlohmann_json)
hibre_warnings(hibre_bench_report)

# hibre_bench_part(PART SOURCES... LINKS libs...)
function(hibre_bench_part part)
  cmake_parse_arguments(B "" "" "SOURCES;LINKS" ${ARGN})
  add_library(hibre_bench_${part} STATIC ${B_SOURCES})
  target_link_libraries(hibre_bench_${part} PUBLIC hibre_bench_report PRIVATE ${B_LINKS})
  target_compile_definitions(hibre_bench_${part} PRIVATE
    HIBRE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/sim/worlds")
  hibre_warnings(hibre_bench_${part})
endfunction()

# ViSP is an anchor of several benchmarks. Its package config adds -fopenmp to
# CMAKE_CXX_FLAGS of the directory that finds it: finding it inside a function
# keeps that change local to the benchmarks that need it.
function(hibre_bench_visp_parts)
  find_package(VISP REQUIRED)
  hibre_bench_part(servo SOURCES servo/bench_servo.cpp LINKS hibre_servo_core ${VISP_LIBRARIES})
  target_include_directories(hibre_bench_servo SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
  hibre_bench_part(tracker SOURCES tracker/bench_tracker.cpp
                   LINKS hibre_tracker_core hibre_render ${VISP_LIBRARIES})
  target_include_directories(hibre_bench_tracker SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
  hibre_bench_part(render SOURCES render/bench_render.cpp LINKS hibre_render hibre_render_visp
                   hibre_image_codec)
  hibre_bench_part(lines SOURCES lines/bench_lines.cpp LINKS hibre_lines_core hibre_render ${VISP_LIBRARIES})
  target_include_directories(hibre_bench_lines SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
endfunction()
hibre_bench_visp_parts()
hibre_bench_part(sim SOURCES sim/bench_laser.cpp sim/bench_sim.cpp
                 LINKS hibre_sim_world hibre_sim_core)

add_executable(hibre-bench-runtime bench_runtime.cpp)
target_link_libraries(hibre-bench-runtime PRIVATE hibre_bench_report hibre_runtime hibre_example
                      CLI11::CLI11 Threads::Threads)
hibre_warnings(hibre-bench-runtime)

add_executable(hibre-bench-sim bench_sim_main.cpp)
target_link_libraries(hibre-bench-sim PRIVATE hibre_bench_sim hibre_bench_render CLI11::CLI11)
hibre_warnings(hibre-bench-sim)

add_executable(hibre-bench-servo bench_servo_main.cpp)
target_link_libraries(hibre-bench-servo PRIVATE hibre_bench_servo hibre_bench_tracker CLI11::CLI11)
hibre_warnings(hibre-bench-servo)

add_executable(hibre-bench-lines bench_lines_main.cpp)
target_link_libraries(hibre-bench-lines PRIVATE hibre_bench_lines CLI11::CLI11)
hibre_warnings(hibre-bench-lines)

add_subdirectory(lcmschema)

# BARN in process: the AVOID core driving the simulator core (bench/barn).
add_subdirectory(barn)
add_executable(hibre-bench-barn-core bench_barn_main.cpp)
target_link_libraries(hibre-bench-barn-core PRIVATE hibre_barn hibre_barn_bench hibre_bench_report
                      CLI11::CLI11 Threads::Threads)
target_compile_definitions(hibre-bench-barn-core PRIVATE
  HIBRE_BARN_DATA_DIR="${PROJECT_SOURCE_DIR}/sim/worlds/barn")
hibre_warnings(hibre-bench-barn-core)

# What the real-time pipeline benchmarks share: module processes on the wall
# clock, raw LCM's one hop (bench/pipeline).
add_library(hibre_bench_pipeline STATIC pipeline/pipeline.cpp)
target_link_libraries(hibre_bench_pipeline PUBLIC hibre_bench_report hibre_launcher hibre_runtime)
hibre_warnings(hibre_bench_pipeline)
# `./hibre bench avoid` (bench/avoid): needs bench/barn's hibre_barn_bench.
add_subdirectory(avoid)
# `./hibre bench camera` (bench/camera): a frame to the motors.
add_subdirectory(camera)

# BARN on the whole stack (`./hibre bench barn`): every trial a real `hibre
# run`, judged from its log's ground truth (bench/barn/campaign.hpp).
add_library(hibre_barn_campaign STATIC barn/campaign.cpp barn/truth_log.cpp)
target_link_libraries(hibre_barn_campaign PUBLIC hibre_barn nlohmann_json::nlohmann_json PRIVATE hibre_lcmtypes)
hibre_warnings(hibre_barn_campaign)
add_executable(hibre-bench-barn barn/barn_runner_main.cpp)
target_link_libraries(hibre-bench-barn PRIVATE hibre_barn_campaign CLI11::CLI11)
target_compile_definitions(hibre-bench-barn PRIVATE HIBRE_BARN_DATA_DIR="${PROJECT_SOURCE_DIR}/sim/worlds/barn")
hibre_warnings(hibre-bench-barn)
hibre_gtest(hibre_barn_campaign_test barn/test/campaign_test.cpp)
target_link_libraries(hibre_barn_campaign_test PRIVATE hibre_barn_campaign)
target_compile_definitions(hibre_barn_campaign_test PRIVATE HIBRE_BARN_DATA_DIR="${PROJECT_SOURCE_DIR}/sim/worlds/barn")

# Every benchmark and the whole system in one table (`./hibre bench all`).
add_library(hibre_bench_all_table STATIC all/table.cpp)
target_include_directories(hibre_bench_all_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hibre_bench_all_table PUBLIC nlohmann_json::nlohmann_json)
hibre_warnings(hibre_bench_all_table)
add_executable(hibre-bench-all all/bench_all_main.cpp)
target_link_libraries(hibre-bench-all PRIVATE hibre_bench_all_table CLI11::CLI11)
target_compile_definitions(hibre-bench-all PRIVATE HIBRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hibre_warnings(hibre-bench-all)
hibre_gtest(hibre_bench_all_test all/test/table_test.cpp)
target_link_libraries(hibre_bench_all_test PRIVATE hibre_bench_all_table)
