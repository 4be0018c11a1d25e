hibre_gtest(runtime_test runtime_test.cpp lockstep_test.cpp parameters_test.cpp ports_test.cpp
  module_main_test.cpp wall_clock_test.cpp client_test.cpp bus_lanes_test.cpp)
target_link_libraries(runtime_test PRIVATE hibre_runtime_testing hibre_example)

# The decode guard on the runtime's path (message_guard.hpp), with lcm-gen's
# allocations counted (the schema tests' counting operator new).
hibre_gtest(runtime_guard_test message_guard_test.cpp)
target_link_libraries(runtime_guard_test PRIVATE hibre_runtime hibre_alloc_counter)
