# The simulated world as a pure core: world files, shapes, the grid-accelerated
# laser raycast, footprint collisions and clearance, state integration, and the
# renderer's Scene (libs/render/scene.hpp).
add_library(hibre_sim_world STATIC
  shapes.cpp
  obstacle_map.cpp
  angular_sweep.cpp
  barn.cpp
  world.cpp
  world_file.cpp
  collision.cpp
  integrate.cpp
  laser.cpp
  to_scene.cpp)
# Headers are included as "world/..." and the renderer's contract as "render/scene.hpp".
target_include_directories(hibre_sim_world PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(hibre_sim_world PUBLIC hibre_robot Eigen3::Eigen yaml-cpp)
hibre_warnings(hibre_sim_world)
# The sweep's per-circle pass vectorizes only if sqrt need not set errno and
# selects may be if-converted; neither changes any computed value.
set_source_files_properties(angular_sweep.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")



hibre_gtest(hibre_sim_world_test
  test/shapes_test.cpp
  test/obstacle_map_test.cpp
  test/angular_sweep_test.cpp
  test/collision_test.cpp
  test/integrate_test.cpp
  test/laser_test.cpp
  test/world_file_test.cpp
  test/barn_test.cpp
  test/to_scene_test.cpp)
target_link_libraries(hibre_sim_world_test PRIVATE hibre_sim_world nlohmann_json::nlohmann_json)
target_compile_definitions(hibre_sim_world_test PRIVATE
  HIBRE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/sim/worlds")
