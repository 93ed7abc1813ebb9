#!/usr/bin/env bash
# The main job on the default case from a fresh Debian 12 machine: installs what is missing,
# builds the release preset and runs the default case. Results: cases/agard445-store/output/
# (open solution.pvd in ParaView). Pass another case file as the first argument to run that one.
set -euo pipefail
cd "$(dirname "$0")/.."
case_file=${1:-cases/agard445-store/case.toml}

bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target mtsflow
./build/release/app/mtsflow run "$case_file"
