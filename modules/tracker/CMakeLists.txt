# The 4-dot target tracker: a pure core (no LCM); the module process wraps it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc video)

add_library(hibre_tracker_core STATIC config.cpp kalman.cpp blob_finder.cpp detector.cpp tracker.cpp)
# Included as "tracker/<name>.hpp".
target_include_directories(hibre_tracker_core PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_include_directories(hibre_tracker_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hibre_tracker_core PUBLIC hibre_image_codec Eigen3::Eigen opencv_core opencv_imgproc)
hibre_warnings(hibre_tracker_core)



hibre_gtest(hibre_tracker_test
  test/test_kalman.cpp test/test_blob_finder.cpp test/test_detector.cpp test/test_tracker.cpp
  test/test_robustness.cpp test/frames.cpp)
target_link_libraries(hibre_tracker_test PRIVATE hibre_tracker_core hibre_render opencv_video)

# The module process: the core behind the component runtime.
add_library(hibre_tracker_module STATIC tracker_module.cpp)
target_link_libraries(hibre_tracker_module PUBLIC hibre_tracker_core hibre_camera_frame hibre_runtime)
hibre_warnings(hibre_tracker_module)

add_executable(hibre-tracker main.cpp)
target_link_libraries(hibre-tracker PRIVATE hibre_tracker_module)
hibre_warnings(hibre-tracker)

hibre_gtest(hibre_tracker_module_test test/test_tracker_module.cpp test/frames.cpp)
target_include_directories(hibre_tracker_module_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
target_link_libraries(hibre_tracker_module_test PRIVATE hibre_tracker_module hibre_render hibre_runtime_testing)
