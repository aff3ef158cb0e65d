#!/usr/bin/env bash
# Rebuilds experiments/robustness/ and results/robustness/ (docs: results/robustness/README.md):
# every law of the comparison at its tuned gains (experiments/compare/*.suite.json) on the
# paper's pendulum and on the two-link arm, against the non-ideal loops of docs/model.md §17:
#   1. sensor noise (20 seeds per level) and 2. sensor delay: the suites
#      experiments/robustness/<plant>.{noise,delay}.suite.json (robustness_loops.py suites);
#   3. actuator saturation at fractions of each law's ideal max |Q|, read from the delay suite's
#      d = 0 runs: experiments/robustness/<plant>.saturation.suite.json (robustness_loops.py saturation);
#   then the tables, figure data and README (robustness_loops.py report) and the gnuplot figures.
# Runs go to a temporary directory; only machine-independent files are kept (stats.csv, the
# summaries without wall times, tables, figures), each written beside its final name and renamed
# into place.
#
#   scripts/robustness_loops.sh [sgfpt]     # default build/release/sgfpt
set -euo pipefail
cd "$(dirname "$0")/.."
sgfpt=${1:-build/release/sgfpt}
py=/usr/bin/python3  # Debian's, standard library only
out=results/robustness
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT  # the runs and the report before it is kept, nothing else

keep() {  # keep SRC DEST: copy beside, rename into place
  mkdir -p "$(dirname "$2")"
  cp "$1" "$2.tmp"
  mv -f "$2.tmp" "$2"
}

suite() {  # suite PLANT KIND: run experiments/robustness/PLANT.KIND.suite.json into $tmp/PLANT/KIND
  local f="experiments/robustness/$1.$2.suite.json"
  "$sgfpt" validate "$f" 2>&1 >/dev/null | sed -n 1p >&2  # the run count
  local rc=0
  "$sgfpt" suite "$f" --out "$tmp/$1/$2" --quiet || rc=$?
  [ "$rc" = 0 ] || [ "$rc" = 3 ] || { echo "robustness_loops.sh: $f failed ($rc)" >&2; exit 1; }  # 3: some runs diverged, data
}

$py scripts/robustness_loops.py suites
for p in pendulum arm; do suite "$p" delay; done
$py scripts/robustness_loops.py saturation pendulum="$tmp/pendulum/delay" arm="$tmp/arm/delay"
for p in pendulum arm; do
  suite "$p" saturation
  suite "$p" noise
done

$py scripts/robustness_loops.py report "$tmp/report" pendulum="$tmp/pendulum" arm="$tmp/arm"
for p in pendulum arm; do
  keep "$tmp/$p/noise/stats.csv" "$tmp/report/$p/noise_stats.csv"
  (cd "$tmp/report/$p" && for g in *.gp; do gnuplot "$g"; done)
  for f in "$tmp/report/$p"/*.{csv,dat,gp,png}; do keep "$f" "$out/$p/$(basename "$f")"; done
done
# Each suite's provenance. No report.html: with a figure set per block (110 figures for a noise
# suite) they weigh 1–6 MB each; README.md and tables.md are these suites' report.
for p in pendulum arm; do
  for k in delay saturation noise; do
    keep "$tmp/$p/$k/stats.provenance.json" "$out/$p/${k}_stats.provenance.json"
  done
done
for f in README.md tables.md; do keep "$tmp/report/$f" "$out/$f"; done
echo "robustness_loops.sh: experiments/robustness/ and $out/ rebuilt" >&2
