#!/usr/bin/env bash
# Fuzzes the descriptor and the suite parsers (issue 8) for SECONDS in total (default 60), half
# each: builds the libFuzzer targets (preset fuzz: clang++-14, ASan + UBSan, in build/fuzz),
# writes the seed corpus (experiments/ and the bad cases of tests/) and runs each target on it,
# on the inputs kept in tests/fuzz_regressions/ and on the corpus it grew before
# (build/fuzz/corpus/). Everything it writes is under build/fuzz. A crash, sanitizer report,
# leak, other exception than DescriptorError or hang fails the script; the input is left in
# build/fuzz/artifacts/. Once it is fixed, keep it: copy it to tests/fuzz_regressions/<target>/
# (tests/test_fuzz_regressions.cpp replays that directory in the normal test suite).
#   scripts/fuzz.sh [SECONDS]        SGFPT_JOBS=N to build on N cores
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
scripts/install-deps.sh
jobs=${SGFPT_JOBS:-$(nproc)}
build=build/fuzz

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$jobs" --target fuzz_descriptor fuzz_suite fuzz_make_seeds
rm -rf "$build/seeds"
"$build/fuzz/fuzz_make_seeds" "$build/seeds"
mkdir -p "$build/corpus/descriptor" "$build/corpus/suite" "$build/artifacts"

per=$(( seconds / 2 > 0 ? seconds / 2 : 1 ))
status=0
for target in descriptor suite; do
  echo "fuzzing the $target parser for $per s" >&2
  # -timeout: a single input taking 10 s is a hang; the new inputs go to corpus/<target>.
  # git keeps no empty directory: pass the regression inputs only where there are some.
  inputs=("corpus/$target" "seeds/$target")
  [ -d "tests/fuzz_regressions/$target" ] && inputs+=("../../tests/fuzz_regressions/$target")
  (cd "$build" && ./fuzz/fuzz_$target -max_total_time="$per" -timeout=10 -rss_limit_mb=2048 \
      -dict=../../fuzz/descriptor.dict -artifact_prefix="artifacts/$target-" -print_final_stats=1 \
      "${inputs[@]}") || status=1
done
if [ $status -ne 0 ]; then
  echo "the fuzzer found a problem: see $build/artifacts/" >&2
fi
exit $status
