# hibre-bench-lcmschema: encode/decode speed of the schema codec on camera-sized
# messages, with lcm-gen's C++ for the same messages as the anchor.
set(bench_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_custom_command(
  OUTPUT ${bench_gen}/schemabench/image_t.hpp ${bench_gen}/schemabench/depth_t.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${bench_gen}
  COMMAND ${LCM_GEN} --cpp --cpp-std=c++11 --cpp-hpath ${bench_gen}
          ${CMAKE_CURRENT_SOURCE_DIR}/image_t.lcm
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/image_t.lcm
  COMMENT "lcm-gen: C++ of the lcm schema bench types"
  VERBATIM)
add_executable(hibre-bench-lcmschema bench_lcmschema.cpp
               ${bench_gen}/schemabench/image_t.hpp ${bench_gen}/schemabench/depth_t.hpp)
target_include_directories(hibre-bench-lcmschema SYSTEM PRIVATE ${bench_gen})
target_compile_definitions(hibre-bench-lcmschema PRIVATE
  HIBRE_SCHEMA_BENCH_LCM="${CMAKE_CURRENT_SOURCE_DIR}/image_t.lcm")
target_link_libraries(hibre-bench-lcmschema PRIVATE hibre_lcm_schema hibre_bench_report
                      hibre_lcmtypes)
hibre_warnings(hibre-bench-lcmschema)
