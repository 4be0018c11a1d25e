# The simulator: world (shapes, raycasting, collisions, laser), render (camera
# frames), and the sim process. Each part is a folder of its own.
foreach(part world render app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
