# context_request: one context request and its GLX, EGL and OSMesa attribute lists, for
# glcontext and glremote's back ends. Position independent and without ASan: it is linked
# into libglremote.so too, which carries no ASan runtime.
add_library(context_request STATIC context_request.c)
set_target_properties(context_request PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_include_directories(context_request PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(context_request PRIVATE ${PROJECT_WARNINGS})
preloaded_library_sanitizers(context_request)

# glcontext: a GLX, EGL or OSMesa context chosen at run time (dlopen, no link to any GL
# library), one file per platform. Used by glewinfo, visualinfo, volren, tests and benches.
add_library(glcontext STATIC glcontext.c glcontext_util.c glcontext_osmesa.c glcontext_egl.c glcontext_glx.c)
target_include_directories(glcontext PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glcontext PRIVATE context_request ${CMAKE_DL_LIBS})
target_compile_options(glcontext PRIVATE ${PROJECT_WARNINGS})
