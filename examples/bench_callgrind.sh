#!/usr/bin/env bash
# Load-independent companion of bench_master_loop.py: instructions per FMPy master-loop step (set
# 4 inputs, doStep 1 ms, get 8 outputs), counted by callgrind as the difference between a 1 500-
# and a 500-step run, for the rotor FMU and the C NullFMU, and their ratio. The Python
# interpreter's own count moves by several thousand instructions between runs, so read it as
# ± a few per cent.
#
# usage: examples/bench_callgrind.sh [build/rotorfmu.fmu] [build/cnull/NullFMU.fmu] [--vary]
# (--vary: every input changes every step, see bench_master_loop.py)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
python="${ROTORFMU_PYTHON:-$repo/.venv/bin/python}"
rotor_fmu="${1:-$repo/build/rotorfmu.fmu}" null_fmu="${2:-$repo/build/cnull/NullFMU.fmu}"
extra=("${@:3}")
work="$(mktemp -d)"
per_step() {
    local which="$1" counts=()
    for steps in 500 1500; do
        PYTHONMALLOC=malloc valgrind --tool=callgrind --callgrind-out-file="$work/cg.$which.$steps" \
            "$python" "$repo/examples/bench_master_loop.py" "$rotor_fmu" "$null_fmu" \
            --only "$which" --steps "$steps" "${extra[@]}" >/dev/null 2>&1
        counts+=("$(awk '/^summary:/ {print $2}' "$work/cg.$which.$steps")")
    done
    echo $(( (counts[1] - counts[0]) / 1000 ))  # per step: the difference over 1 000 steps
}
rotor="$(per_step rotor)"
null="$(per_step null)"
echo "rotorfmu:   $rotor instructions per step"
echo "C NullFMU:  $null instructions per step"
awk -v a="$rotor" -v b="$null" 'BEGIN { printf "ratio: %.3f\n", a / b }'
