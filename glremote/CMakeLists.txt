# glremote: libglremote.so, the LD_PRELOAD GLX interposer whose entries are generated from
# the same model as spyglass's wrappers, and the glremote launcher beside it.
set(gen "${CMAKE_CURRENT_BINARY_DIR}/generated")
glgen_generate(glremote EMIT glremote OUT_DIR "${gen}"
  OUTPUTS "${gen}/glr_types.h" "${gen}/glr_enums.h" "${gen}/glr_entries.c" "${gen}/glr_gl_entries.c"
  ARGS --api gl --api glx)

find_package(X11 REQUIRED)
add_library(glremote_lib SHARED
  src/backend.cpp
  src/displays.cpp src/drawables.cpp src/fbconfigs.cpp src/frame_pipeline.cpp src/framebuffers.cpp src/gl_default_framebuffer.cpp
  src/gl_real.cpp src/glx_configs.cpp src/glx_contexts.cpp src/glx_drawables.cpp src/glx_errors.cpp src/glx_queries.cpp
  src/init.cpp src/log.cpp src/presenter.cpp src/readback.cpp src/stats.cpp src/swap_control.cpp
  "${gen}/glr_entries.c")
add_dependencies(glremote_lib glremote_generate)
preloaded_library_sanitizers(glremote_lib)
target_include_directories(glremote_lib PRIVATE src "${gen}")
target_link_libraries(glremote_lib PRIVATE gl_dlsym glcontext_preloadable X11::X11 X11::Xext Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(glremote_lib PRIVATE ${PROJECT_WARNINGS})
set_source_files_properties("${gen}/glr_entries.c" PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
set_target_properties(glremote_lib PROPERTIES
  OUTPUT_NAME glremote
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# glremote's calls of its own GLX and GL entries bind to them, never to the program's.
target_link_options(glremote_lib PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined)

# libglremote_gl.so: an entry for every GL command, preloaded after libglremote.so only for
# a back end outside libglvnd's dispatch (OSMesa; src/gl_entries.h).
add_library(glremote_gl_lib SHARED src/gl_entries.c "${gen}/glr_gl_entries.c")
add_dependencies(glremote_gl_lib glremote_generate)
preloaded_library_sanitizers(glremote_gl_lib)
target_include_directories(glremote_gl_lib PRIVATE src "${gen}")
target_link_libraries(glremote_gl_lib PRIVATE glremote_lib)
target_compile_options(glremote_gl_lib PRIVATE ${PROJECT_WARNINGS})
set_source_files_properties("${gen}/glr_gl_entries.c" PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
set_target_properties(glremote_gl_lib PROPERTIES OUTPUT_NAME glremote_gl C_VISIBILITY_PRESET hidden)
target_link_options(glremote_gl_lib PRIVATE -Wl,--no-undefined)

add_executable(glremote_launcher launcher/glremote.cpp)
target_link_libraries(glremote_launcher PRIVATE preload_launcher X11::X11)
set_target_properties(glremote_launcher PROPERTIES OUTPUT_NAME glremote)
target_compile_options(glremote_launcher PRIVATE ${PROJECT_WARNINGS})
add_dependencies(glremote_launcher glremote_lib glremote_gl_lib)

install(TARGETS glremote_lib glremote_gl_lib LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS glremote_launcher RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
