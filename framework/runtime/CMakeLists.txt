# The component runtime: module spec, module engine (requests, activities,
# posters, status, wall and lockstep clocks), client library and bus.
add_library(hibre_runtime STATIC
  bus.cpp bus_routes.cpp udpm_inbox.cpp message_guard.cpp parameters.cpp ports.cpp spec.cpp module.cpp module_builtins.cpp
  module_main.cpp client.cpp lockstep.cpp clock_source.cpp logging.cpp)
# Included as "runtime/<name>.hpp".
target_include_directories(hibre_runtime PUBLIC ${PROJECT_SOURCE_DIR}/framework)
target_link_libraries(hibre_runtime PUBLIC hibre_lcmtypes hibre_lcm_schema hibre_safe_text nlohmann_json::nlohmann_json spdlog::spdlog
                      PRIVATE CLI11::CLI11)
hibre_warnings(hibre_runtime)

# The test rig for any module (hibre::rt::testing::Rig): unit tests only.
add_library(hibre_runtime_testing STATIC testing/rig.cpp)
target_link_libraries(hibre_runtime_testing PUBLIC hibre_runtime GTest::gtest)
hibre_warnings(hibre_runtime_testing)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/CMakeLists.txt)
  add_subdirectory(test)
endif()
