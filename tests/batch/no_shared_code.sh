#!/bin/sh
# no_shared_code.sh NM BASELINE OBJECT...: the objects of one file compiled for each SIMD target
# (BASELINE: the SSE2 one, compiled with the project's flags; tests/batch/CMakeLists.txt). Fails
# when an OBJECT defines a weak function (nm's W: an inline function or template instantiation, of
# which the linker keeps one copy for every caller) whose name is not over its own xsimd
# architecture, unless it is one of xsimd's own helpers (xsimd::detail::) that BASELINE defines
# too: BASELINE comes first in every link (the first target of SGFPT_BATCH_TARGETS), so its copy
# is the one kept. Weak data (V, u: tables, the personality's reference) is no code.
nm=$1
baseline=$2
shift 2
shared() {
  "$nm" -C --defined-only "$1" | awk '$2 == "W"' | cut -d' ' -f3- |
    grep -v -E 'xsimd::(sse2|avx2|fma3<xsimd::avx2>|avx512f)\b'
}
base=$(shared "$baseline")
status=0
for object in "$@"; do
  bad=$(shared "$object" | while IFS= read -r symbol; do
          case "$symbol" in
            xsimd::detail::*) printf '%s\n' "$base" | grep -q -x -F "$symbol" && continue ;;
          esac
          printf '%s\n' "$symbol"
        done)
  if [ -n "$bad" ]; then
    echo "$object defines code a baseline caller could be linked to:" >&2
    printf '%s\n' "$bad" | head -20 >&2
    status=1
  fi
done
[ $status -eq 0 ] && echo "$# objects: every weak function is over its own architecture or the baseline's"
exit $status
