# Benchmarks print figures; none passes or fails on time. `make bench` runs
# them all; the bench-smoke ctest label runs each once, briefly.
add_custom_target(bench)
add_subdirectory(glewinit)
add_subdirectory(trace_overhead)
add_subdirectory(ui_stop)
add_subdirectory(volren_peer)
add_subdirectory(over_kernels)
add_subdirectory(composite)
add_subdirectory(serve)
add_subdirectory(scale)
add_subdirectory(glremote)
