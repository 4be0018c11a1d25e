# Strict YAML on yaml-cpp, shared by every file format of hibre (robot
# presets, world files, missions): one error type ("file:line:col: what"),
# bounded loading (file size, alias expansion, depth); its messages are made
# printable by libs/safe_text.
add_library(hibre_strict_yaml STATIC
  error.cpp
  load.cpp
  node.cpp
  map.cpp)
# Included as "strict_yaml/<name>.hpp".
target_include_directories(hibre_strict_yaml PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(hibre_strict_yaml PUBLIC yaml-cpp Eigen3::Eigen hibre_safe_text)
hibre_warnings(hibre_strict_yaml)

hibre_gtest(hibre_strict_yaml_test
  test/load_test.cpp
  test/map_test.cpp
  test/error_test.cpp)
target_link_libraries(hibre_strict_yaml_test PRIVATE hibre_strict_yaml)
