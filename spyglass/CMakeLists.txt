# spyglass: libspyglass.so, the LD_PRELOAD shim whose wrappers are generated
# from the same model as the loader, and the spyglass launcher beside it.
set(gen "${CMAKE_CURRENT_BINARY_DIR}/generated")
glgen_generate(spyglass EMIT spyglass OUT_DIR "${gen}"
  OUTPUTS "${gen}/spy_types.h" "${gen}/spy_wrappers.c" "${gen}/spy_enums.c" "${gen}/spy_states.c"
  ARGS --api gl --api glx --api egl --api osmesa --state-table ${PROJECT_SOURCE_DIR}/registry/gl_state.xml
  DEPENDS ${PROJECT_SOURCE_DIR}/registry/gl_state.xml)

# Everything but the process hooks (init: constructor and exit/exec; signals):
# the formatter's fuzzer links these into a program of its own.
set(SPYGLASS_CORE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/shim/config.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shim/format.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shim/output.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shim/resolve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shim/special.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shim/trace.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shim/signal_stack.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shim/state_dump.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shim/gl_state.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shim/gl_images.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shim/gl_program.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shim/gl_objects.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shim/debugger.cpp
  "${gen}/spy_wrappers.c" "${gen}/spy_enums.c" "${gen}/spy_states.c" CACHE INTERNAL "")
set(SPYGLASS_GENERATED_DIR "${gen}" CACHE INTERNAL "")
# The shim's headers, and the UI library's interface (headers only: the shim never links it).
set(SPYGLASS_CORE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/shim ${CMAKE_CURRENT_SOURCE_DIR}/ui
  ${PROJECT_SOURCE_DIR}/common/web_server "${gen}" CACHE INTERNAL "")
add_library(spyglass_shim SHARED ${SPYGLASS_CORE_SOURCES} shim/init.cpp shim/exec.cpp shim/dl.cpp shim/signals.cpp)
add_dependencies(spyglass_shim spyglass_generate)
preloaded_library_sanitizers(spyglass_shim)
target_include_directories(spyglass_shim PRIVATE ${SPYGLASS_CORE_INCLUDES})
target_link_libraries(spyglass_shim PRIVATE gl_dlsym nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_options(spyglass_shim PRIVATE ${PROJECT_WARNINGS})
# The generated wrappers use every registry signature as written.
set_source_files_properties("${gen}/spy_wrappers.c" PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
set_target_properties(spyglass_shim PROPERTIES
  OUTPUT_NAME spyglass
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# References inside the shim bind to the shim: an application's own glFoo
# cannot hijack them.
target_link_options(spyglass_shim PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined)

# libspyglass_ui.so: the --ui debugger's web server and page, which the shim loads with
# dlopen under --ui only. Loaded into any program, so like the shim: PIC, no ASan, only its
# entry point exported.
set(debugger_page_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/debugger_page.cpp)
add_custom_command(OUTPUT ${debugger_page_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/ui/page.html -DOUTPUT=${debugger_page_cpp}
          -DFUNCTION=debugger_page -DNAMESPACE=spy_ui -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ui/page.html ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the debugger page")
add_library(spyglass_ui MODULE ui/ui_library.cpp ${debugger_page_cpp})
target_link_libraries(spyglass_ui PRIVATE web_server_preloadable)
target_include_directories(spyglass_ui PRIVATE ui)
preloaded_library_sanitizers(spyglass_ui)
target_compile_options(spyglass_ui PRIVATE ${PROJECT_WARNINGS})
set_target_properties(spyglass_ui PROPERTIES
  OUTPUT_NAME spyglass_ui PREFIX lib C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(spyglass_ui PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined -Wl,--exclude-libs,ALL)
add_dependencies(spyglass_shim spyglass_ui)

# The options apart, so the fuzzer can parse command lines without exec'ing.
add_library(spyglass_options STATIC launcher/options.cpp)
target_link_libraries(spyglass_options PUBLIC preload_launcher)
target_include_directories(spyglass_options PUBLIC launcher)
target_compile_options(spyglass_options PRIVATE ${PROJECT_WARNINGS})
add_executable(spyglass_launcher launcher/spyglass.cpp launcher/state_diff.cpp)
target_link_libraries(spyglass_launcher PRIVATE spyglass_options nlohmann_json::nlohmann_json)
set_target_properties(spyglass_launcher PROPERTIES OUTPUT_NAME spyglass)
target_compile_options(spyglass_launcher PRIVATE ${PROJECT_WARNINGS})
add_dependencies(spyglass_launcher spyglass_shim)

install(TARGETS spyglass_shim spyglass_ui LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS spyglass_launcher RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
