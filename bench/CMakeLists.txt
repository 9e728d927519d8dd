# Benchmarks: built with everything, run by hand (bench/*.sh, or the executables), never by
# ctest. Each writes a CSV under bench/results/; bench/plot.py draws it with matplotlib.

# Reference throughput against llvmpipe and softpipe on the same scene.
add_executable(bench_throughput throughput.cpp)
# How exactly the llvmpipe precision profile predicts llvmpipe, per filter.
add_executable(bench_profile profile_exactness.cpp)
target_link_libraries(bench_profile PRIVATE gltexlab_random_tiles)
foreach(bench bench_throughput bench_profile)
  target_link_libraries(${bench} PRIVATE gltexlab_backends)
  target_compile_options(${bench} PRIVATE ${GLTEXLAB_WARNINGS})
  target_compile_definitions(${bench} PRIVATE GT_BENCH_RESULTS="${CMAKE_CURRENT_SOURCE_DIR}/results")
endforeach()
