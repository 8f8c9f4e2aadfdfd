#!/usr/bin/env bash
# Runs the replica of the original simulation (../shared/oracle, a measuring instrument that
# is never linked into snakesweep) on every case of the fidelity table and keeps, per case,
# its RESULT line and the statistics of its 100 Hz CSV (scripts/fidelity/cases.py).
#   bash scripts/fidelity/oracle_runs.sh ORACLE_BINARY OUT.tsv [JOBS] [--ensemble]
# The output is committed as tests/data/fidelity_oracle.tsv; fidelity_table.py reads it.
# With --ensemble: the members of the multistable rows instead (cases.py ENSEMBLE), committed
# as tests/data/fidelity_oracle_ensemble.tsv.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
oracle=$(realpath "$1"); out=$(realpath -m "$2"); jobs=${3:-1}
commands=oracle-commands; header=header
if [ "${4:-}" = --ensemble ]; then commands=oracle-ensemble-commands; header=ensemble-header; fi
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$py" "$here/cases.py" $commands > "$work/commands"
run_one() {  # name, then oracle arguments
    local name=$1; shift
    mkdir -p "$work/${name/:/_}"; cd "$work/${name/:/_}"
    "$oracle" "$@" csv=1 print=1000 > stdout.txt
    "$py" "$here/cases.py" oracle-stats "$name" stdout.txt omega_*.csv "$*"
}
export -f run_one; export oracle work py here
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ < "$work/commands" > "$work/rows"
{ "$py" "$here/cases.py" $header; sort "$work/rows"; } > "$out"
echo "wrote $out ($(($(wc -l < "$out") - 1)) cases)"
