# Tests of the loader: real contexts, header coexistence, the exported ABI and
# an installed consumer project. Labels: unit, golden, mpi, bench-smoke.
find_package(GTest REQUIRED)
include(GoogleTest)

# run_checked.py: the exit status checked beside the output (ctest's
# PASS_REGULAR_EXPRESSION ignores it), and for GLX tests a private Xvfb on a
# display it picks itself (-displayfd), never a server another program holds.
set(RUN_CHECKED ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_checked.py CACHE INTERNAL "")
set(WITH_XVFB ${RUN_CHECKED} --xvfb -- CACHE INTERNAL "")

add_executable(loader_context_test loader/loader_context_test.cpp)
target_link_libraries(loader_context_test PRIVATE GLEW_static glcontext GTest::gtest_main ${CMAKE_DL_LIBS})
target_include_directories(loader_context_test PRIVATE ${PROJECT_SOURCE_DIR}/glew/src)
target_compile_options(loader_context_test PRIVATE ${PROJECT_WARNINGS})
# Each test, and the listing of them, runs with an Xvfb of its own.
set_target_properties(loader_context_test PROPERTIES CROSSCOMPILING_EMULATOR "${WITH_XVFB}")
gtest_discover_tests(loader_context_test TEST_PREFIX "loader." NO_PRETTY_VALUES PROPERTIES LABELS unit)

# The context attribute lists of common/glcontext against the specifications' token values.
add_executable(context_request_test glcontext/context_request_test.cpp)
target_link_libraries(context_request_test PRIVATE context_request GTest::gtest_main)
target_compile_options(context_request_test PRIVATE ${PROJECT_WARNINGS})
gtest_discover_tests(context_request_test TEST_PREFIX "glcontext." PROPERTIES LABELS unit)

# glcontext's bare contexts (glremote's back ends) asked of GL on OSMesa, EGL and GLX, each
# test with an Xvfb of its own.
find_package(X11 REQUIRED)
add_executable(bare_context_test glcontext/bare_context_test.cpp)
target_link_libraries(bare_context_test PRIVATE glcontext X11::X11 GTest::gtest_main)
target_compile_options(bare_context_test PRIVATE ${PROJECT_WARNINGS})
set_target_properties(bare_context_test PROPERTIES CROSSCOMPILING_EMULATOR "${WITH_XVFB}")
gtest_discover_tests(bare_context_test TEST_PREFIX "glcontext." PROPERTIES LABELS unit)

# The loader against an oracle it did not produce: gl.xml, glx.xml, egl.xml and
# glew.xml read with xml.etree, and the context asked directly, in 18 cells (OSMesa, EGL,
# GLX x compatibility, core 3.3, core 4.5 x glewExperimental off and on).
add_executable(loader_oracle_probe loader/oracle/context_probe.c)
target_link_libraries(loader_oracle_probe PRIVATE glcontext ${CMAKE_DL_LIBS})
target_compile_options(loader_oracle_probe PRIVATE ${PROJECT_WARNINGS})
add_test(NAME loader.oracle
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/loader/oracle/loader_oracle_test.py
          --probe $<TARGET_FILE:loader_oracle_probe> --libglew $<TARGET_FILE:GLEW>
          --gl-xml ${KHRONOS_REGISTRY_DIR}/gl.xml --glx-xml ${KHRONOS_REGISTRY_DIR}/glx.xml
          --egl-xml ${PROJECT_SOURCE_DIR}/registry/egl.xml
          --glew-xml ${PROJECT_SOURCE_DIR}/registry/glew.xml)
set_tests_properties(loader.oracle PROPERTIES LABELS unit)

# The binary drop-in: Debian's glewinfo and visualinfo (glew-utils) on our
# libGLEW.so.2.2, and our glewinfo in GLEW's format beside Debian's. Skipped
# when glew-utils is missing; not in a sanitized build, whose libGLEW needs
# the sanitizers' runtime loaded first, which Debian's binaries do not.
if(NOT PROJECT_SANITIZE)
  add_test(NAME dropin.glewinfo
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dropin/glewinfo_dropin_test.py
            --libglew $<TARGET_FILE:GLEW> --glewinfo $<TARGET_FILE:glewinfo>
            --probe $<TARGET_FILE:loader_oracle_probe> --abi ${PROJECT_SOURCE_DIR}/glew/abi/glew-2.2.symbols)
  set_tests_properties(dropin.glewinfo PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
  # Debian's VTK (python3-vtk9) and OpenSCAD render on our libGLEW.so.2.2 with
  # stock GLEW's pixels.
  foreach(program vtk openscad)
    add_test(NAME dropin.${program}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dropin/programs_dropin_test.py
              --libglew $<TARGET_FILE:GLEW> --program ${program})
    set_tests_properties(dropin.${program} PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()

# The supplement specs against the system headers: names, values, commands, and
# the open groups (platforms, error codes, client APIs) complete.
find_file(SYSTEM_EGL_H EGL/egl.h REQUIRED)
find_file(SYSTEM_EGLEXT_H EGL/eglext.h REQUIRED)
find_file(SYSTEM_OSMESA_H GL/osmesa.h REQUIRED)
find_file(SYSTEM_GL_H GL/gl.h REQUIRED)
add_test(NAME registry.supplements_match_headers
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/registry/supplement_headers_test.py
          --spec ${PROJECT_SOURCE_DIR}/registry/egl.xml --header ${SYSTEM_EGL_H} --header ${SYSTEM_EGLEXT_H}
          --spec ${PROJECT_SOURCE_DIR}/registry/osmesa.xml --header ${SYSTEM_OSMESA_H} --header ${SYSTEM_GL_H})
set_tests_properties(registry.supplements_match_headers PROPERTIES LABELS unit)
# glew.xml agrees with gl.xml and glx.xml wherever both define a name, and with
# GLEW 2.2's own headers, where libglew-dev is installed, on every value and command.
add_test(NAME registry.glew_xml_agrees_with_khronos
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/registry/glew_xml_test.py
          ${PROJECT_SOURCE_DIR}/registry/glew.xml ${KHRONOS_REGISTRY_DIR}/gl.xml
          ${KHRONOS_REGISTRY_DIR}/glx.xml)
set_tests_properties(registry.glew_xml_agrees_with_khronos PROPERTIES LABELS unit)
find_file(STOCK_GLEW_H glew.h PATHS /usr/include/GL NO_DEFAULT_PATH)
find_file(STOCK_GLXEW_H glxew.h PATHS /usr/include/GL NO_DEFAULT_PATH)
if(STOCK_GLEW_H AND STOCK_GLXEW_H)
  add_test(NAME registry.glew_xml_matches_glew_headers
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/registry/supplement_headers_test.py
            --spec ${PROJECT_SOURCE_DIR}/registry/glew.xml --header ${STOCK_GLEW_H} --header ${STOCK_GLXEW_H})
  set_tests_properties(registry.glew_xml_matches_glew_headers PROPERTIES LABELS unit)
else()
  message(STATUS "tests: GLEW 2.2's headers not found (libglew-dev): glew.xml is checked against Khronos only")
endif()

add_subdirectory(headers)
add_subdirectory(abi)
add_subdirectory(consumer)
add_subdirectory(spyglass)
add_subdirectory(glremote)
add_subdirectory(volren)
option(PROJECT_FUZZ "build the libFuzzer targets (clang)" OFF)
if(PROJECT_FUZZ)
  add_subdirectory(fuzz)
endif()

# A driver that reports an extension but lacks one of its entry points: the
# flag is false, and glewinfo prints what GLEW's prints then (the flag, and in
# brackets the extension string) and names the missing function.
add_library(hide_entry_points SHARED loader/hide_entry_points.c)
target_link_libraries(hide_entry_points PRIVATE ${CMAKE_DL_LIBS})
preloaded_library_sanitizers(hide_entry_points)
add_test(NAME glewinfo.reported_but_missing_entry_point
  COMMAND ${RUN_CHECKED} --regex "\nGL_VERSION_4_3: +MISSING \n.*\nGL_KHR_debug: +MISSING \\[OK\\]\n-+\n(  \\w+: +\\w+\n)*  glDebugMessageCallback: +MISSING\n"
          -- ${CMAKE_COMMAND} -E env LD_PRELOAD=$<TARGET_FILE:hide_entry_points>
          HIDE_ENTRY_POINTS=glDebugMessageCallback $<TARGET_FILE:glewinfo> -platform osmesa)
add_test(NAME glewinfo.osmesa
  COMMAND ${RUN_CHECKED} --regex "GLEW version 2.2.0.*OpenGL version 4.5.*GL_KHR_debug: +OK"
          -- $<TARGET_FILE:glewinfo> -platform osmesa)
add_test(NAME glewinfo.bad_option
  COMMAND ${RUN_CHECKED} --status 2 --regex "^glewinfo: error: -platform: [^\n]*\n$"
          -- $<TARGET_FILE:glewinfo> -platform vulkan)
add_test(NAME glewinfo.bad_option_message
  COMMAND ${RUN_CHECKED} --status 2 --regex "^glewinfo: error: -version: expected MAJOR.MINOR such as 3.3\n$"
          -- $<TARGET_FILE:glewinfo> -version x.y)
add_test(NAME visualinfo.egl
  COMMAND ${RUN_CHECKED} --regex "OpenGL renderer string: .+[0-9]+ configs" -- $<TARGET_FILE:visualinfo> -platform egl)
add_test(NAME visualinfo.glx
  COMMAND ${RUN_CHECKED} --xvfb --regex "[0-9]+ FBConfigs"
          -- $<TARGET_FILE:visualinfo> -platform glx -display @DISPLAY@)
set_tests_properties(glewinfo.reported_but_missing_entry_point glewinfo.osmesa glewinfo.bad_option
  glewinfo.bad_option_message visualinfo.egl visualinfo.glx PROPERTIES LABELS unit)
