# Camera frames of the simulated world (see render.hpp).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(VISP REQUIRED)

add_library(hibre_render STATIC
  projection.cpp raster.cpp depth_span.cpp dots.cpp dot_samples.cpp render.cpp validate.cpp scene_builders.cpp noise.cpp)
# The frames must not depend on the compiler's choices: a fused multiply-add
# rounds once where the code rounds twice (depth_span.hpp).
set_source_files_properties(raster.cpp depth_span.cpp dots.cpp dot_samples.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Included as "render/<name>.hpp".
target_include_directories(hibre_render PUBLIC ${PROJECT_SOURCE_DIR}/libs)
# image_views.hpp exposes cv::Mat and vpImage: both are public dependencies.
target_include_directories(hibre_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})
target_link_libraries(hibre_render PUBLIC Eigen3::Eigen ${OpenCV_LIBS} ${VISP_LIBRARIES})
hibre_warnings(hibre_render)

# The same scene drawn by ViSP's vpImageSimulator: the oracle of the tests
# and the anchor of the render benchmark.
add_library(hibre_render_visp STATIC visp_scene.cpp)
target_link_libraries(hibre_render_visp PUBLIC hibre_render)
hibre_warnings(hibre_render_visp)

hibre_gtest(hibre_sim_render_test
  test/test_projection_truth.cpp test/test_geometry.cpp
  test/test_against_raycaster.cpp test/test_options.cpp test/test_visp_scene.cpp
  test/test_kernels.cpp test/raycast_oracle.cpp)
target_link_libraries(hibre_sim_render_test PRIVATE hibre_render hibre_render_visp)
