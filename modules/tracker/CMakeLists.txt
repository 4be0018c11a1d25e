# The 4-dot target tracker: a pure core (no LCM); the module process wraps it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc video)

add_library(hibre_tracker_core STATIC config.cpp kalman.cpp blob_finder.cpp detector.cpp tracker.cpp)
target_include_directories(hibre_tracker_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hibre_tracker_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hibre_tracker_core PUBLIC Eigen3::Eigen opencv_core opencv_imgproc)
hibre_warnings(hibre_tracker_core)

# Benchmark against ViSP's vpDot2 on frames from the renderer (sim/render).
find_package(VISP REQUIRED)
add_library(hibre_tracker_bench STATIC bench_tracker.cpp)
target_include_directories(hibre_tracker_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hibre_tracker_bench SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
target_link_libraries(hibre_tracker_bench PUBLIC hibre_tracker_core hibre_bench_report
                      PRIVATE hibre_sim_render ${VISP_LIBRARIES})
hibre_warnings(hibre_tracker_bench)


hibre_gtest(hibre_tracker_test
  test/test_kalman.cpp test/test_blob_finder.cpp test/test_detector.cpp test/test_tracker.cpp
  test/test_robustness.cpp test/frames.cpp)
target_link_libraries(hibre_tracker_test PRIVATE hibre_tracker_core hibre_sim_render opencv_video)

# The module process: the core behind the component runtime.
add_library(hibre_tracker_module STATIC tracker_module.cpp)
target_include_directories(hibre_tracker_module PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hibre_tracker_module PUBLIC hibre_tracker_core hibre_runtime)
hibre_warnings(hibre_tracker_module)

add_executable(hibre-tracker main.cpp)
target_link_libraries(hibre-tracker PRIVATE hibre_tracker_module)
hibre_warnings(hibre-tracker)

hibre_gtest(hibre_tracker_module_test test/test_tracker_module.cpp test/frames.cpp)
target_include_directories(hibre_tracker_module_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
target_link_libraries(hibre_tracker_module_test PRIVATE hibre_tracker_module hibre_sim_render hibre_runtime_testing)
