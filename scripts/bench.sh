#!/usr/bin/env bash
# Benchmarks (not part of the test suite): Google Benchmark timings of every
# case, then instructions per call from callgrind, which are repeatable on a
# noisy machine: (Ir(2N calls) - Ir(N calls)) / N, so start-up cancels.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target bench_kernels
bench=build/bench/bench_kernels
"$bench" --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
n=2000
echo
printf '%-28s %s\n' "case" "instructions/call"
for c in $("$bench" --benchmark_list_tests=true); do
  ir() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bench" --calls "$c" "$1" 2>&1 |
      sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
  }
  a=$(ir "$n"); b=$(ir $((2 * n)))
  printf '%-28s %s\n' "$c" $(((b - a) / n))
done
