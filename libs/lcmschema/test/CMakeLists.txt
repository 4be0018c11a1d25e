# The oracle is lcm-gen itself: its C++ for hibre's lcmtypes and for the
# test-only types in lcm/ (nested types, arrays of structs, multi-dimensional
# and fixed arrays, every primitive, constants, recursion).
file(GLOB test_lcm CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcm/*.lcm)
set(hibre_root ${PROJECT_SOURCE_DIR})
file(GLOB hibre_lcm CONFIGURE_DEPENDS ${hibre_root}/lcmtypes/*.lcm)
set(test_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
get_target_property(hibre_gen hibre_lcmtypes INTERFACE_INCLUDE_DIRECTORIES)  # lcm-gen output
set(test_gen_stamp ${test_gen}/stamp)
# One lcm-gen run per file: within one run lcm-gen carries the last `package`
# over to the next file, so a file without one would land in another's package.
# c++11 mode: lcm-gen's default (c++98) output does not compile for double constants.
set(gen_commands)
foreach(f ${test_lcm})
  list(APPEND gen_commands COMMAND ${LCM_GEN} --cpp --cpp-std=c++11 --cpp-hpath ${test_gen} ${f})
endforeach()
add_custom_command(
  OUTPUT ${test_gen_stamp}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${test_gen}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${test_gen}
  ${gen_commands}
  COMMAND ${CMAKE_COMMAND} -E touch ${test_gen_stamp}
  DEPENDS ${test_lcm}
  COMMENT "lcm-gen: C++ of the lcm schema test types"
  VERBATIM)
add_custom_target(hibre_lcm_schema_test_gen DEPENDS ${test_gen_stamp})

# The list of generated C++ types, taken from lcm-gen's output headers (not
# from our parser), so that a type our parser missed still shows up. It
# depends on those headers (lcmtypes/ names them after the files), so that it
# is redone whenever lcm-gen runs again, e.g. for a new .lcm file.
set(type_table ${CMAKE_CURRENT_BINARY_DIR}/type_table.hpp)
set(hibre_headers)
foreach(f ${hibre_lcm})
  get_filename_component(n ${f} NAME_WE)
  list(APPEND hibre_headers ${hibre_gen}/hibre/${n}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${type_table}
  COMMAND ${CMAKE_COMMAND} -DOUT=${type_table} -DDIRS=${hibre_gen}:${test_gen}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_type_table.cmake
  DEPENDS ${test_gen_stamp} ${hibre_lcm} ${hibre_headers}
          ${CMAKE_CURRENT_SOURCE_DIR}/make_type_table.cmake
  COMMENT "lcm schema test: table of generated types"
  VERBATIM)

# What both test binaries need: lcm-gen's C++ of every type, the type table,
# the test types' sources.
function(hibre_schema_test name)
  hibre_gtest(${name} ${ARGN} fixtures.cpp mutate.cpp random_value.cpp test_registry.cpp ${type_table})
  add_dependencies(${name} hibre_lcm_schema_test_gen hibre_lcmtypes_gen)
  target_include_directories(${name} SYSTEM PRIVATE ${test_gen})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HIBRE_SCHEMA_TEST_LCM_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lcm"
    HIBRE_SCHEMA_TEST_GEN_DIRS="${hibre_gen}:${test_gen}")
  target_link_libraries(${name} PRIVATE hibre_lcm_schema hibre_lcmtypes)
endfunction()

hibre_schema_test(hibre_lcm_schema_test
  parser_test.cpp
  fingerprint_test.cpp
  registry_test.cpp
  encode_test.cpp
  decode_test.cpp
  roundtrip_test.cpp
  fuzz_test.cpp
  json_text_test.cpp)

# Counts what operator new hands out (it replaces it in the binaries that link it).
add_library(hibre_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(hibre_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
hibre_warnings(hibre_alloc_counter)

# The guard in front of lcm-gen's decoder, against lcm-gen's decoder itself:
# its own binary, because it replaces operator new to count what lcm-gen
# allocates (hibre_alloc_counter).
hibre_schema_test(hibre_lcm_guard_test guard_test.cpp guard_sweep_test.cpp)
target_link_libraries(hibre_lcm_guard_test PRIVATE hibre_alloc_counter)

# hibre-lcm-hostile: hostile-length messages of any hibre type, for the
# process test of issue 9 (test/runtime/test_hostile_lengths.py).
add_executable(hibre-lcm-hostile hostile_main.cpp random_value.cpp)
target_include_directories(hibre-lcm-hostile PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hibre-lcm-hostile PRIVATE hibre_lcm_schema)
hibre_warnings(hibre-lcm-hostile)
