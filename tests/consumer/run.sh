#!/usr/bin/env bash
# Installs the build into a scratch prefix, then builds and runs a consumer
# project against it, once through CMake's package and once through pkg-config.
# run.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
# The binary drop-in's files: the library, GLEW 2.2's SONAME link, and the old
# SONAME's link for programs built against it.
lib="$prefix/lib"
[ "$(readlink "$lib/libGLEW.so.2.2")" = libGLEW.so.2.2.0 ] || { echo "consumer: error: $lib/libGLEW.so.2.2"; exit 1; }
[ "$(readlink "$lib/libGLEW.so.2")" = libGLEW.so.2.2 ] || { echo "consumer: error: $lib/libGLEW.so.2"; exit 1; }
objdump -p "$lib/libGLEW.so.2.2.0" | grep -Eq "SONAME +libGLEW\.so\.2\.2$" \
  || { echo "consumer: error: $lib/libGLEW.so.2.2.0: SONAME is not libGLEW.so.2.2"; exit 1; }
echo "consumer: installed libGLEW.so.2.2.0, SONAME libGLEW.so.2.2, libGLEW.so.2 -> libGLEW.so.2.2"

cmake -S "$here/project" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_RPATH="$prefix/lib" >/dev/null
cmake --build "$work/cmake-build" >/dev/null
LD_LIBRARY_PATH="$prefix/lib" "$work/cmake-build/consumer"

export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
cc -std=c11 -Wall -Wextra -Werror "$here/project/main.c" -o "$work/pc-consumer" \
   $(pkg-config --cflags --libs glew osmesa) -Wl,-rpath,"$prefix/lib"
"$work/pc-consumer"
