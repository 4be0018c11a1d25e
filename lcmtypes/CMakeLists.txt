# Generates C++ (and Python, for tools) from every *.lcm file here. Nothing
# generated is committed. The .lcm texts are also compiled into hibre_lcmdefs
# so that the CLI and the supervisor can encode and decode any type by name.
file(GLOB HIBRE_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(gen_cpp ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(gen_py ${CMAKE_CURRENT_BINARY_DIR}/python)
set(headers)
set(pyfiles)
foreach(f ${HIBRE_LCM_FILES})
  get_filename_component(n ${f} NAME_WE)
  list(APPEND headers ${gen_cpp}/hibre/${n}.hpp)
  list(APPEND pyfiles ${gen_py}/hibre/${n}.py)
endforeach()
add_custom_command(
  OUTPUT ${headers} ${pyfiles}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${gen_cpp} ${gen_py}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_cpp} ${gen_py}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${gen_cpp} --python --ppath ${gen_py} ${HIBRE_LCM_FILES}
  DEPENDS ${HIBRE_LCM_FILES}
  COMMENT "lcm-gen: C++ and Python for ${CMAKE_CURRENT_SOURCE_DIR}"
  VERBATIM)
add_custom_target(hibre_lcmtypes_gen DEPENDS ${headers} ${pyfiles})

add_library(hibre_lcmtypes INTERFACE)
add_dependencies(hibre_lcmtypes hibre_lcmtypes_gen)
target_include_directories(hibre_lcmtypes SYSTEM INTERFACE ${gen_cpp})
target_link_libraries(hibre_lcmtypes INTERFACE PkgConfig::LCM)
set(HIBRE_LCMTYPES_PYTHON ${gen_py} CACHE INTERNAL "generated Python lcmtypes")

# The .lcm sources as strings: hibre::lcmdefs::all().
set(defs_cpp ${CMAKE_CURRENT_BINARY_DIR}/lcmdefs.cpp)
add_custom_command(
  OUTPUT ${defs_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${defs_cpp} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lcmdefs.cmake
  DEPENDS ${HIBRE_LCM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_lcmdefs.cmake
  VERBATIM)
add_library(hibre_lcmdefs STATIC ${defs_cpp})
target_include_directories(hibre_lcmdefs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
