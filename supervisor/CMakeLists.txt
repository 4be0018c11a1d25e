# The supervisor's parts. launcher/ and mission/ are pure libraries (no LCM);
# the LCM side (requests, status posters, the log) and the hibre-supervisor
# executable are added beside them.
foreach(part launcher mission run app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
