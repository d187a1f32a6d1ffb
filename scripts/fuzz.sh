#!/usr/bin/env bash
# Fuzzes the robot-file reader and the derivation behind it (fuzz/) with
# libFuzzer, ASan and UBSan, for a bounded time.
#
#   scripts/fuzz.sh [SECONDS] [LIBFUZZER_ARGS...]   fuzz (default 60 s); exit 1 on any crash/hang/OOM
#   scripts/fuzz.sh --run FILE...                   run the target on given inputs (reproduce a crash)
#
# Builds build-fuzz/ with clang++ and KEDYN_FUZZ=ON (generator instrumented
# with -fsanitize=fuzzer-no-link,address,undefined). The checked-in seeds
# fuzz/corpus/ are copied into build-fuzz/corpus/, which the run extends (and
# which persists between runs; FUZZ_FRESH=1 starts again from the seeds).
# Crashing inputs are written to build-fuzz/artifacts/.
#
# Environment: FUZZ_JOBS=N runs N fuzzing processes in parallel (-fork=N);
# FUZZ_KEEP_GOING=1 keeps fuzzing past crashes, hangs and OOMs (fork mode;
# all are still written to artifacts/ and still make the exit status 1);
# FUZZ_SEED=S fixes libFuzzer's random seed.
set -euo pipefail
caller_dir=$(pwd)
cd "$(dirname "$0")/.."
root=$(pwd)
scripts/deps.sh

as_root() {
  if [ "$(id -u)" -ne 0 ]; then sudo "$@"; else "$@"; fi
}

# libFuzzer and the sanitizer runtimes come with compiler-rt, which Debian's
# clang only recommends (deps.sh installs without recommends).
cxx=${CXX_FUZZ:-clang++}
probe_dir=$(mktemp -d)
trap 'rm -rf "$probe_dir"' EXIT
probe() {
  printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' \
    >"$probe_dir/probe.cpp"
  "$cxx" -fsanitize=fuzzer,address,undefined "$probe_dir/probe.cpp" -o "$probe_dir/probe" >/dev/null 2>&1
}
if ! probe; then
  major=$("$cxx" -dumpversion | cut -d. -f1)
  echo "kedyn: $cxx -fsanitize=fuzzer does not link; installing libclang-rt-$major-dev"
  export DEBIAN_FRONTEND=noninteractive
  as_root apt-get install -y --no-install-recommends "libclang-rt-$major-dev" || {
    as_root apt-get update
    as_root apt-get install -y --no-install-recommends "libclang-rt-$major-dev"
  }
  probe || { echo "kedyn: $cxx -fsanitize=fuzzer,address,undefined still does not link" >&2; exit 2; }
fi

build=build-fuzz
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DKEDYN_FUZZ=ON -DKEDYN_BUILD_TESTS=OFF -DKEDYN_SANITIZE=OFF >/dev/null
if ! grep -qs '^robot_reader_fuzz:' "$build/Makefile" && [ ! -f "$build/build.ninja" ]; then
  echo "kedyn: no target robot_reader_fuzz: the top CMakeLists.txt needs" \
       "'if(KEDYN_FUZZ) add_subdirectory(fuzz) endif()' after add_subdirectory(generator)" >&2
  exit 2
fi
cmake --build "$build" --target robot_reader_fuzz -j"$(nproc)"
fuzzer="$root/$build/fuzz/robot_reader_fuzz"
[ -x "$fuzzer" ] || { echo "kedyn: $fuzzer was not built" >&2; exit 2; }

# CLN keeps its caches for the whole process: leaks at exit are not ours.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

if [ "${1:-}" = "--run" ]; then
  shift
  [ $# -gt 0 ] || { echo "usage: scripts/fuzz.sh --run FILE..." >&2; exit 2; }
  inputs=()
  for a in "$@"; do  # relative to where the script was called from
    if [[ $a == -* || $a == /* ]]; then inputs+=("$a"); else inputs+=("$caller_dir/$a"); fi
  done
  rm -rf "$probe_dir"
  exec "$fuzzer" -timeout=30 -rss_limit_mb=4096 "${inputs[@]}"
fi

seconds=60
if [ $# -gt 0 ] && [[ $1 =~ ^[0-9]+$ ]]; then seconds=$1; shift; fi

corpus="$build/corpus"
artifacts="$build/artifacts"
if [ "${FUZZ_FRESH:-0}" = 1 ]; then rm -rf "$corpus"; fi
mkdir -p "$corpus" "$artifacts"
cp fuzz/corpus/* "$corpus"/   # the checked-in seeds are never written to
for r in robots/*.yaml; do cp "$r" "$corpus/robot_$(basename "$r")"; done   # today's robots
before=$(find "$artifacts" -type f | wc -l)

args=(-max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -max_len=4096
      -dict=fuzz/robot.dict -artifact_prefix="$artifacts/" -print_final_stats=1)
if [ -n "${FUZZ_SEED:-}" ]; then args+=(-seed="$FUZZ_SEED"); fi
jobs=${FUZZ_JOBS:-1}
if [ "${FUZZ_KEEP_GOING:-0}" = 1 ]; then
  args+=(-fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
elif [ "$jobs" -gt 1 ]; then
  args+=(-fork="$jobs")
fi

echo "kedyn: fuzzing the robot reader for ${seconds} s (corpus $corpus, artifacts $artifacts)"
status=0
"$fuzzer" "${args[@]}" "$@" "$corpus" || status=$?

after=$(find "$artifacts" -type f | wc -l)
if [ "$status" -ne 0 ] || [ "$after" -gt "$before" ]; then
  echo "kedyn: the fuzzer found a bug (exit $status); reproducers in $artifacts:" >&2
  find "$artifacts" -type f -newer "$probe_dir" -printf '  %p\n' >&2 || true
  echo "kedyn: reproduce with scripts/fuzz.sh --run FILE" >&2
  exit 1
fi
echo "kedyn: no crash in ${seconds} s"
