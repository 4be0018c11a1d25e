# sick: the laser driver (issue 3). hibre_sick_core is the pure core (the scan
# filter: no LCM, no clock); hibre_sick declares the module; hibre-sick is the process.
add_library(hibre_sick_core STATIC scan_filter.cpp)
# Headers are included as "sick/<name>.hpp".
target_include_directories(hibre_sick_core PUBLIC ${PROJECT_SOURCE_DIR}/modules)
target_link_libraries(hibre_sick_core PUBLIC hibre_safe_text)
hibre_warnings(hibre_sick_core)

add_library(hibre_sick STATIC sick_module.cpp)
target_link_libraries(hibre_sick PUBLIC hibre_sick_core hibre_runtime)
hibre_warnings(hibre_sick)

add_executable(hibre-sick main.cpp)
target_link_libraries(hibre-sick PRIVATE hibre_sick)
hibre_warnings(hibre-sick)

hibre_gtest(hibre_sick_test
  test/scan_filter_test.cpp
  test/sick_module_test.cpp)
target_link_libraries(hibre_sick_test PRIVATE hibre_sick hibre_runtime_testing)
