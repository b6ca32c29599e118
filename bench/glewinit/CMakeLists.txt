# bench/glewinit: glewInit for the full loader, a subset loader and, when
# Debian's libglew-dev is installed, stock GLEW 2.2 on the same contexts.
glgen_add_loader(glew_subset STATIC VERSION 3.3 PROFILE core
  EXTENSIONS "GL_KHR_debug GL_ARB_texture_storage GL_ARB_direct_state_access GLX_ARB_create_context EGL_MESA_platform_surfaceless")

# One binary per loader and program: <loader> times glewInit,
# <loader>_experimental counts flags glewExperimental turns on.
function(add_glewinit_bench name loader)
  foreach(program glewinit_bench experimental_flags)
    set(target ${name})
    if(program STREQUAL "experimental_flags")
      set(target ${name}_experimental)
    endif()
    add_executable(${target} ${program}.c)
    target_link_libraries(${target} PRIVATE ${loader} glcontext ${CMAKE_DL_LIBS})
    target_compile_definitions(${target} PRIVATE LOADER_NAME="${name}")
    list(APPEND targets ${target})
  endforeach()
  set(glewinit_targets ${glewinit_targets} ${targets} PARENT_SCOPE)
endfunction()
add_glewinit_bench(full GLEW_static)
add_glewinit_bench(subset glew_subset)

# Stock GLEW is compiled separately, against the system header only: the
# target gets no include folder of ours.
find_library(STOCK_GLEW_LIBRARY NAMES libGLEW.so.2.2 PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(STOCK_GLEW_LIBRARY AND EXISTS /usr/include/GL/glew.h)
  add_glewinit_bench(stock ${STOCK_GLEW_LIBRARY})
endif()

# The registry's GL extension names, for the experimental_flags count.
get_target_property(full_dir GLEW GLEW_GENERATED_DIR)

set(runner ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_glewinit.py
           --bin-dir ${CMAKE_CURRENT_BINARY_DIR} --tables ${full_dir}/src/glew_tables.c)
add_custom_target(bench-glewinit COMMAND ${runner} --processes 15 --repeats 200
                  DEPENDS ${glewinit_targets} USES_TERMINAL)
add_dependencies(bench bench-glewinit)
if(BUILD_TESTING)
  add_test(NAME bench.glewinit COMMAND ${runner} --processes 2 --repeats 5)
  set_tests_properties(bench.glewinit PROPERTIES LABELS bench-smoke)
endif()
