# Benchmarks: built with everything, run by hand (bench/run.sh, or the executables), never by
# the timed tests (tests/CMakeLists.txt runs `bench/run.sh --quick` once, for well-formed
# outputs only). Each writes a CSV; bench/plot.py and bench/filters_report.py draw the plots
# with matplotlib.

# Reference throughput against llvmpipe and softpipe on the same scene.
add_executable(bench_throughput throughput.cpp)
# How exactly the llvmpipe precision profile predicts llvmpipe, per filter.
add_executable(bench_profile profile_exactness.cpp)
target_link_libraries(bench_profile PRIVATE gltexlab_random_tiles)
# Run time against error for every way of filtering a texture.
add_executable(bench_filters filters.cpp)
# The largest boids flock the demo animates at 60 frames per second.
add_executable(bench_boids boids.cpp)
target_link_libraries(bench_boids PRIVATE gltexlab_sim)
foreach(bench bench_throughput bench_profile bench_filters bench_boids)
  target_link_libraries(${bench} PRIVATE gltexlab_backends)
  target_compile_options(${bench} PRIVATE ${GLTEXLAB_WARNINGS})
  target_compile_definitions(${bench} PRIVATE GT_BENCH_RESULTS="${CMAKE_CURRENT_SOURCE_DIR}/results")
endforeach()
