# Programs the spyglass tests run with and without the tracer preloaded. They
# are plain C11 against the system's GL, GLX, EGL and OSMesa libraries, never
# the project's loader, so that every gl* call is a real call into a system
# library that a preload shim can interpose.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Plain libGL.so.1 and libEGL.so.1, as a hand build with -lGL -lEGL gets:
# FindOpenGL's GLVND targets would link libOpenGL/libGLX instead.
find_library(SPY_LIBGL NAMES GL REQUIRED)
find_library(SPY_LIBEGL NAMES EGL REQUIRED)
# As a plain path too: CMake keeps plain paths in the order given.
find_library(SPY_LIBOSMESA NAMES OSMesa REQUIRED)
find_package(X11 REQUIRED)
find_package(Threads REQUIRED)

# spy_executable(TARGET SOURCE LIBS...): builds SOURCE as TARGET, linking LIBS in the
# order given (the order in which the program's gl* symbols bind).
function(spy_executable target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${ARGN})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  # They run with the shim preloaded, so they cannot carry an ASan runtime,
  # and some crash on purpose, which UBSan would stop first.
  without_sanitizers(${target})
  # ENABLE_EXPORTS (-rdynamic): dladdr, and so --symbolize, sees main and friends.
  set_target_properties(${target} PROPERTIES
    C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF ENABLE_EXPORTS ON)
endfunction()

# spy_program(NAME LIBS...): NAME.c as spy_NAME.
function(spy_program name)
  spy_executable(spy_${name} ${name}.c ${ARGN})
endfunction()

spy_program(osmesa_calls PkgConfig::OSMESA)
spy_program(debug_callback PkgConfig::OSMESA)
spy_program(robustness PkgConfig::OSMESA)
# Loads GL with dlopen only: X11 is its one GL-free link.
spy_program(dlopen_gl X11::X11 ${CMAKE_DL_LIBS})
spy_program(crash_after PkgConfig::OSMESA)
spy_program(threads PkgConfig::OSMESA Threads::Threads)
spy_program(forker PkgConfig::OSMESA)
spy_program(glx_frames ${SPY_LIBGL} X11::X11)
spy_program(egl_surfaceless ${SPY_LIBEGL} ${SPY_LIBGL})
# libOSMesa first: its gl* exports work on the GLX and EGL contexts too (they
# dispatch through Mesa's shared libglapi), libGL's do nothing under OSMesa.
spy_program(uniform_loop ${SPY_LIBOSMESA} ${SPY_LIBGL} ${SPY_LIBEGL} X11::X11)
spy_program(state_scene ${SPY_LIBOSMESA} ${SPY_LIBGL} ${SPY_LIBEGL} X11::X11)
spy_program(ui_scene ${SPY_LIBOSMESA} ${SPY_LIBGL} ${SPY_LIBEGL} X11::X11)
# The same scene at 256 x 256, for the debugger's benchmark (bench/ui_stop).
spy_executable(spy_ui_scene_256 ui_scene.c ${SPY_LIBOSMESA} ${SPY_LIBGL} ${SPY_LIBEGL} X11::X11)
target_compile_definitions(spy_ui_scene_256 PRIVATE SIZE=256)
spy_program(no_gl)
spy_program(signals PkgConfig::OSMESA)
spy_program(cancel PkgConfig::OSMESA Threads::Threads)
