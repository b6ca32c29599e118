# bench/glremote: glremote against direct GLX on Xvfb, glxgears and the heavy slices program,
# at 300^2, 512^2, 1024^2 and 1920x1080 (thesis fig. 8.4).
find_package(OpenGL REQUIRED COMPONENTS GLX OpenGL)
find_package(X11 REQUIRED)
add_executable(glr_slices slices.c)
target_link_libraries(glr_slices PRIVATE OpenGL::GL X11::X11 m)
target_compile_options(glr_slices PRIVATE ${PROJECT_WARNINGS})
set(runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_glremote.py
    --launcher $<TARGET_FILE:glremote_launcher> --slices $<TARGET_FILE:glr_slices>)
add_custom_target(bench-glremote COMMAND ${runner}
                  DEPENDS glr_slices glremote_launcher glremote_lib USES_TERMINAL)
add_dependencies(bench bench-glremote)
if(BUILD_TESTING)
  add_test(NAME bench.glremote COMMAND ${runner} --sizes 300x300 --seconds 1 --gears-seconds 0)
  set_tests_properties(bench.glremote PROPERTIES LABELS bench-smoke TIMEOUT 300)
endif()
