#!/usr/bin/env bash
# Builds the release preset and runs every benchmark, writing JSON to bench/results/.
# Usage: bench/run.sh [extra Google Benchmark flags, e.g. --benchmark_filter=MedianDual]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target bench_mesh
mkdir -p bench/results
./build/release/bench/bench_mesh --benchmark_out=bench/results/mesh.json \
  --benchmark_out_format=json --benchmark_repetitions=3 --benchmark_report_aggregates_only=true "$@"
