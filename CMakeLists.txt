cmake_minimum_required(VERSION 3.25)
project(hibre VERSION 0.1 LANGUAGES C CXX)

# Release unless asked otherwise: lockstep runs and benchmarks must be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ccache, when the machine has it, makes rebuilds of a fresh clone cheap.
find_program(HIBRE_CCACHE ccache)
if(HIBRE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${HIBRE_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HIBRE_CCACHE})
endif()

option(HIBRE_WERROR "Treat warnings in hibre's own code as errors" ON)
option(HIBRE_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
if(HIBRE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to hibre's targets only (hibre_warnings), never to generated
# LCM code or third-party headers, which are included as SYSTEM.
function(hibre_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(HIBRE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

enable_testing()
include(GoogleTest)

# Unit tests: one gtest binary per folder, discovered by ctest.
function(hibre_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  hibre_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endfunction()

add_subdirectory(lcmtypes)
add_subdirectory(libs/safe_text)
add_subdirectory(libs/lcmschema)
add_subdirectory(framework/runtime)

# Every other part is picked up when its folder has a CMakeLists.txt, so that
# parts can grow side by side without editing this file. HIBRE_PARTS (a list of
# those folders) builds only some of them, e.g. -DHIBRE_PARTS="bench;sim".
set(HIBRE_ALL_PARTS
    libs/strict_yaml libs/checks libs/image_codec libs/robot libs/render
    framework/example
    modules/shared modules/base modules/sick modules/tracker modules/servo modules/avoid modules/pancomp
    modules/lines
    sim supervisor tools bench test)
# Empty means every part, so that a part added later is built by an existing
# build folder too (a cached list of parts would leave it out).
set(HIBRE_PARTS "" CACHE STRING "parts to build (folders); empty: all")
foreach(dir ${HIBRE_ALL_PARTS})
  if((NOT HIBRE_PARTS OR dir IN_LIST HIBRE_PARTS) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
