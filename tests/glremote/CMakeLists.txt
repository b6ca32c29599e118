# glremote end to end (glremote_test.py): on an Xvfb without GLX against the same programs
# run directly on an Xvfb with GLX, glx.xml and the X server's pixels.
find_package(OpenGL REQUIRED COMPONENTS GLX OpenGL)
find_package(X11 REQUIRED)
add_executable(glr_glx_scene glx_scene.c)
target_link_libraries(glr_glx_scene PRIVATE OpenGL::GL X11::X11)
target_compile_options(glr_glx_scene PRIVATE ${PROJECT_WARNINGS})

foreach(case glxinfo glxgears pixels entries launcher_errors)
  add_test(NAME glremote.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/glremote_test.py
            --launcher $<TARGET_FILE:glremote_launcher> --lib $<TARGET_FILE:glremote_lib>
            --scene $<TARGET_FILE:glr_glx_scene> --glewinfo $<TARGET_FILE:glewinfo>
            --glx-xml ${KHRONOS_REGISTRY_DIR}/glx.xml ${case})
  set_tests_properties(glremote.${case} PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
