cmake_minimum_required(VERSION 3.25)
project(glew_spyglass_volren
  VERSION 0.1.0
  DESCRIPTION "GLEW-compatible loader, spyglass GL tracer and volren renderer from one registry"
  LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of source: cmake -S . -B build")
endif()

# Warnings for our own code only; generated code and third-party headers are
# compiled with the same flags, so they must be clean too.
set(PROJECT_WARNINGS -Wall -Wextra)

# A sanitized build (CI's second pass): -DPROJECT_SANITIZE=address,undefined.
# Every target is instrumented except what is preloaded into other programs
# (spyglass's shim and the loader tests' preload library), which get UBSan
# only: an ASan runtime must come first in a process, and a preloaded
# library cannot put it there for a program that was built without it.
set(PROJECT_SANITIZE "" CACHE STRING "sanitizers for every target, e.g. address,undefined (empty: none)")
if(PROJECT_SANITIZE)
  add_compile_options(-fsanitize=${PROJECT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${PROJECT_SANITIZE})
endif()
# preloaded_library_sanitizers(TARGET): UBSan alone for a library that is
# LD_PRELOADed into programs, and for the programs it is preloaded into.
# without_sanitizers(TARGET): test fixtures that crash on purpose (a store
# through NULL is the point), so UBSan must not stop them first.
function(without_sanitizers target)
  if(PROJECT_SANITIZE)
    target_compile_options(${target} PRIVATE -fno-sanitize=all)
    target_link_options(${target} PRIVATE -fno-sanitize=all)
  endif()
endfunction()
function(preloaded_library_sanitizers target)
  if(PROJECT_SANITIZE MATCHES "address")
    target_compile_options(${target} PRIVATE -fno-sanitize=address)
    target_link_options(${target} PRIVATE -fno-sanitize=address)
  endif()
endfunction()

# The tests' Python modules (websocket, selenium) are Debian packages
# (scripts/install-deps.sh) that only the system interpreter sees; a pyenv or
# venv python3 earlier on PATH lacks them. -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the generator and the tests")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)
# JSON: volren --serve's messages, spyglass's state dumps (a header-only Debian package).
find_package(nlohmann_json 3 REQUIRED)

include(GNUInstallDirs)
include(CTest)
include(cmake/Glgen.cmake)
include(cmake/MpiTests.cmake)

add_subdirectory(registry)
add_subdirectory(common/glcontext)
add_subdirectory(glew)
add_subdirectory(common/launcher)
add_subdirectory(common/gl_dlsym)
add_subdirectory(common/web_server)
add_subdirectory(spyglass)
add_subdirectory(glremote)
add_subdirectory(volren)

# The benchmarks drive programs the tests build, so they come with the tests.
if(BUILD_TESTING)
  add_subdirectory(generator/tests)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()

include(cmake/Package.cmake)
