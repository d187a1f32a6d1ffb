#!/usr/bin/env bash
# First command of the README: install what is missing, build kedyn, generate
# the five-bar kernel into build/five_bar and print its op-count report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
build/generator/kedyn generate robots/five_bar.yaml -o build/five_bar
cat build/five_bar/five_bar.report.md
