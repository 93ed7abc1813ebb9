#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: installs what is missing, checks the
# formatting, builds with warnings as errors (preset ci), runs every test, then builds and runs the
# suite again under AddressSanitizer + UndefinedBehaviorSanitizer (preset asan).
# Set MTSFLOW_SKIP_ASAN=1 to skip the sanitizer pass locally.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash scripts/install-deps.sh
bash scripts/check-format.sh

cmake --preset ci
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs"

if [ "${MTSFLOW_SKIP_ASAN:-0}" != "1" ]; then
  cmake --preset asan -DMTSFLOW_WERROR=ON -DMTSFLOW_BUILD_BENCH=OFF
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs"
fi
