# bench/trace_overhead: what tracing costs per call, beside apitrace when installed.
set(runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_trace_overhead.py
    --program $<TARGET_FILE:spy_uniform_loop> --launcher $<TARGET_FILE:spyglass_launcher>)
add_custom_target(bench-trace-overhead COMMAND ${runner} --calls 1000000 --runs 5
                  DEPENDS spy_uniform_loop spyglass_launcher spyglass_shim USES_TERMINAL)
add_dependencies(bench bench-trace-overhead)
if(BUILD_TESTING)
  add_test(NAME bench.trace_overhead COMMAND ${runner} --calls 20000 --runs 1)
  set_tests_properties(bench.trace_overhead PROPERTIES LABELS bench-smoke)
endif()
