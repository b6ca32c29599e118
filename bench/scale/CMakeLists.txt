# volren at the seed thesis's scale (bench-scale): the stent resampled to
# 128^3 ... 512x512x1734 (the visible female's size), made in the build tree
# with Teem's unu, and per rank the setup time, frame time and peak memory at
# N = 1, 2 and 4, beside the targets. Outside the default suite: the largest
# volume is 455 MB.
find_program(TEEM_UNU NAMES teem-unu unu)
set(scale_runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_scale.py
    --mpirun ${MPIEXEC_EXECUTABLE} --volren $<TARGET_FILE:volren> --unu "${TEEM_UNU}" --stent ${VOLREN_STENT})
add_custom_target(bench-scale COMMAND ${scale_runner} --volumes ${CMAKE_CURRENT_BINARY_DIR}
                  DEPENDS volren USES_TERMINAL)
add_dependencies(bench bench-scale)
if(BUILD_TESTING)
  add_test(NAME bench.scale COMMAND ${scale_runner} --volumes ${CMAKE_CURRENT_BINARY_DIR}/quick --quick)
  set_tests_properties(bench.scale PROPERTIES LABELS "bench-smoke;mpi" SKIP_RETURN_CODE 77)
endif()
mpi_tests_environment()
