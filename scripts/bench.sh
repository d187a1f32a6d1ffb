#!/usr/bin/env bash
# Benchmarks (not part of the test suite), for every bundled robot: the
# run-time kernel, the --bake kernel, the prepared kernel (prepare() once,
# then the prepared idm), the Eigen reference of tests/physics,
# the planner path (from_pose + kernel), the encoder path (from_joints +
# kernel, warm-started from the previous control tick), the five-bar's
# hand-written encoder path and the prepared fdm. First Google Benchmark timings of every
# case (median of repetitions), then instructions per call from callgrind,
# which are repeatable on a noisy machine: (Ir(2N calls) - Ir(N calls)) / N,
# so start-up cancels. Ends with one markdown table of both, with the
# reference/case ratios and each kernel's arithmetic op count (its report).
#
# Environment (all optional):
#   BUILD_DIR         build directory (default: build)
#   BENCH_CMAKE_ARGS  extra configure arguments; default -DKEDYN_BUILD_TESTS=OFF
#                     when BUILD_DIR is not the shared `build` (the bench needs
#                     only the kernels), empty otherwise
#   REPETITIONS       Google Benchmark repetitions (default 5)
#   MIN_TIME          Google Benchmark min time per repetition, seconds (default 0.5)
#   CALLS             N of the callgrind difference (default 2000)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
if [ "$BUILD_DIR" = build ]; then default_args=""; else default_args="-DKEDYN_BUILD_TESTS=OFF"; fi
BENCH_CMAKE_ARGS=${BENCH_CMAKE_ARGS-$default_args}
REPETITIONS=${REPETITIONS:-5}
MIN_TIME=${MIN_TIME:-0.5}
n=${CALLS:-2000}

scripts/deps.sh
# shellcheck disable=SC2086  # BENCH_CMAKE_ARGS: word splitting wanted
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release $BENCH_CMAKE_ARGS >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)" --target bench_kernels
bench=$BUILD_DIR/bench/bench_kernels
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. Timings; the JSON copy is what the table reads.
"$bench" --benchmark_min_time="$MIN_TIME" --benchmark_repetitions="$REPETITIONS" \
  --benchmark_report_aggregates_only=true --benchmark_color=false \
  --benchmark_out="$work/bench.json" --benchmark_out_format=json

# Median CPU time per case, in ns: "CASE NS" lines.
if command -v jq >/dev/null 2>&1; then
  jq -r '.benchmarks[] | select(.aggregate_name == "median") | "\(.run_name) \(.cpu_time) \(.time_unit)"' \
    "$work/bench.json"
else
  # Google Benchmark writes one "key": value per line.
  awk -F': ' '
    /"run_name":/       { name = $2; gsub(/[",]/, "", name) }
    /"aggregate_name":/ { agg = $2; gsub(/[",]/, "", agg) }
    /"cpu_time":/       { t = $2; gsub(/,/, "", t) }
    /"time_unit":/      { u = $2; gsub(/[",]/, "", u); if (agg == "median") print name, t, u; agg = "" }
  ' "$work/bench.json"
fi | awk '{ f = ($3 == "us") ? 1e3 : ($3 == "ms") ? 1e6 : ($3 == "s") ? 1e9 : 1; printf "%s %.1f\n", $1, $2 * f }' \
  >"$work/ns.txt"

# 2. Instructions per call.
ir() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bench" --calls "$1" "$2" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
echo
printf '%-28s %s\n' "case" "instructions/call"
: >"$work/ir.txt"
for c in $("$bench" --benchmark_list_tests=true); do
  a=$(ir "$c" "$n")
  b=$(ir "$c" $((2 * n)))
  ipc=$(awk -v a="$a" -v b="$b" -v n="$n" 'BEGIN { printf "%.1f", (b - a) / n }')
  printf '%-28s %s\n' "$c" "$ipc"
  echo "$c $ipc" >>"$work/ir.txt"
done

# 3. Arithmetic op count of a kernel (add + mul + div + sqrt), from the report
#    generated next to the kernel that was measured.
ops_of() {  # KERNEL_NAME (five_bar, five_bar_baked, ...)
  local f=$BUILD_DIR/generated/$1/$1.report.json
  [ -f "$f" ] || f=generated/$1/$1.report.json
  [ -f "$f" ] || { echo "-"; return; }
  local a
  a=$(sed -n 's/.*"arithmetic": *\([0-9][0-9]*\).*/\1/p' "$f" | head -n1)
  [ -n "$a" ] || a=$(dict_ops_of "$1" total)
  echo "${a:--}"
}
# The prepared idm's arithmetic operations (the report's ops_prepared).
prepared_ops_of() {  # KERNEL_NAME
  local f=$BUILD_DIR/generated/$1/$1.report.json
  [ -f "$f" ] || f=generated/$1/$1.report.json
  [ -f "$f" ] || { echo "-"; return; }
  local a
  a=$(awk '/"ops_prepared"/ { f = 1 } f && /"arithmetic":/ { sub(/.*"arithmetic": */, ""); sub(/[^0-9].*/, ""); print; exit }' "$f")
  echo "${a:--}"
}
# The add + mul + div + sqrt of the report's first one-line count under KEY:
# ops_from_pose (the planner path), one of the "functions" (fdm_prepared),
# or ops' total (a report without "arithmetic").
dict_ops_of() {  # KERNEL_NAME KEY
  local f=$BUILD_DIR/generated/$1/$1.report.json
  [ -f "$f" ] || f=generated/$1/$1.report.json
  [ -f "$f" ] || { echo 0; return; }
  sed -n "s/.*\"$2\": *{\(.*\)}.*/\1/p" "$f" | head -n1 |
    awk -F', *' '{ s = 0; for (i = 1; i <= NF; ++i) { split($i, kv, /": */); k = kv[1]; gsub(/[" ]/, "", k);
                   if (k == "add" || k == "mul" || k == "div" || k == "sqrt") s += kv[2] } print s }'
}
: >"$work/ops.txt"
for c in $("$bench" --benchmark_list_tests=true); do
  robot=${c%%/*}
  case ${c#*/} in
    kernel) echo "$c $(ops_of "$robot")" ;;
    baked) echo "$c $(ops_of "${robot}_baked")" ;;
    prepared) echo "$c $(prepared_ops_of "$robot")" ;;
    encoders_hand) echo "$c $(ops_of "$robot")+FK" ;;
    # from_joints' count depends on Newton's iterations (the bench prints them)
    encoders) echo "$c $(ops_of "$robot")+FJ" ;;
    planner) echo "$c $(( $(dict_ops_of "$robot" ops_from_pose) + $(ops_of "$robot") ))" ;;
    fdm_prepared) echo "$c $(dict_ops_of "$robot" fdm_prepared)" ;;
    *) echo "$c -" ;;
  esac >>"$work/ops.txt"
done

# 4. The table.
echo
echo "Date: $(date -u '+%Y-%m-%d %H:%M UTC'); nproc: $(nproc);" \
  "CPU: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n1);" \
  "commit: $(git rev-parse --short HEAD 2>/dev/null || echo '?')$(git diff --quiet HEAD -- 2>/dev/null || echo ' + uncommitted changes')"
echo "ns/call: median CPU time of $REPETITIONS repetitions (min time ${MIN_TIME} s each);" \
  "instructions/call: callgrind, (Ir($((2 * n)) calls) - Ir($n calls)) / $n, call and loop overhead included;" \
  "ops: arithmetic operations (add + mul + div + sqrt) of the kernel's report."
echo
awk '
  FILENAME == ARGV[1] { ns[$1] = $2; next }
  FILENAME == ARGV[2] { ir[$1] = $2; next }
  FILENAME == ARGV[3] { ops[$1] = $2; order[++k] = $1; next }
  function ratio(a, b) { return (a > 0 && b > 0) ? sprintf("%.2fx", a / b) : "-" }
  END {
    print "| robot | case | ops | ns/call | instructions/call | reference/case (ns) | reference/case (instructions) | instructions/op |"
    print "|---|---|---:|---:|---:|---:|---:|---:|"
    for (j = 1; j <= k; ++j) {
      c = order[j]; split(c, rc, "/"); ref = rc[1] "/reference"
      o = ops[c]; ipo = (o ~ /^[0-9]+$/ && o > 0) ? sprintf("%.2f", ir[c] / o) : "-"
      printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", rc[1], rc[2], o,
             (c in ns) ? ns[c] : "-", (c in ir) ? ir[c] : "-",
             ratio(ns[ref], ns[c]), ratio(ir[ref], ir[c]), ipo
    }
  }' "$work/ns.txt" "$work/ir.txt" "$work/ops.txt"
