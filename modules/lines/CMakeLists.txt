# lines: the wall/floor boundary as a line feature (issue 11). A pure core
# (OpenCV detection, ViSP moving edges, image lines; no LCM, no clock)
# and the module process hibre-lines.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(VISP REQUIRED COMPONENTS visp_core visp_me)

add_library(hibre_lines_core STATIC image_line.cpp config.cpp boundary.cpp detector.cpp line_tracker.cpp)
# Included as "lines/<name>.hpp"; frames are image_codec::GrayView (libs/image_codec).
target_include_directories(hibre_lines_core PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_include_directories(hibre_lines_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})
target_link_libraries(hibre_lines_core PUBLIC hibre_robot hibre_image_codec Eigen3::Eigen opencv_core opencv_imgproc ${VISP_LIBRARIES})
hibre_warnings(hibre_lines_core)

hibre_gtest(hibre_lines_test
  test/test_image_line.cpp test/test_detector.cpp test/test_line_tracker.cpp test/test_robustness.cpp
  test/frames.cpp)
target_include_directories(hibre_lines_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
target_link_libraries(hibre_lines_test PRIVATE hibre_lines_core hibre_render)

# The module process: the core behind the component runtime. Frames, raw or
# PNG, are read as the tracker reads them (hibre_camera_frame, modules/shared).
add_library(hibre_lines_module STATIC lines_module.cpp)
target_link_libraries(hibre_lines_module PUBLIC hibre_lines_core hibre_camera_frame hibre_runtime)
hibre_warnings(hibre_lines_module)

add_executable(hibre-lines main.cpp)
target_link_libraries(hibre-lines PRIVATE hibre_lines_module)
hibre_warnings(hibre-lines)

hibre_gtest(hibre_lines_module_test test/test_lines_module.cpp test/frames.cpp)
target_include_directories(hibre_lines_module_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
target_link_libraries(hibre_lines_module_test PRIVATE hibre_lines_module hibre_render hibre_runtime_testing)
