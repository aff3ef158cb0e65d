#!/usr/bin/env bash
# The main job: set up, build Release, run the paper's six experiments, draw every figure and
# print the table of tracking errors (non-adaptive versus adaptive, per model).
#
#   scripts/paper.sh            # from anywhere; results go to results/paper/ in the repository
#
# Output (results/paper/): fig01_fixed_points.png ... fig14_*.png named after the paper's figure
# numbers, each with its gnuplot script (.gp), data/<run>.csv (every 10th control cycle, what the
# figures read), summary.md (the table), and the paper suite in runs/ (not committed: its wall
# times differ from machine to machine). results/paper carries sgfpt's "paper" marker, so a
# rerun replaces what it wrote and nothing else.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out=results/paper

# 1. Debian packages: install what is missing when root, else say what to install.
scripts/install-deps.sh

# 2. Build (Release).
echo "== building (Release)"
cmake --preset release
cmake --build --preset release -j"$(nproc)" --target sgfpt
sgfpt="$root/build/release/sgfpt"

# 3. The six paper runs: the paper suite when it exists, else one run each.
mkdir -p "$out"
if [[ -f experiments/paper.suite.json ]]; then
  echo "== running the paper suite"
  "$sgfpt" suite experiments/paper.suite.json --out "$out/runs" --force
else
  echo "== running the six paper experiments"
  for name in affine_nonadaptive affine_adaptive soft_nonadaptive soft_adaptive \
              fully_soft_nonadaptive fully_soft_adaptive; do
    "$sgfpt" run "experiments/paper/$name.json" --out "$out/$name" --force --quiet
  done
fi

# 4. Figures fig01..fig14, data/ and summary.md; the table is printed.
echo "== drawing the figures"
"$sgfpt" plot --paper "$out"
if [[ -f "$out/runs/summary.csv" && -f "$out/runs/suite.json" ]]; then
  "$sgfpt" plot "$out/runs" --quiet  # the suite's own bar chart
fi
echo "== done: $out/summary.md and $out/fig*.png"
