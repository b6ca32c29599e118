# bench/ui_stop: a --ui stop's time to the state and the pixels at an early and a late call,
# beside apitrace's `glretrace -D N` for the same calls (when installed).
set(runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_ui_stop.py
    --program $<TARGET_FILE:spy_ui_scene_256> --launcher $<TARGET_FILE:spyglass_launcher>)
add_custom_target(bench-ui-stop COMMAND ${runner} --calls 50,150000 --runs 5
                  DEPENDS spy_ui_scene_256 spyglass_launcher spyglass_shim spyglass_ui USES_TERMINAL)
add_dependencies(bench bench-ui-stop)
if(BUILD_TESTING)
  add_test(NAME bench.ui_stop COMMAND ${runner} --calls 50,2000 --runs 1 --frames 300)
  set_tests_properties(bench.ui_stop PROPERTIES LABELS bench-smoke TIMEOUT 300)
endif()
