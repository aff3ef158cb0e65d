#!/usr/bin/env bash
# Builds sgfpt in Release and runs the whole test suite (the README's second command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
cmake --preset release
cmake --build --preset release -j"$jobs"
ctest --preset release -j"$jobs"
