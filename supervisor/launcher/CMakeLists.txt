# The process launcher: a library with no LCM (start, capture output, stop,
# detect exits, restart with back-off, no orphans).
add_library(hibre_launcher STATIC
  exit_status.cpp
  restart_policy.cpp
  spawn.cpp
  orphan_guard.cpp
  launcher.cpp)
# Included as "launcher/launcher.hpp".
target_include_directories(hibre_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
hibre_warnings(hibre_launcher)

add_subdirectory(test)
