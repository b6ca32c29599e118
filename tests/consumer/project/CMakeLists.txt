# A small program that uses an installed GLEW the way users do.
cmake_minimum_required(VERSION 3.25)
project(glew_consumer C)
find_package(GLEW 2.2 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE GLEW::GLEW PkgConfig::OSMESA)
