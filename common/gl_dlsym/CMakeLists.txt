# gl_dlsym: dlsym interposed on GL libraries' handles, for the preload libraries.
add_library(gl_dlsym STATIC gl_dlsym.cpp)
set_target_properties(gl_dlsym PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(gl_dlsym PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gl_dlsym PUBLIC ${CMAKE_DL_LIBS})
target_compile_options(gl_dlsym PRIVATE ${PROJECT_WARNINGS})
# Linked into the preload libraries, which carry no ASan runtime.
preloaded_library_sanitizers(gl_dlsym)
