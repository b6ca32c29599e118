# The generator's Python unit tests (standard library unittest), one CTest
# test per module so a failure names its area (generator.malformed,
# generator.select, ...); run them all with: ctest -L generator.
# They read the registry the build uses and write only to temporary folders.
file(GLOB GLGEN_TEST_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")

foreach(test_file ${GLGEN_TEST_FILES})
  get_filename_component(module "${test_file}" NAME_WE)   # test_select
  string(REGEX REPLACE "^test_" "" area "${module}")      # select
  add_test(NAME generator.${area}
    COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}
            -p "${module}.py" -v
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/generator)
  set_tests_properties(generator.${area} PROPERTIES
    LABELS generator
    ENVIRONMENT "GLGEN_REGISTRY=${KHRONOS_REGISTRY_DIR};GLGEN_SUPPLEMENTS=${PROJECT_SOURCE_DIR}/registry")
endforeach()

# test_determinism checks the generator's wall time, so under ctest -j it runs alone.
if(TEST generator.determinism)
  set_tests_properties(generator.determinism PROPERTIES RUN_SERIAL TRUE)
endif()

# The registry parser's fuzz loop: 30 s of mutated registries per run (the
# seed is printed; failures are saved and replayed from fuzz_regressions/).
add_test(NAME generator.fuzz_registry
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_registry.py --seconds 30
          --save ${CMAKE_CURRENT_BINARY_DIR}/fuzz-failures
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/generator)
set_tests_properties(generator.fuzz_registry PROPERTIES
  LABELS "generator;fuzz"
  ENVIRONMENT "GLGEN_REGISTRY=${KHRONOS_REGISTRY_DIR};GLGEN_SUPPLEMENTS=${PROJECT_SOURCE_DIR}/registry")
