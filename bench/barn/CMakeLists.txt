# bench/barn: the BARN protocol as library code (the top layer: it may use the
# simulator and the modules' cores): the protocol and score, BARN's reference
# path length, a generator of new worlds by BARN's rules, and one trial of the
# AVOID core in the simulator core. hibre-bench-barn-core (bench/) runs them.
add_library(hibre_barn STATIC protocol.cpp reference_path.cpp generator.cpp trial.cpp evaluate.cpp)
# Headers are included as "barn/<name>.hpp".
target_include_directories(hibre_barn PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(hibre_barn PUBLIC hibre_sim_core hibre_avoid_core hibre_base_core hibre_sick_core
                      hibre_robot PRIVATE nlohmann_json::nlohmann_json)
hibre_warnings(hibre_barn)

add_library(hibre_barn_bench STATIC bench_avoid.cpp)
target_link_libraries(hibre_barn_bench PUBLIC hibre_barn hibre_bench_report)
target_compile_definitions(hibre_barn_bench PRIVATE HIBRE_BARN_DATA_DIR="${PROJECT_SOURCE_DIR}/sim/worlds/barn")
hibre_warnings(hibre_barn_bench)

hibre_gtest(hibre_barn_test
  test/protocol_test.cpp
  test/reference_path_test.cpp
  test/generator_test.cpp
  test/behaviour_test.cpp)
target_link_libraries(hibre_barn_test PRIVATE hibre_barn)
target_compile_definitions(hibre_barn_test PRIVATE HIBRE_BARN_DATA_DIR="${PROJECT_SOURCE_DIR}/sim/worlds/barn")
