hibre_gtest(runtime_test runtime_test.cpp lockstep_test.cpp parameters_test.cpp ports_test.cpp
  module_main_test.cpp wall_clock_test.cpp)
target_link_libraries(runtime_test PRIVATE hibre_runtime_testing hibre_example)
