#!/usr/bin/env bash
# Runs the example (scripts/examples.sh calls it so): the built command PROGRAM accepts the user's
# sigmoid in a descriptor, documents it in its schema, and runs the descriptor into SCRATCH/run.
#   run.sh PROGRAM SCRATCH
set -euo pipefail
program=$1 scratch=$2
here=$(dirname "$0")
"$program" --version
# Into a file first: grep -q on a pipe would stop reading at the match and break the pipe.
"$program" schema > "$scratch/schema.md"
grep -q '^### `scaled_atan`$' "$scratch/schema.md" || { echo "own_command: schema lacks scaled_atan" >&2; exit 1; }
"$program" run "$here/descriptor.json" --out "$scratch/run" --quiet
status=$(sed -n 's/.*"status": *"\([a-z_]*\)".*/\1/p' "$scratch/run/summary.json")
[ "$status" = ok ] || { echo "own_command: the run ended $status" >&2; exit 1; }
echo "own_command: sgfpt with scaled_atan: schema lists it, 'run' on descriptor.json ended $status"
