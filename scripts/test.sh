#!/usr/bin/env bash
# The whole test suite from a clean clone: install, configure, build, ctest,
# then the same suite under AddressSanitizer and UndefinedBehaviorSanitizer,
# then the fuzz smoke runs. This is the README's second command and what CI
# runs (.ci/run). About 20 minutes on 2 cores from a fresh clone.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

echo "== 1/3: the test suite (build/)"
cmake -S . -B build
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2

echo "== 2/3: the test suite under ASan and UBSan (build-sanitize/)"
cmake -S . -B build-sanitize -DPROJECT_SANITIZE=address,undefined
cmake --build build-sanitize -j2
bash scripts/sanitized-tests.sh build-sanitize

echo "== 3/3: fuzz smoke runs, libFuzzer with clang (build-fuzz/)"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DPROJECT_FUZZ=ON -DPROJECT_SANITIZE=address,undefined,fuzzer-no-link
cmake --build build-fuzz -j2 --target fuzzers
ctest --test-dir build-fuzz --output-on-failure -L fuzz -R '^fuzz\.'
