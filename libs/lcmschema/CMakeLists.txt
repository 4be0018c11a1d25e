# hibre_lcm_schema: the LCM type language parsed at run time, so that the CLI
# and the supervisor can encode JSON into any LCM type and decode any message
# into JSON, knowing the type only by name or by fingerprint (as lcm-spy does).
add_library(hibre_lcm_schema STATIC
  src/base64.cpp
  src/decoder.cpp
  src/encoder.cpp
  src/fingerprint.cpp
  src/guard.cpp
  src/json_text.cpp
  src/parser.cpp
  src/registry.cpp
  src/schema.cpp
  src/text_util.cpp
  src/tokenizer.cpp)
target_include_directories(hibre_lcm_schema PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hibre_lcm_schema PUBLIC hibre_lcmdefs nlohmann_json::nlohmann_json PRIVATE hibre_safe_text)
hibre_warnings(hibre_lcm_schema)

add_subdirectory(test)
