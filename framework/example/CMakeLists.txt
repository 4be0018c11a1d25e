add_library(hibre_example STATIC example.cpp)
target_include_directories(hibre_example PUBLIC ${PROJECT_SOURCE_DIR}/framework)
target_link_libraries(hibre_example PUBLIC hibre_runtime)
hibre_warnings(hibre_example)

add_executable(hibre-example main.cpp)
target_link_libraries(hibre-example PRIVATE hibre_example)
hibre_warnings(hibre-example)
