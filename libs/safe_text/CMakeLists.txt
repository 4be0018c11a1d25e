# Hostile bytes made safe where text leaves hibre: valid UTF-8 for JSON (one
# dump_json() for every JSON text written), escaped control bytes for
# messages. Below every other library: lcmschema, strict_yaml, the runtime,
# the supervisor and the CLI all use it.
add_library(hibre_safe_text STATIC safe_text.cpp)
# Included as "safe_text/safe_text.hpp".
target_include_directories(hibre_safe_text PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(hibre_safe_text PUBLIC nlohmann_json::nlohmann_json)
hibre_warnings(hibre_safe_text)

hibre_gtest(hibre_safe_text_test test/safe_text_test.cpp)
target_link_libraries(hibre_safe_text_test PRIVATE hibre_safe_text)
