# The generated headers compile with the system's GL, GLX, EGL and OSMesa
# headers in either order, in C99, C11 and C++, without a warning; and a build
# against GLEW::GLEW finds our generated GL/glew.h, never the system's.
get_target_property(glew_dir GLEW GLEW_GENERATED_DIR)
set(orders
  "GL/glew.h GL/osmesa.h" "GL/osmesa.h GL/glew.h"
  "GL/glew.h EGL/egl.h" "EGL/egl.h GL/glew.h"
  "GL/glew.h GL/glx.h" "GL/glx.h GL/glew.h"
  "GL/gl.h GL/glext.h GL/glew.h"
  "GL/glew.h GL/glxew.h GL/glx.h"
  "GL/glew.h GL/eglew.h EGL/egl.h EGL/eglext.h"
  "EGL/egl.h EGL/eglext.h GL/glew.h GL/eglew.h")
foreach(order IN LISTS orders)
  string(REPLACE " " ";" headers "${order}")
  string(REGEX REPLACE "[^A-Za-z0-9]+" "_" id "${order}")
  set(src "${CMAKE_CURRENT_BINARY_DIR}/order_${id}.c")
  set(text "")
  foreach(h IN LISTS headers)
    string(APPEND text "#include <${h}>\n")
  endforeach()
  string(APPEND text "int main(void) { return GLEW_OK; }\n")
  file(WRITE "${src}" "${text}")
  foreach(lang c99 c11 c++17)
    if(lang STREQUAL "c++17")
      set(cmd ${CMAKE_CXX_COMPILER} -std=c++17 -x c++)
    else()
      set(cmd ${CMAKE_C_COMPILER} -std=${lang})
    endif()
    add_test(NAME headers.${lang}.${id}
      COMMAND ${cmd} -Wall -Wextra -pedantic -Werror -fsyntax-only -I${glew_dir}/include "${src}")
    set_tests_properties(headers.${lang}.${id} PROPERTIES LABELS unit)
  endforeach()
endforeach()

# The C API from C11, through the same target a user links.
add_executable(c_api_test c_api_test.cpp c_api_probe.c)
target_link_libraries(c_api_test PRIVATE GLEW glcontext GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(c_api_test PRIVATE GLEW_BUILD_LIB_DIR="$<TARGET_FILE_DIR:GLEW>")
target_compile_options(c_api_test PRIVATE ${PROJECT_WARNINGS})
set_source_files_properties(c_api_probe.c PROPERTIES COMPILE_OPTIONS "-std=c11;-pedantic")
gtest_discover_tests(c_api_test TEST_PREFIX "c_api." PROPERTIES LABELS unit)
