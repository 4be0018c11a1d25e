# Shared benchmark reporting. Each part contributes a bench function in its own
# library; the hibre-bench-* executables that `./hibre bench NAME` runs are here.
add_library(hibre_bench_report STATIC report.cpp)
target_include_directories(hibre_bench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hibre_bench_report PRIVATE nlohmann_json::nlohmann_json)
hibre_warnings(hibre_bench_report)

add_executable(hibre-bench-runtime bench_runtime.cpp)
target_link_libraries(hibre-bench-runtime PRIVATE hibre_bench_report hibre_runtime hibre_example
                      CLI11::CLI11 Threads::Threads)
hibre_warnings(hibre-bench-runtime)

# The parts' benchmark functions, gathered per `hibre bench NAME`.
if(EXISTS ${PROJECT_SOURCE_DIR}/sim/app/bench_sim.hpp)
  add_executable(hibre-bench-sim bench_sim_main.cpp)
  target_link_libraries(hibre-bench-sim PRIVATE hibre_sim_world_bench hibre_sim_render_bench
                        hibre_sim_bench hibre_bench_report CLI11::CLI11)
  hibre_warnings(hibre-bench-sim)
endif()
add_executable(hibre-bench-servo bench_servo_main.cpp)
target_link_libraries(hibre-bench-servo PRIVATE hibre_servo_bench hibre_tracker_bench
                      hibre_bench_report CLI11::CLI11)
hibre_warnings(hibre-bench-servo)

# BARN in process: the AVOID core driving the simulator core (bench/barn).
if(EXISTS ${PROJECT_SOURCE_DIR}/sim/app/simulator.hpp AND EXISTS ${PROJECT_SOURCE_DIR}/modules/avoid/avoid.hpp)
  add_subdirectory(barn)
  add_executable(hibre-bench-barn-core bench_barn_main.cpp)
  target_link_libraries(hibre-bench-barn-core PRIVATE hibre_barn hibre_barn_bench hibre_bench_report
                        CLI11::CLI11 Threads::Threads)
  target_compile_definitions(hibre-bench-barn-core PRIVATE
    HIBRE_BARN_DATA_DIR="${PROJECT_SOURCE_DIR}/sim/worlds/barn")
  hibre_warnings(hibre-bench-barn-core)
endif()
