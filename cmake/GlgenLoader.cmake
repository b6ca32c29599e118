# glgen_add_loader(<name> [STATIC] [VERSION x.y] [PROFILE compat|core]
#                  [EXTENSIONS "GL_A GL_B ..."] [OUTPUT_NAME n] [SOVERSION s])
#
# Generates a GLEW-compatible loader for one selection of the registry and
# builds it with the hand-written runtime. The generated headers live in the
# build tree only: <binary dir>/<name>/include. Without VERSION, PROFILE and
# EXTENSIONS the loader covers the whole registry.
set(GLEW_RUNTIME_SOURCES
  ${PROJECT_SOURCE_DIR}/glew/src/platform.c
  ${PROJECT_SOURCE_DIR}/glew/src/units.c
  ${PROJECT_SOURCE_DIR}/glew/src/resolve.c
  ${PROJECT_SOURCE_DIR}/glew/src/init.c
  ${PROJECT_SOURCE_DIR}/glew/src/query.c)

function(glgen_add_loader name)
  cmake_parse_arguments(arg "STATIC" "VERSION;PROFILE;EXTENSIONS;OUTPUT_NAME;SOVERSION" "" ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  set(select_args)
  if(arg_VERSION)
    list(APPEND select_args --version ${arg_VERSION})
  endif()
  if(arg_PROFILE)
    list(APPEND select_args --profile ${arg_PROFILE})
  endif()
  if(DEFINED arg_EXTENSIONS)
    # An empty list still means "only these", so pass it through a file.
    file(WRITE "${out}.extensions" "${arg_EXTENSIONS}\n")
    list(APPEND select_args "--extensions=@${out}.extensions")
  endif()
  set(generated
    "${out}/include/GL/glew.h" "${out}/include/GL/glxew.h" "${out}/include/GL/eglew.h"
    "${out}/src/glew_tables.c")
  add_custom_command(
    OUTPUT "${out}/generated.stamp"
    BYPRODUCTS ${generated}
    COMMAND Python3::Interpreter "${GLGEN}" --registry ${GLGEN_REGISTRY_FILES}
            --api gl --api glx --api egl ${select_args} --emit loader --out-dir "${out}"
    COMMAND ${CMAKE_COMMAND} -E touch "${out}/generated.stamp"
    DEPENDS ${GLGEN_SOURCES} ${GLGEN_REGISTRY_FILES}
    COMMENT "glgen: generating loader ${name}"
    VERBATIM)
  add_custom_target(${name}_generate DEPENDS "${out}/generated.stamp")

  if(arg_STATIC)
    add_library(${name} STATIC ${GLEW_RUNTIME_SOURCES} "${out}/src/glew_tables.c")
  else()
    add_library(${name} SHARED ${GLEW_RUNTIME_SOURCES} "${out}/src/glew_tables.c")
  endif()
  add_dependencies(${name} ${name}_generate)
  # BEFORE: our generated GL/glew.h must win over a system /usr/include/GL/glew.h.
  target_include_directories(${name} BEFORE PUBLIC
    $<BUILD_INTERFACE:${out}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/glew/src)
  target_link_libraries(${name} PRIVATE ${CMAKE_DL_LIBS})
  target_compile_options(${name} PRIVATE ${PROJECT_WARNINGS})
  set_target_properties(${name} PROPERTIES
    C_VISIBILITY_PRESET hidden
    GLEW_GENERATED_DIR "${out}")
  if(arg_OUTPUT_NAME)
    set_target_properties(${name} PROPERTIES OUTPUT_NAME ${arg_OUTPUT_NAME})
  endif()
  if(arg_SOVERSION)
    set_target_properties(${name} PROPERTIES SOVERSION ${arg_SOVERSION}
                          VERSION 2.2.0)
  endif()
endfunction()
