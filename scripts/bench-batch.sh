#!/usr/bin/env bash
# The batch engine against the scalar engine (issue 20), side by side in one run on one core:
# every run of experiments/sweeps/robustness_mc.suite.json enlarged to 2000 samples per block,
# series off (benchmarks/bench_batch.cpp). Writes results/bench/batch/<target>.json for the
# widest SIMD target this CPU runs and, for comparison, the SSE2 baseline (SGFPT_BATCH_TARGET),
# and results/bench/batch/README.md: runs per second and batch over scalar. Run it on an
# otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target sgfpt_bench_batch
out=results/bench/batch
mkdir -p "$out"
bench=build/release/benchmarks/sgfpt_bench_batch
"$bench" --benchmark_out="$out/best.json" --benchmark_out_format=json "$@"
SGFPT_BATCH_TARGET=sse2 "$bench" --benchmark_filter=BM_Batch --benchmark_out="$out/sse2.json" \
  --benchmark_out_format=json "$@"
/usr/bin/python3 - "$out" <<'PY'
import json, sys, pathlib
out = pathlib.Path(sys.argv[1])
best = json.loads((out / "best.json").read_text())
sse2 = json.loads((out / "sse2.json").read_text())
rate = {}
for run in best["benchmarks"] + [dict(b, name=b["name"].replace("BM_Batch", "BM_Batch_sse2")) for b in sse2["benchmarks"]]:
    kind, block = run["name"].split("/")[:2]
    rate[(kind, block)] = (run["runs_per_s"], run.get("label", ""))
ctx = best["context"]
lines = ["# The batch engine against the scalar engine (issue 20)", "",
         f"`scripts/bench-batch.sh` on {ctx['host_name']}, {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, "
         f"{ctx['date']}: every run of `experiments/sweeps/robustness_mc.suite.json` with 2000 samples per block and "
         "`output.format` none, in process on one core (benchmarks/bench_batch.cpp); `nonideal` is the adaptive "
         "block with a sensor-noise seed per run, a disturbance torque and saturated torques.", "",
         "| block | scalar runs/s | batch runs/s (target) | batch / scalar | SSE2 batch runs/s | SSE2 / scalar |",
         "|---|---|---|---|---|---|"]
for block in ("nonadaptive", "adaptive", "nonideal"):
    s = rate[("BM_Scalar", block)][0]
    b, label = rate[("BM_Batch", block)]
    e = rate[("BM_Batch_sse2", block)][0]
    lines.append(f"| {block} | {s:.1f} | {b:.1f} ({label}) | {b / s:.2f}x | {e:.1f} | {e / s:.2f}x |")
(out / "README.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
PY
