# The browser viewer's interactive and refined frame rates on the stent at
# 512^2 under mpirun -np 1 and 2 (bench-serve).
set(serve_runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_serve.py --mpirun ${MPIEXEC_EXECUTABLE}
    --volren $<TARGET_FILE:volren> --stent ${VOLREN_STENT})
add_custom_target(bench-serve COMMAND ${serve_runner} DEPENDS volren USES_TERMINAL)
add_dependencies(bench bench-serve)
if(BUILD_TESTING)
  add_test(NAME bench.serve COMMAND ${serve_runner} --quick)
  set_tests_properties(bench.serve PROPERTIES LABELS "bench-smoke;mpi")
endif()

# (after the last add_test of this folder)
mpi_tests_environment()
