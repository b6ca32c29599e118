# glgen_add_loader(<name> [STATIC] [VERSION x.y] [PROFILE compat|core]
#                  [EXTENSIONS "GL_A GL_B ..."] [OUTPUT_NAME n] [SOVERSION s]
#                  [LOAD_ALL_GL])
#
# Generates a GLEW-compatible loader for one selection of the registry and
# builds it with the hand-written runtime. The generated headers live in the
# build tree only: <binary dir>/<name>/include. Without VERSION, PROFILE and
# EXTENSIONS the loader covers the whole registry, with the extensions gl.xml
# lists for GL ES only among the GL units, as GLEW 2.2 has them. LOAD_ALL_GL resolves GL
# 1.0/1.1 through the context too, so the program links no libGL.
set(GLEW_RUNTIME_SOURCES
  ${PROJECT_SOURCE_DIR}/glew/src/platform.c
  ${PROJECT_SOURCE_DIR}/glew/src/units.c
  ${PROJECT_SOURCE_DIR}/glew/src/resolve.c
  ${PROJECT_SOURCE_DIR}/glew/src/init.c
  ${PROJECT_SOURCE_DIR}/glew/src/query.c)

# glgen_generate(<name> EMIT <what> OUT_DIR <dir> OUTPUTS <files...> [ARGS <args...>]
#                [DEPENDS <files...>])
# runs the generator at build time; <name>_generate is the target to depend on.
function(glgen_generate name)
  cmake_parse_arguments(arg "" "EMIT;OUT_DIR" "OUTPUTS;ARGS;DEPENDS" ${ARGN})
  add_custom_command(
    OUTPUT "${arg_OUT_DIR}/generated.stamp"
    BYPRODUCTS ${arg_OUTPUTS}
    COMMAND Python3::Interpreter "${GLGEN}" --registry ${GLGEN_REGISTRY_FILES}
            ${arg_ARGS} --emit ${arg_EMIT} --out-dir "${arg_OUT_DIR}"
    COMMAND ${CMAKE_COMMAND} -E touch "${arg_OUT_DIR}/generated.stamp"
    DEPENDS ${GLGEN_SOURCES} ${GLGEN_REGISTRY_FILES} ${arg_DEPENDS}
    COMMENT "glgen: generating ${arg_EMIT} ${name}"
    VERBATIM)
  add_custom_target(${name}_generate DEPENDS "${arg_OUT_DIR}/generated.stamp")
endfunction()

function(glgen_add_loader name)
  cmake_parse_arguments(arg "STATIC;LOAD_ALL_GL" "VERSION;PROFILE;EXTENSIONS;OUTPUT_NAME;SOVERSION" "" ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  set(select_args)
  if(arg_VERSION)
    list(APPEND select_args --version ${arg_VERSION})
  endif()
  if(arg_PROFILE)
    list(APPEND select_args --profile ${arg_PROFILE})
  endif()
  if(DEFINED arg_EXTENSIONS)
    # An empty list still means "only these", so pass it through a file;
    # copied only when it changes, so that a new list regenerates the loader.
    file(WRITE "${out}.extensions.in" "${arg_EXTENSIONS}\n")
    configure_file("${out}.extensions.in" "${out}.extensions" COPYONLY)
    list(APPEND select_args "--extensions=@${out}.extensions")
    set(extensions_file "${out}.extensions")
  endif()
  if(arg_LOAD_ALL_GL)
    list(APPEND select_args --load-all-gl)
  endif()
  set(generated
    "${out}/include/GL/glew.h" "${out}/include/GL/glxew.h" "${out}/include/GL/eglew.h"
    "${out}/src/glew_tables.c")
  glgen_generate(${name} EMIT loader OUT_DIR "${out}" OUTPUTS ${generated}
                 ARGS --api gl --api glx --api egl --gles-extensions ${select_args} DEPENDS ${extensions_file})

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
