# The contexts come from common/glcontext.
# glewinfo and visualinfo link the static loader: they read its internal
# tables (entry point names, reported extensions) to print each one's status.
add_library(tool_args STATIC tool_args.c)
target_link_libraries(tool_args PUBLIC glcontext PRIVATE GLEW_static)
target_compile_options(tool_args PRIVATE ${PROJECT_WARNINGS})

foreach(tool glewinfo visualinfo)
  add_executable(${tool} ${tool}.c)
  target_link_libraries(${tool} PRIVATE tool_args GLEW_static ${CMAKE_DL_LIBS})
  target_include_directories(${tool} PRIVATE ${PROJECT_SOURCE_DIR}/glew/src)
  target_compile_options(${tool} PRIVATE ${PROJECT_WARNINGS})
  install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
