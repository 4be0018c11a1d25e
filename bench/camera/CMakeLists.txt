# `./hibre bench camera`: a camera frame's publication to the motor command
# that used it, through the real tracker, servo and base processes.
add_library(hibre_bench_camera STATIC frame_latency.cpp)
target_link_libraries(hibre_bench_camera PUBLIC hibre_bench_report
                      PRIVATE hibre_bench_pipeline hibre_image_codec hibre_lcmtypes)
hibre_warnings(hibre_bench_camera)

add_executable(hibre-bench-camera bench_camera_main.cpp)
target_link_libraries(hibre-bench-camera PRIVATE hibre_bench_camera hibre_bench_pipeline CLI11::CLI11 Threads::Threads)
hibre_warnings(hibre-bench-camera)
# The module processes it starts.
add_dependencies(hibre-bench-camera hibre-tracker hibre-servo hibre-base)
