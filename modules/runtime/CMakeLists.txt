# The component runtime (filled in by issue 2).
add_library(hibre_runtime INTERFACE)
target_link_libraries(hibre_runtime INTERFACE hibre_lcmtypes)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/schema/CMakeLists.txt)
  add_subdirectory(schema)
endif()
