# `./hibre bench avoid`: AVOID's step per scan (bench/barn's bench_avoid, in
# BARN trials) and the sweep-to-motor latency through the real processes.
add_library(hibre_bench_avoid STATIC bench_latency.cpp)
target_link_libraries(hibre_bench_avoid PUBLIC hibre_bench_report PRIVATE hibre_bench_pipeline hibre_lcmtypes)
hibre_warnings(hibre_bench_avoid)

add_executable(hibre-bench-avoid bench_avoid_main.cpp)
target_link_libraries(hibre-bench-avoid PRIVATE hibre_bench_avoid hibre_bench_pipeline hibre_barn_bench CLI11::CLI11 Threads::Threads)
hibre_warnings(hibre-bench-avoid)
# The module processes it starts.
add_dependencies(hibre-bench-avoid hibre-sick hibre-avoid hibre-base)
