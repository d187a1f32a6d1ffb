#!/usr/bin/env bash
# Second command of the README (and of CI): install what is missing, build,
# run the whole test suite, then again the suite built with ASan and UBSan
# (kernels, reader, reference and physics tests), then fuzz the reader for a minute.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
jobs=$(nproc)
# The wall time of each phase, for CI's log (CI must stay well under 45 min).
phase_start=$SECONDS
phase() { echo "kedyn: $1 took $((SECONDS - phase_start)) s (total $SECONDS s)"; phase_start=$SECONDS; }

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
phase "Release build"
(cd build && ctest -j"$jobs" --output-on-failure)
phase "Release ctest"

# CLN keeps its caches for the whole process: leaks at exit are not ours.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
sanitized="physics|test_reader|test_slp|test_identify:|test_invalid_input|test_from_pose|test_from_joints:|test_no_alloc|cli|example"
# Debug, but with line tables only (-g1): the sanitizers' reports still name
# file and line, and the Eigen-heavy tests compile 15 % faster, with objects
# half the size, than with full debug information (-g).
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DKEDYN_SANITIZE=ON >/dev/null
# Only what those tests run (target kedyn_sanitized_tests): the baked kernels,
# the bench and the other tests are not rebuilt with the sanitizers (the
# kernels' compile test with g++ and clang++ has run in the Release build).
cmake --build build-sanitize -j"$jobs" --target kedyn_sanitized_tests
phase "sanitized build"
(cd build-sanitize && ctest -j"$jobs" --output-on-failure -R "$sanitized")
phase "sanitized ctest"
# A bounded fuzzing run of the robot-file reader and the derivation (libFuzzer).
scripts/fuzz.sh 60
phase "fuzz build and run"
echo "kedyn: all tests passed"
