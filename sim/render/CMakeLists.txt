# Camera frames of the simulated world (see render.hpp).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(VISP REQUIRED)

add_library(hibre_sim_render STATIC
  projection.cpp raster.cpp dots.cpp render.cpp validate.cpp scene_builders.cpp noise.cpp)
target_include_directories(hibre_sim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# image_views.hpp exposes cv::Mat and vpImage: both are public dependencies.
target_include_directories(hibre_sim_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})
target_link_libraries(hibre_sim_render PUBLIC Eigen3::Eigen ${OpenCV_LIBS} ${VISP_LIBRARIES})
hibre_warnings(hibre_sim_render)

# Benchmark: frames/s against ViSP's vpImageSimulator on the same scene.
add_library(hibre_sim_render_bench STATIC bench_render.cpp visp_scene.cpp)
target_include_directories(hibre_sim_render_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hibre_sim_render_bench PUBLIC hibre_sim_render hibre_bench_report)
hibre_warnings(hibre_sim_render_bench)

hibre_gtest(hibre_sim_render_test
  test/test_projection_truth.cpp test/test_geometry.cpp
  test/test_against_raycaster.cpp test/test_options.cpp test/test_visp_scene.cpp
  test/raycast_oracle.cpp)
target_link_libraries(hibre_sim_render_test PRIVATE hibre_sim_render hibre_sim_render_bench)
