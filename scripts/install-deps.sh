#!/usr/bin/env bash
# Installs every Debian package the project needs to build, test and benchmark.
# Idempotent: packages already present are skipped by apt-get, and the package
# lists are refreshed once per run.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config python3 git
  # the Khronos registry the generator reads
  khronos-api
  # GL contexts the loader and its tests run under (headers for the tests only)
  libosmesa6-dev libegl-dev libgl-dev libx11-dev libgl1-mesa-dri libegl-mesa0
  libglx-mesa0 xvfb xauth
  # command lines
  libcli11-dev
  # volren: NRRD volumes (Teem; libbz2 to size its bzip2 data), PNG images, MPI,
  # the study's plot
  libteem-dev libbz2-dev libpng-dev openmpi-bin libopenmpi-dev gnuplot-nox
  # volren --serve: the web server (Boost.Beast), its messages, JPEG frames
  libboost-dev nlohmann-json3-dev libturbojpeg0-dev
  # tests and benchmarks (the viewer's: a WebSocket client, headless Chromium)
  libgtest-dev libgmock-dev libbenchmark-dev gdb
  python3-websocket python3-selenium chromium chromium-driver
  # the fuzz targets (libFuzzer is clang's) and sanitizer reports' symbols
  clang libclang-rt-14-dev llvm
  # peers measured by the benchmarks and used as oracles by the tests (never
  # linked into the product): glxinfo, glxgears and eglinfo are mesa-utils'
  libglew-dev apitrace apitrace-tracers python3-vtk9 mesa-utils
  # glremote: MIT-SHM's header, and TigerVNC's Xvnc, an X server without GLX for its tests
  libxext-dev tigervnc-standalone-server
  # programs linked against Debian's libglew2.2 that the binary drop-in tests
  # run on our libGLEW.so.2.2: glewinfo and visualinfo (glew-utils), OpenSCAD
  glew-utils openscad
  # unu, which makes bench-scale's large volumes from the stent
  teem-apps
)

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: error: must run as root (apt-get)" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
echo "install-deps: ${#packages[@]} packages present"
