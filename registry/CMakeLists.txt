# The API registry every generator run reads: Khronos gl.xml and glx.xml from
# Debian's khronos-api, plus the project's supplement specs: EGL, OSMesa, and
# the units of GLEW 2.2 that the Khronos files lack.
set(KHRONOS_REGISTRY_DIR "/usr/share/khronos-api" CACHE PATH
    "Folder holding the Khronos gl.xml and glx.xml")

foreach(file gl.xml glx.xml)
  if(NOT EXISTS "${KHRONOS_REGISTRY_DIR}/${file}")
    message(FATAL_ERROR
      "registry: ${KHRONOS_REGISTRY_DIR}/${file} not found. Install the Debian package "
      "'khronos-api' (apt-get install khronos-api), or set -DKHRONOS_REGISTRY_DIR=<folder>.")
  endif()
endforeach()

set(GLGEN_REGISTRY_FILES
  "${KHRONOS_REGISTRY_DIR}/gl.xml"
  "${KHRONOS_REGISTRY_DIR}/glx.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/egl.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/osmesa.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/glew.xml"
  CACHE INTERNAL "Registry files, in the order the generator merges them")

file(GLOB GLGEN_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/generator/glgen/*.py"
     "${PROJECT_SOURCE_DIR}/generator/glgen/templates/*")
set(GLGEN_SOURCES ${GLGEN_SOURCES} "${PROJECT_SOURCE_DIR}/generator/glgen.py"
    CACHE INTERNAL "Generator sources: a change regenerates")
set(GLGEN "${PROJECT_SOURCE_DIR}/generator/glgen.py" CACHE INTERNAL "The generator")
