#!/usr/bin/env bash
# Rebuilds results/baselines/ (Slotine & Li's example 9.2) and results/compare/ (every law on the
# paper's pendulum and on the two-link arm, docs: results/compare/README.md):
#   1. the textbook case experiments/baselines/two_link_arm_slotine_li.json and its figures;
#   2. the tuning suites experiments/compare/*.tuning.suite.json (written by compare_study.py),
#      run, and each law's gains chosen by one rule (compare_study.py select), which writes the
#      evaluation suites experiments/compare/{pendulum,arm}.suite.json and tuned.md;
#   3. the evaluation suites, `sgfpt compare` against fpt_sgfpt_tuner, the overlay of the
#      nominal runs, and the tables (compare_study.py tables).
# Runs go to a temporary directory; only machine-independent files are kept (no wall times),
# each written beside its final name and renamed into place.
#
#   scripts/compare.sh [sgfpt]     # default build/release/sgfpt (built by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
sgfpt=${1:-build/release/sgfpt}
py=/usr/bin/python3  # Debian's, standard library only
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT  # the runs, nothing else

keep() {  # keep SRC DEST: copy beside, rename into place
  mkdir -p "$(dirname "$2")"
  cp "$1" "$2.tmp"
  mv -f "$2.tmp" "$2"
}

# 1. The textbook case.
"$sgfpt" run experiments/baselines/two_link_arm_slotine_li.json --out "$tmp/textbook" >/dev/null || true
"$sgfpt" plot "$tmp/textbook" --quiet
"$sgfpt" report "$tmp/textbook" --quiet
keep "$tmp/textbook/report.html" results/baselines/two_link_arm_slotine_li/report.html
$py -c 'import json, sys; s = json.load(open(sys.argv[1])); s.pop("wall_time_s"); print(json.dumps(s, indent=2, sort_keys=True))' \
  "$tmp/textbook/summary.json" > "$tmp/textbook_summary.json"  # without the wall time, with the provenance
keep "$tmp/textbook_summary.json" results/baselines/two_link_arm_slotine_li/summary.json
for f in tracking.png tracking_error.png sliding.png parameters.png; do
  keep "$tmp/textbook/$f" "results/baselines/two_link_arm_slotine_li/$f"
done
$py - "$tmp/textbook/series.csv" > "$tmp/textbook.md" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| window [s] | max abs e1 [rad] | max abs e2 [rad] |")
print("|---|---|---|")
for lo, hi in [(0, 0.5), (0.5, 1), (1, 2), (2, 3)]:
    w = [r for r in rows if lo <= float(r["t"]) < hi]
    e = [max(abs(float(r[f"q{j}_nom"]) - float(r[f"q{j}"])) for r in w) for j in (1, 2)]
    print(f"| [{lo}, {hi}) | {e[0]:.3g} | {e[1]:.3g} |")
last = rows[-1]
print()
print("theta_hat(3 s) = (" + ", ".join(f"{float(last[f'theta{i}']):.3g}" for i in range(1, 5)) + ")")
PY
keep "$tmp/textbook.md" results/baselines/two_link_arm_slotine_li/errors.md

# 2. Tuning.
$py scripts/compare_study.py tuning
for p in pendulum arm; do
  "$sgfpt" suite "experiments/compare/$p.tuning.suite.json" --out "$tmp/${p}_tuning" --quiet || true
done
$py scripts/compare_study.py select "$tmp/pendulum_tuning" "$tmp/arm_tuning"

# 3. Evaluation.
for p in pendulum arm; do
  "$sgfpt" suite "experiments/compare/$p.suite.json" --out "$tmp/$p" --quiet || true
  "$sgfpt" compare "$tmp/$p" --baseline fpt_sgfpt_tuner >/dev/null
  "$sgfpt" report "$tmp/$p" --quiet
  for f in stats.csv stats.provenance.json compare.csv compare.provenance.json compare.png \
           distributions.png report.html; do
    [ -f "$tmp/$p/$f" ] && keep "$tmp/$p/$f" "results/compare/$p/$f"
  done
  "$sgfpt" plot "$tmp/$p/nominal_fpt_none" "$tmp/$p/nominal_fpt_sgfpt_tuner" \
    "$tmp/$p/nominal_slotine_li" "$tmp/$p/nominal_sliding_mode" --overlay --out "$tmp/${p}_overlay" --quiet
  for f in overlay_error.png overlay_torque.png; do
    keep "$tmp/${p}_overlay/$f" "results/compare/$p/nominal_$f"
  done
done
$py scripts/compare_study.py tables results/compare
echo "compare.sh: results/baselines/ and results/compare/ rebuilt" >&2
