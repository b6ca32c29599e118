# Compositing under mpirun: strategies against image size and N beside the
# direct-send model, point-to-point bandwidth over shared memory and TCP,
# and the stent's frame breakdown (bench-composite).
find_package(CLI11 REQUIRED CONFIG)
add_executable(composite_bench composite_bench.cpp)
target_link_libraries(composite_bench PRIVATE volren_app CLI11::CLI11)
set(composite_runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_composite.py
    --mpirun ${MPIEXEC_EXECUTABLE} --bench $<TARGET_FILE:composite_bench> --volren $<TARGET_FILE:volren>
    --stent ${VOLREN_STENT})
# The plots (figures 3.4 and 3.5) go to build/bench/composite/*.png.
add_custom_target(bench-composite COMMAND ${composite_runner} --plots ${CMAKE_CURRENT_BINARY_DIR}
                  DEPENDS composite_bench volren USES_TERMINAL)
add_dependencies(bench bench-composite)
if(BUILD_TESTING)
  add_test(NAME bench.composite COMMAND ${composite_runner} --quick)
  set_tests_properties(bench.composite PROPERTIES LABELS "bench-smoke;mpi")
endif()

# (after the last add_test of this folder)
mpi_tests_environment()
