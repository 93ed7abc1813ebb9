#!/usr/bin/env bash
# Builds the release preset and runs every benchmark, writing JSON to bench/results/.
# Usage: bench/run.sh [extra Google Benchmark flags, e.g. --benchmark_filter=MedianDual]
# Run it on an otherwise idle machine: the 1- and 2-thread figures compare wall-clock times.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target bench_mesh bench_structure bench_rigid bench_rom bench_flow \
  bench_wall_distance bench_graph
mkdir -p bench/results
for b in mesh structure rigid rom flow wall_distance graph; do
  ./build/release/bench/bench_$b --benchmark_out=bench/results/$b.json \
    --benchmark_out_format=json --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true "$@"
done
