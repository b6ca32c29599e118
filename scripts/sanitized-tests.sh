#!/usr/bin/env bash
# sanitized-tests.sh BUILD_DIR: the test suite of a -DPROJECT_SANITIZE=address,undefined
# build (CI's second pass). Any sanitizer report fails the test that caused it.
#
# What the pass leaves out, and why:
# - bench-smoke: timings under ASan mean nothing, and they are the slowest tests.
# - golden (GL golden traces): --deterministic numbers pointers in the order of
#   their addresses, and ASan lays out stacks differently, so the tokens differ.
# - leak checking in processes under mpirun (labels mpi): Open MPI unloads its
#   plugins before LeakSanitizer runs, so their leaks cannot be named, let
#   alone suppressed. Memory errors and UB there still fail the pass.
# - leak checking in the slab test of the target guard: LeakSanitizer's own
#   tracer crashed at that process's exit in two CI runs in a row ("Tracer
#   caught signal 11", a known fault of the runtime, google/sanitizers#1353),
#   after the test had passed; alone it passed 14 of 14. It runs without
#   leak checking, still under ASan and UBSan.
# Third-party leaks elsewhere are suppressed by module in tests/sanitizers/lsan.supp.
set -euo pipefail
build=$1
root="$(cd "$(dirname "$0")/.." && pwd)"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The spyglass shim and its test programs carry no ASan runtime (see
# CMakeLists.txt), so a traced ASan program does not get it first.
asan=verify_asan_link_order=0:detect_stack_use_after_return=0
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"

tracer_crash=PredictedTargetErrorBoundsTheRenderedOneOnSlabs
ASAN_OPTIONS="$asan:detect_leaks=1" ctest --test-dir "$build" --output-on-failure -j2 -LE "bench-smoke|golden|mpi|fuzz" \
  -E "$tracer_crash"
ASAN_OPTIONS="$asan:detect_leaks=0" ctest --test-dir "$build" --output-on-failure -j2 -L mpi -LE "bench-smoke|golden"
ASAN_OPTIONS="$asan:detect_leaks=0" ctest --test-dir "$build" --output-on-failure -R "$tracer_crash"
