#!/usr/bin/env bash
# Builds Release and runs every benchmark; writes Google Benchmark JSON (with the machine's
# context) to results/bench/latest.json. Run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j"$(nproc)" --target sgfpt_bench
mkdir -p results/bench
build/release/benchmarks/sgfpt_bench \
  --benchmark_repetitions="${REPETITIONS:-5}" --benchmark_report_aggregates_only=true \
  --benchmark_out=results/bench/latest.json --benchmark_out_format=json "$@"
