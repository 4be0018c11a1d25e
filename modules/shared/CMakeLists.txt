# What the module processes share that is neither framework nor library: the
# `robot` parameter of the modules that need the geometry (base, servo).
add_library(hibre_robot_parameter STATIC robot_parameter.cpp)
# Included as "shared/<name>.hpp".
target_include_directories(hibre_robot_parameter PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_link_libraries(hibre_robot_parameter PUBLIC hibre_robot hibre_runtime)
hibre_warnings(hibre_robot_parameter)
