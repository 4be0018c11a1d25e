add_subdirectory(cli)

# The layering the build keeps (tools/check_layering.py): no folder includes a
# higher layer or a peer, by an #include or by an include path.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py
                 --root ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR})
add_test(NAME layering.self_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py --self-test)
