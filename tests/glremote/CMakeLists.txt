# glremote end to end (glremote_test.py): on an Xvfb without GLX against the same programs
# run directly on an Xvfb with GLX, glx.xml and the X server's pixels.
find_package(OpenGL REQUIRED COMPONENTS GLX OpenGL)
find_package(X11 REQUIRED)
foreach(program glx_scene glx_errors glx_lifetime)
  add_executable(glr_${program} ${program}.c)
  target_link_libraries(glr_${program} PRIVATE OpenGL::GL X11::X11 Threads::Threads)
  target_compile_options(glr_${program} PRIVATE ${PROJECT_WARNINGS})
endforeach()

set(glremote_runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/glremote_test.py
    --launcher $<TARGET_FILE:glremote_launcher> --lib $<TARGET_FILE:glremote_lib>
    --scene $<TARGET_FILE:glr_glx_scene> --errors $<TARGET_FILE:glr_glx_errors>
    --lifetime $<TARGET_FILE:glr_glx_lifetime> --glewinfo $<TARGET_FILE:glewinfo>
    --glx-xml ${KHRONOS_REGISTRY_DIR}/glx.xml --spyglass $<TARGET_FILE:spyglass_launcher>
    --spy-programs $<TARGET_FILE_DIR:spy_glx_frames>)
foreach(case glxinfo glxgears pixels no_shm tigervnc glx_backend osmesa_backend frames errors swap_control lifetime server_lost spyglass dlopen entries
             launcher_errors)
  add_test(NAME glremote.${case} COMMAND ${glremote_runner} ${case})
  set_tests_properties(glremote.${case} PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()

# Outside the default suite: the 30 threads 100 times in a row, and a context destroyed
# after its last swap 1000 times.
add_custom_target(stress-glremote
  COMMAND ${glremote_runner} --runs 100 lifetime
  DEPENDS glremote_launcher glremote_lib glr_glx_lifetime glr_glx_scene glr_glx_errors glewinfo spyglass_launcher spy_glx_frames
  USES_TERMINAL)
