# `cpack` in a build tree makes a Debian package, libglew2.2-glgen, that stands
# in for Debian's libglew2.2: our libGLEW.so.2.2 alone (the component
# glew-runtime), providing libglew2.2 at GLEW's version so that the packages
# which depend on it stay installed, and replacing and conflicting with it so
# that dpkg swaps one for the other. Build it from a tree configured with
# -DCMAKE_INSTALL_PREFIX=/usr, so the library lands where libglew2.2's did
# (/usr/lib/<multiarch>); see the README.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glew-glgen)
set(CPACK_PACKAGE_VERSION 2.2.0)
set(CPACK_PACKAGE_CONTACT "glew-glgen maintainers <maintainers@users.noreply.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "OpenGL extension loader with GLEW 2.2's ABI, for GLX, EGL and OSMesa")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL glew-runtime)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_GLEW-RUNTIME_PACKAGE_NAME libglew2.2-glgen)
set(CPACK_DEBIAN_GLEW-RUNTIME_PACKAGE_SECTION libs)
# The version provided is the installed libglew2.2's, when there is one: Debian's
# glew-utils and libglew-dev depend on exactly it (2.2.0-4+b1 on Debian 12).
execute_process(COMMAND dpkg-query -W -f=\${Version} libglew2.2
                OUTPUT_VARIABLE LIBGLEW_DEBIAN_VERSION RESULT_VARIABLE dpkg_status ERROR_QUIET)
if(NOT dpkg_status EQUAL 0 OR LIBGLEW_DEBIAN_VERSION STREQUAL "")
  set(LIBGLEW_DEBIAN_VERSION 2.2.0-4+b1)
endif()
set(CPACK_DEBIAN_GLEW-RUNTIME_PACKAGE_PROVIDES "libglew2.2 (= ${LIBGLEW_DEBIAN_VERSION})")
set(CPACK_DEBIAN_GLEW-RUNTIME_PACKAGE_REPLACES "libglew2.2")
set(CPACK_DEBIAN_GLEW-RUNTIME_PACKAGE_CONFLICTS "libglew2.2")
# Depends from dpkg-shlibdeps (libGLEW's only NEEDED entry is libc: tests/abi).
set(CPACK_DEBIAN_GLEW-RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_COMPONENT_GLEW-RUNTIME_DESCRIPTION
    "libGLEW.so.2.2 as a binary drop-in for GLEW 2.2: the same exported symbols, with no false\n positives, OSMesa and EGL contexts, and a faster glewInit.")
include(CPack)
