#!/usr/bin/env bash
# Second command of the README (and of CI): install what is missing, build,
# run the whole test suite, then again the suite built with ASan and UBSan
# (kernels, reader, reference and physics tests), then fuzz the reader for a minute.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
jobs=$(nproc)

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
(cd build && ctest -j"$jobs" --output-on-failure)

# CLN keeps its caches for the whole process: leaks at exit are not ours.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
sanitized="physics|test_reader|test_slp|test_identify:|test_invalid_input|test_from_pose|test_from_joints:|test_no_alloc|cli|example"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DKEDYN_SANITIZE=ON >/dev/null
# Only what those tests run (target kedyn_sanitized_tests): the baked kernels,
# the bench and the other tests are not rebuilt with the sanitizers (the
# kernels' compile test with g++ and clang++ has run in the Release build).
cmake --build build-sanitize -j"$jobs" --target kedyn_sanitized_tests
(cd build-sanitize && ctest -j"$jobs" --output-on-failure -R "$sanitized")
# A bounded fuzzing run of the robot-file reader and the derivation (libFuzzer).
scripts/fuzz.sh 60
echo "kedyn: all tests passed"
