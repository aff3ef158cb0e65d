#!/usr/bin/env bash
# Builds sgfpt in Release and runs the whole test suite (the README's second command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
# MPI on, so that the 2-rank suite test runs too (mpirun as root needs these in CI).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake --preset release -DSGFPT_MPI=ON
cmake --build --preset release -j"$jobs"
ctest --preset release -j"$jobs"
