# What the module processes share that is neither framework nor library: the
# `robot` parameter of the modules that need the geometry (base, servo).
add_library(hibre_robot_parameter STATIC robot_parameter.cpp)
# Included as "shared/<name>.hpp".
target_include_directories(hibre_robot_parameter PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_link_libraries(hibre_robot_parameter PUBLIC hibre_robot hibre_runtime)
hibre_warnings(hibre_robot_parameter)

# A camera frame (image_t) checked and decoded, raw or PNG, as every frame
# reader takes it (the dot tracker, the line tracker).
add_library(hibre_camera_frame STATIC camera_frame.cpp)
target_include_directories(hibre_camera_frame PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_link_libraries(hibre_camera_frame PUBLIC hibre_image_codec hibre_lcmtypes)
hibre_warnings(hibre_camera_frame)
