#!/usr/bin/env bash
# First command of the README: install what is missing, build the generator
# and the five-bar's kernel (nothing else: the test command builds the
# suite), and print the five-bar's op-count report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
# kedyn_five_bar generates the kernel into build/generated/five_bar with the
# freshly built generator and compiles it (-Wall -Wextra -Werror).
cmake --build build -j"$(nproc)" --target kedyn_five_bar
cat build/generated/five_bar/five_bar.report.md
echo
echo "kedyn: the generator is build/generator/kedyn; the five-bar's kernel is in build/generated/five_bar/"
