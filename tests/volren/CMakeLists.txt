# volren's tests: units without GL, rendering against the reference and the
# exact integrals (OSMesa), and the command line's errors.
set(VOLREN_TEST_FLAGS ${PROJECT_WARNINGS})

function(volren_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE volren_app GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE VOLREN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE ${VOLREN_TEST_FLAGS})
  gtest_discover_tests(${name} TEST_PREFIX "volren." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS unit ENVIRONMENT "VOLREN_STENT=${PROJECT_SOURCE_DIR}/../shared/data/stent.nrrd")
endfunction()

volren_test(volren_classify_test classify_test.cpp)
volren_test(volren_synthetic_test synthetic_test.cpp)
volren_test(volren_analytic_test analytic_test.cpp)
volren_test(volren_extremes_test extremes_test.cpp)
volren_test(volren_placement_test placement_test.cpp)
volren_test(volren_io_test io_test.cpp)
volren_test(volren_bricking_test bricking_test.cpp)
volren_test(volren_texture_format_test texture_format_test.cpp)
volren_test(volren_geometry_test geometry_test.cpp)

add_test(NAME volren.cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:volren>)
set_tests_properties(volren.cli PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
volren_test(volren_over_kernels_test over_kernels_test.cpp)
volren_test(volren_strategies_test strategies_test.cpp)
volren_test(volren_layer_test layer_test.cpp)
volren_test(volren_sort_last_test sort_last_test.cpp)

# mpirun: N ranks and each compositing strategy against one rank.
add_test(NAME volren.mpi COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.py
         ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:volren> ${PROJECT_SOURCE_DIR}/../shared/data/stent.nrrd synthetic)
set_tests_properties(volren.mpi PROPERTIES LABELS mpi TIMEOUT 900)
# The stent alone: skipped (exit 77), visibly, where ../shared/data/stent.nrrd is absent.
add_test(NAME volren.mpi_stent COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.py
         ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:volren> ${PROJECT_SOURCE_DIR}/../shared/data/stent.nrrd stent)
set_tests_properties(volren.mpi_stent PROPERTIES LABELS mpi TIMEOUT 900 SKIP_RETURN_CODE 77)
volren_test(volren_partition_test partition_test.cpp)
volren_test(volren_buffer_allocator_test buffer_allocator_test.cpp)
volren_test(volren_target_error_test target_error_test.cpp)
volren_test(volren_target_guard_test target_guard_test.cpp)

# Golden GL traces of 1 and 2 ranks under spyglass; update-golden-traces
# rewrites them after a deliberate change.
set(volren_golden_args ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:spyglass_launcher> $<TARGET_FILE:volren>
    ${PROJECT_SOURCE_DIR}/tests/golden ${CMAKE_CURRENT_BINARY_DIR}/golden-work)
add_test(NAME volren.golden_traces COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden_trace_test.py
         ${volren_golden_args})
set_tests_properties(volren.golden_traces PROPERTIES LABELS "golden;mpi" TIMEOUT 600)
add_custom_target(update-volren-golden-traces
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden_trace_test.py ${volren_golden_args} --update
  DEPENDS volren spyglass_launcher spyglass_shim)
add_dependencies(update-golden-traces update-volren-golden-traces)

# Faults: outputs past a file-size limit, SIGINT/SIGTERM during long runs,
# a rank killed mid-run (docs/reliability.md lists each).
add_test(NAME volren.faults COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fault_test.py
         ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:volren>)
set_tests_properties(volren.faults PROPERTIES LABELS "unit;mpi" TIMEOUT 300)

# The browser viewer (--serve): its protocol and safety, and a real browser
# (headless Chromium) against mpirun -np 2; the screenshot is an artifact.
volren_test(volren_viewer_protocol_test viewer_protocol_test.cpp)
add_test(NAME volren.serve COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.py
         ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:volren>)
set_tests_properties(volren.serve PROPERTIES LABELS "unit;mpi" TIMEOUT 300)
add_test(NAME volren.browser COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
         ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:volren> ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set_tests_properties(volren.browser PROPERTIES LABELS "unit;mpi;browser" TIMEOUT 300)

# (after the last add_test of this folder)
mpi_tests_environment()
