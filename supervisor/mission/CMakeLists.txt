# Missions: the file format (parser with file/line errors), the success
# criteria, and the sequence evaluator. No LCM, no threads, no clock.
add_library(hibre_mission STATIC
  mission.cpp
  exception_policy.cpp
  success_criteria.cpp
  yaml_json.cpp
  mission_parser.cpp
  sequencer.cpp)
# Included as "mission/mission.hpp".
target_include_directories(hibre_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hibre_mission PUBLIC hibre_strict_yaml yaml-cpp nlohmann_json::nlohmann_json)
hibre_warnings(hibre_mission)

add_subdirectory(test)
