# spyglass end to end: test programs run under the launcher, traces checked
# by spy_test.py; golden traces live in tests/golden/.
add_subdirectory(programs)

set(spy_cases osmesa_golden osmesa_record nested dlopen value_formats transparent_errors symbolize crash threads fork exec
    breakpoint breakpoint_without_debugger filter stats osmesa_frames glx egl eglinfo no_gl launcher_errors killed killed_stats own_handlers
    robustness claims cancelled_thread state_dump)
set(spy_runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/spy_test.py
    --launcher $<TARGET_FILE:spyglass_launcher> --programs ${CMAKE_CURRENT_BINARY_DIR}/programs
    --golden ${PROJECT_SOURCE_DIR}/tests/golden --work ${CMAKE_CURRENT_BINARY_DIR}/work
    --state-table ${PROJECT_SOURCE_DIR}/registry/gl_state.xml)
foreach(file IN LISTS GLGEN_REGISTRY_FILES)
  list(APPEND spy_runner --registry ${file})
endforeach()
foreach(case IN LISTS spy_cases)
  set(launcher "")
  if(case STREQUAL "glx" OR case STREQUAL "state_dump")
    set(launcher ${WITH_XVFB})  # on an Xvfb of its own
  endif()
  add_test(NAME spyglass.${case} COMMAND ${launcher} ${spy_runner} ${case})
  set_tests_properties(spyglass.${case} PROPERTIES LABELS unit)
endforeach()
set_tests_properties(spyglass.osmesa_golden PROPERTIES LABELS golden)

# --ui: the debugger's protocol on all three platforms, each profile (an Xvfb of its own for GLX).
add_test(NAME spyglass.ui
  COMMAND ${WITH_XVFB} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ui_test.py
          --launcher $<TARGET_FILE:spyglass_launcher> --programs ${CMAKE_CURRENT_BINARY_DIR}/programs
          --work ${CMAKE_CURRENT_BINARY_DIR}/work/ui)
set_tests_properties(spyglass.ui PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
# The page in headless Chromium, the same six cases; a screenshot of one stop is an artifact.
add_test(NAME spyglass.ui_browser
  COMMAND ${WITH_XVFB} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ui_browser_test.py
          --launcher $<TARGET_FILE:spyglass_launcher> --programs ${CMAKE_CURRENT_BINARY_DIR}/programs
          --artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set_tests_properties(spyglass.ui_browser PROPERTIES LABELS "unit;browser" TIMEOUT 300)

# cmake --build build --target update-golden-traces rewrites them after a deliberate change.
add_custom_target(update-golden-traces
  COMMAND ${spy_runner} --update osmesa_golden
  DEPENDS spyglass_launcher spyglass_shim spy_osmesa_calls)

# Oracle 2: the same programs under apitrace (a peer), and glretrace, which
# loads GL with dlopen, replaying under spyglass. Starts its own Xvfb.
add_test(NAME spyglass.apitrace
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/apitrace_test.py
          --launcher $<TARGET_FILE:spyglass_launcher> --programs ${CMAKE_CURRENT_BINARY_DIR}/programs
          --work ${CMAKE_CURRENT_BINARY_DIR}/work/apitrace)
set_tests_properties(spyglass.apitrace PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
