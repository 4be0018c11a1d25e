# The simulator process: a pure core (simulator.hpp) and the process around it.
add_library(hibre_sim_core STATIC simulator.cpp motors.cpp)
# Included as "app/<name>.hpp".
target_include_directories(hibre_sim_core PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(hibre_sim_core PUBLIC hibre_sim_world hibre_render)
hibre_warnings(hibre_sim_core)

add_library(hibre_sim_module STATIC sim_module.cpp sim_process.cpp truth_message.cpp)
target_link_libraries(hibre_sim_module PUBLIC hibre_sim_core hibre_runtime hibre_image_codec PRIVATE CLI11::CLI11)
hibre_warnings(hibre_sim_module)

add_executable(hibre-sim sim_main.cpp)
target_link_libraries(hibre-sim PRIVATE hibre_sim_module)
hibre_warnings(hibre-sim)

hibre_gtest(hibre_sim_app_test test/simulator_test.cpp test/motors_test.cpp)
target_link_libraries(hibre_sim_app_test PRIVATE hibre_sim_core)
target_compile_definitions(hibre_sim_app_test PRIVATE HIBRE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/sim/worlds")

hibre_gtest(hibre_sim_module_test test/sim_module_test.cpp)
target_link_libraries(hibre_sim_module_test PRIVATE hibre_sim_module)
target_compile_definitions(hibre_sim_module_test PRIVATE HIBRE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/sim/worlds")

