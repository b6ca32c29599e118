# The launchers' shared parts: the command line (CLI11) and preload-and-exec.
find_package(CLI11 REQUIRED CONFIG)
add_library(preload_launcher STATIC command_line.cpp preload.cpp)
target_link_libraries(preload_launcher PUBLIC CLI11::CLI11)
target_include_directories(preload_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(preload_launcher PRIVATE ${PROJECT_WARNINGS})
