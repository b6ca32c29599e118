# libGLEW (shared and static) for the whole registry, its tools, and its
# install tree with a CMake package and a pkg-config file.
# SONAME libGLEW.so.2.2, GLEW 2.2's, so that programs linked against Debian's
# libglew2.2 load this library. libGLEW.so.2, this library's SONAME before it
# became a binary drop-in, stays as a link for programs built against it.
glgen_add_loader(GLEW OUTPUT_NAME GLEW SOVERSION 2.2)
set(GLEW_COMPAT_LINK "${CMAKE_CURRENT_BINARY_DIR}/libGLEW.so.2")
add_custom_command(TARGET GLEW POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink libGLEW.so.2.2 "${GLEW_COMPAT_LINK}"
  VERBATIM)
glgen_add_loader(GLEW_static STATIC OUTPUT_NAME GLEW)
add_library(GLEW::GLEW ALIAS GLEW)
add_library(GLEW::glew_s ALIAS GLEW_static)
get_target_property(GLEW_GENERATED_DIR GLEW GLEW_GENERATED_DIR)
set(GLEW_GENERATED_DIR "${GLEW_GENERATED_DIR}" PARENT_SCOPE)

add_subdirectory(tools)

# --- install ---------------------------------------------------------------
# The component glew-runtime is what a program linked against libGLEW.so.2.2
# needs (the shared library and its links): the Debian package that stands in
# for libglew2.2 holds it alone (cmake/Package.cmake).
install(TARGETS GLEW GLEW_static EXPORT GLEWTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT glew-runtime NAMELINK_COMPONENT glew-dev
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT glew-dev
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT glew-runtime)
install(FILES "${GLEW_COMPAT_LINK}" DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT glew-runtime)
install(FILES "${GLEW_GENERATED_DIR}/include/GL/glew.h" "${GLEW_GENERATED_DIR}/include/GL/glxew.h"
              "${GLEW_GENERATED_DIR}/include/GL/eglew.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL)
install(EXPORT GLEWTargets NAMESPACE GLEW:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/GLEW)

include(CMakePackageConfigHelpers)
configure_package_config_file(GLEWConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/GLEWConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/GLEW)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/GLEWConfigVersion.cmake"
  VERSION 2.2.0 COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/GLEWConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/GLEWConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/GLEW)
configure_file(glew.pc.in "${CMAKE_CURRENT_BINARY_DIR}/glew.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/glew.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
