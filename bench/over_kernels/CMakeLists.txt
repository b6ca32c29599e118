# The over kernels per instruction set, beside a 3-stream memory-bandwidth
# loop and the strategies' threaded blend (Google Benchmark, Debian's
# libbenchmark-dev). bench-over-kernels prints the kernels against the bound.
find_package(benchmark REQUIRED)
add_executable(over_kernels_bench over_kernels_bench.cpp)
target_link_libraries(over_kernels_bench PRIVATE volren_core benchmark::benchmark)
add_custom_target(bench-over-kernels
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/summarize.py $<TARGET_FILE:over_kernels_bench>
  DEPENDS over_kernels_bench USES_TERMINAL)
add_dependencies(bench bench-over-kernels)
if(BUILD_TESTING)
  add_test(NAME bench.over_kernels
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/summarize.py $<TARGET_FILE:over_kernels_bench>
                   --benchmark_min_time=0.01)
  set_tests_properties(bench.over_kernels PROPERTIES LABELS bench-smoke)
endif()
