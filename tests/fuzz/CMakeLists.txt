# libFuzzer targets (clang): -DPROJECT_FUZZ=ON with CC=clang CXX=clang++ and
# -DPROJECT_SANITIZE=address,undefined,fuzzer-no-link. Each target has a seed
# corpus in corpus/<target>/ and the inputs of crashes it found in
# regressions/<target>/; `ctest -L fuzz` replays those and fuzzes for
# FUZZ_SECONDS per target (scripts/test.sh: the CI smoke run).
set(FUZZ_SECONDS 30 CACHE STRING "seconds each fuzz target runs under ctest")

function(fuzz_target name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(fuzzers ${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  # Regressions first (each must pass), then a timed run on a copy of the seeds.
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
            LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_BINARY_DIR}/lsan.supp:print_suppressions=0
            ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}> ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${work} ${FUZZ_SECONDS})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

# The test suite's suppressions and the fuzzers' own, in one file.
file(READ ${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp suite_suppressions)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/lsan-fuzz.supp fuzz_suppressions)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/lsan.supp "${suite_suppressions}${fuzz_suppressions}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp ${CMAKE_CURRENT_SOURCE_DIR}/lsan-fuzz.supp)

add_custom_target(fuzzers)
fuzz_target(fuzz_nrrd)
target_link_libraries(fuzz_nrrd PRIVATE volren_core)
fuzz_target(fuzz_raw)
target_link_libraries(fuzz_raw PRIVATE volren_core)
fuzz_target(fuzz_tf)
target_link_libraries(fuzz_tf PRIVATE volren_core)
fuzz_target(fuzz_volren_cli)
target_link_libraries(fuzz_volren_cli PRIVATE volren_app)
target_include_directories(fuzz_volren_cli PRIVATE ${PROJECT_SOURCE_DIR}/volren/src)
fuzz_target(fuzz_viewer_message)
target_link_libraries(fuzz_viewer_message PRIVATE volren_serve)
fuzz_target(fuzz_spyglass_cli)
target_link_libraries(fuzz_spyglass_cli PRIVATE spyglass_options)
fuzz_target(fuzz_spy_format ${SPYGLASS_CORE_SOURCES})
add_dependencies(fuzz_spy_format spyglass_generate)
target_include_directories(fuzz_spy_format PRIVATE ${SPYGLASS_CORE_INCLUDES})
target_link_libraries(fuzz_spy_format PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
set_source_files_properties(${SPYGLASS_GENERATED_DIR}/spy_wrappers.c PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
