# context_request: one context request and its GLX, EGL and OSMesa attribute lists, for
# glcontext and glremote's back ends. Position independent and without ASan: it is linked
# into libglremote.so too, which carries no ASan runtime.
add_library(context_request STATIC context_request.c)
set_target_properties(context_request PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_include_directories(context_request PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(context_request PRIVATE ${PROJECT_WARNINGS})
preloaded_library_sanitizers(context_request)

# glcontext: a GLX, EGL or OSMesa context chosen at run time (dlopen, no link to any GL
# library), one file per platform, and bare contexts on the same platform files
# (glcontext_bare.h). Used by glewinfo, visualinfo, volren, tests and benches; the same
# sources position independent, hidden and without ASan for libglremote.so's back end.
set(glcontext_sources glcontext.c glcontext_bare.c glcontext_util.c glcontext_osmesa.c glcontext_egl.c
    glcontext_glx.c)
add_library(glcontext STATIC ${glcontext_sources})
add_library(glcontext_preloadable STATIC ${glcontext_sources})
set_target_properties(glcontext_preloadable PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
preloaded_library_sanitizers(glcontext_preloadable)
foreach(target glcontext glcontext_preloadable)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC context_request PRIVATE ${CMAKE_DL_LIBS})
  target_compile_options(${target} PRIVATE ${PROJECT_WARNINGS})
endforeach()
