#!/usr/bin/env bash
# Issue 19's process-level benchmarks: start-up and the whole-process paper run, each group in
# ONE hyperfine invocation so that its commands are measured side by side under the same load.
#
#   scripts/bench-process.sh [BUILD_DIR]       (default build/release; builds nothing)
#
# BUILD_DIR holds sgfpt (and sgfpt-mpi, if built) at its top and the floors of
# benchmarks/process/ in BUILD_DIR/benchmarks/process/. Writes hyperfine's JSON and Markdown of
# each group into results/bench/process/ and prints mean ± σ with the ratios to the floor.
# RUNS (default 50) and RUNS_LONG (default 10, the 100 s groups) set the measured runs.
set -euo pipefail

die() { echo "bench-process.sh: $*" >&2; exit 1; }

build=${1:-build/release}
[[ $# -le 1 ]] || die "usage: scripts/bench-process.sh [BUILD_DIR]"
[[ -d $build ]] || die "no build directory '$build' (build first: cmake --preset release && cmake --build --preset release)"
build=$(cd "$build" && pwd)  # before the cd below: BUILD_DIR is relative to the caller
cd "$(dirname "$0")/.."

command -v hyperfine >/dev/null || die "hyperfine is not installed (Debian: apt-get install hyperfine)"
[[ -x /usr/bin/python3 ]] || die "/usr/bin/python3 is missing (it writes the 100 s descriptor and the summary)"
sgfpt=$build/sgfpt
floors=$build/benchmarks/process
for exe in "$sgfpt" "$floors/bench_empty_main" "$floors/bench_cxx_main" "$floors/bench_paper_loop"; do
  [[ -x $exe ]] || die "$exe is missing or not executable (build the targets sgfpt, bench_empty_main, bench_cxx_main and bench_paper_loop)"
done
paper=experiments/paper/fully_soft_adaptive.json
[[ -f $paper ]] || die "$paper is missing"

runs=${RUNS:-50}
runs_long=${RUNS_LONG:-10}
out=results/bench/process
mkdir -p "$out"
tmp=$(mktemp -d)
# Only the temporary directory and this run's half-written exports are removed.
trap 'rm -rf -- "$tmp"; rm -f -- "$out"/.*.partial' EXIT

# hyperfine -N splits a command into words as a POSIX shell would: quote every path.
q() { printf '%q' "$1"; }

# The 100 s paper run without series: the paper's descriptor with only the duration and the
# output changed. 1e6 Euler steps are far below the default work limit (1e10), so no
# --no-work-limit.
long=$tmp/fully_soft_adaptive_100s.json
write_long() {  # $1: the "output" object as JSON
  /usr/bin/python3 - "$paper" "$long" "$1" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["name"] = "fully_soft_adaptive_100s"
d["duration"] = 100.0
d["output"] = json.loads(sys.argv[3])
json.dump(d, open(sys.argv[2], "w"), indent=2)
EOF
}
write_long '{"format": "none"}'
long_label="sgfpt run 100 s, no series"
if ! "$sgfpt" run "$long" --out "$tmp/probe" --force -q 2>"$tmp/probe.err"; then
  if grep -q '/output/format' "$tmp/probe.err"; then
    # This sgfpt predates "output.format": "none"; one row (cycle 0) is the nearest to none.
    echo "bench-process.sh: this sgfpt refuses \"output\": {\"format\": \"none\"}; measuring \"every\": 100000 (series.csv holds one row) instead" >&2
    write_long '{"every": 100000}'
    long_label="sgfpt run 100 s, every 100000 (1 row)"
    "$sgfpt" run "$long" --out "$tmp/probe" --force -q || die "sgfpt run $long failed"
  else
    cat "$tmp/probe.err" >&2
    die "sgfpt run of the 100 s descriptor failed"
  fi
fi

# One group: $1 the file stem, then hyperfine's options and commands. The exports are written
# beside the old files and renamed over them only when hyperfine succeeded.
group() {
  local stem=$1
  shift
  echo
  echo "== $stem (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
  hyperfine -N --time-unit millisecond "$@" \
    --export-json "$out/.$stem.json.partial" --export-markdown "$out/.$stem.md.partial"
  mv -f -- "$out/.$stem.json.partial" "$out/$stem.json"
  mv -f -- "$out/.$stem.md.partial" "$out/$stem.md"
}

startup=(-n "empty main" "$(q "$floors/bench_empty_main")"
         -n "cxx main (std::cout)" "$(q "$floors/bench_cxx_main")"
         -n "sgfpt --version" "$(q "$sgfpt") --version")
if [[ -x $build/sgfpt-mpi ]]; then
  startup+=(-n "sgfpt-mpi --version" "$(q "$build/sgfpt-mpi") --version")
fi
group startup -w 5 -r "$runs" "${startup[@]}"

group paper_10s -w 5 -r "$runs" \
  -n "hand-written loop 10 s" "$(q "$floors/bench_paper_loop") 10 adaptive" \
  -n "sgfpt run 10 s, full series" "$(q "$sgfpt") run $(q "$paper") --out $(q "$tmp/run10") --force -q"

group paper_100s -w 2 -r "$runs_long" \
  -n "hand-written loop 100 s" "$(q "$floors/bench_paper_loop") 100 adaptive" \
  -n "$long_label" "$(q "$sgfpt") run $(q "$long") --out $(q "$tmp/run100") --force -q"

# mean ± σ and each command's ratio to its group's first (the floor), with issue 19's targets.
echo
/usr/bin/python3 - "$out" <<'EOF'
import json, sys
targets = {"startup": ("sgfpt --version", 1.5), "paper_10s": ("sgfpt run 10 s", 2.5),
           "paper_100s": ("sgfpt run 100 s", 1.1)}
print(f"{'group':<11} {'command':<40} {'mean ± σ (ms)':>18} {'ratio':>7}  target")
for stem, (prefix, target) in targets.items():
    results = json.load(open(f"{sys.argv[1]}/{stem}.json"))["results"]
    floor = results[0]["mean"]
    for r in results:
        ratio = r["mean"] / floor
        note = ""
        if r["command"].startswith(prefix):
            note = f"≤ {target}×: {'met' if ratio <= target else f'missed by {ratio / target:.2f}×'}"
        print(f"{stem:<11} {r['command']:<40} {r['mean'] * 1e3:9.2f} ± {r['stddev'] * 1e3:6.2f} {ratio:6.2f}×  {note}")
EOF
echo
echo "hyperfine's JSON and Markdown: $out/{startup,paper_10s,paper_100s}.{json,md}"
