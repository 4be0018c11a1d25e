hibre_gtest(runtime_test runtime_test.cpp lockstep_test.cpp parameters_test.cpp ports_test.cpp
  module_main_test.cpp wall_clock_test.cpp client_test.cpp bus_routes_test.cpp trigger_test.cpp
  udpm_inbox_test.cpp)
target_link_libraries(runtime_test PRIVATE hibre_runtime_testing hibre_example)

# The decode guard on the runtime's path (message_guard.hpp), with lcm-gen's
# allocations counted (the schema tests' counting operator new).
hibre_gtest(runtime_guard_test message_guard_test.cpp)
target_link_libraries(runtime_guard_test PRIVATE hibre_runtime hibre_alloc_counter)

# Buses over routes on real udpm sockets: multicast needs a network
# namespace of its own (tools/netns-run), so one ctest entry for the binary.
add_executable(runtime_routes_udpm_test bus_routes_udpm_test.cpp)
target_link_libraries(runtime_routes_udpm_test PRIVATE hibre_runtime GTest::gtest_main)
hibre_warnings(runtime_routes_udpm_test)
add_test(NAME process.runtime.routes
         COMMAND ${PROJECT_SOURCE_DIR}/tools/netns-run $<TARGET_FILE:runtime_routes_udpm_test>)
set_tests_properties(process.runtime.routes PROPERTIES TIMEOUT 120 LABELS process)
