hibre_gtest(hibre_mission_test
  yaml_json_test.cpp
  mission_parser_test.cpp
  mission_errors_test.cpp
  missions_test.cpp
  success_criteria_test.cpp
  sequencer_test.cpp
  sequencer_policy_test.cpp)
target_link_libraries(hibre_mission_test PRIVATE hibre_mission)
# The shipped missions are tested where they are.
target_compile_definitions(hibre_mission_test PRIVATE
  HIBRE_MISSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../missions"
  HIBRE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/sim/worlds")
