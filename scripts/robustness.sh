#!/usr/bin/env bash
# Rebuilds results/robustness_mc/: runs experiments/sweeps/robustness_mc.suite.json (400 runs,
# m and L +-20 %, paired non-adaptive / adaptive samples) into a temporary suite directory, then
# `sgfpt compare` of adaptive against non-adaptive, and keeps the files that do not depend on the
# machine: stats.csv, compare.csv, the paired figure (compare.png, .gp, .dat) and the per-block
# distributions (distributions.png, .gp, .dat), the provenance beside the CSVs and the suite's
# self-contained report.html (`sgfpt report`). Each file is
# written beside its final name and renamed into place. experiments/sweeps/README.md quotes them.
#
#   scripts/robustness.sh [sgfpt]     # default build/release/sgfpt (built by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
sgfpt=${1:-build/release/sgfpt}
out=results/robustness_mc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT  # the suite's runs, nothing else

"$sgfpt" suite experiments/sweeps/robustness_mc.suite.json --out "$tmp/mc" --quiet
"$sgfpt" compare "$tmp/mc" --baseline nonadaptive >/dev/null
"$sgfpt" report "$tmp/mc" --quiet  # self-contained report.html: the suite's figures, tables, provenance
mkdir -p "$out"
for f in stats.csv stats.provenance.json compare.csv compare.provenance.json compare.png compare.gp \
         compare.dat distributions.png distributions.gp distributions.dat report.html; do
  cp "$tmp/mc/$f" "$out/.$f.tmp"
  mv -f "$out/.$f.tmp" "$out/$f"
done
echo "robustness.sh: $out/{stats.csv,compare.csv,compare.png,distributions.png} from $(grep -c . "$tmp/mc/summary.csv") summary rows" >&2
