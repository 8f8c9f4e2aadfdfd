#!/bin/bash
# Remakes the figures of docs/validation/reproduction.md into docs/validation/reproduction/ (tables beside them).
#   scripts/reproduce.sh [--quick] [--only N] [--out DIR] [--oracle PATH/lpz_replica]   N = 1..5
# (--oracle: also run the replica of the original, ../shared/oracle, where the report compares)
# (DIR default docs/validation/reproduction, with --quick docs/validation/reproduction/quick; the binary is
# build/sweeps/snakesweep or $SNAKESWEEP_BIN)
# --quick: shorter runs and coarser ramps (a few minutes on 2 cores); the figures then show the
# same kinds of behaviour, not the report's numbers. Needs the build (README: the main job).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${SNAKESWEEP_BIN:-build/sweeps/snakesweep}
PY=/usr/bin/python3
OUT=""
QUICK=0
ONLY=0
ORACLE=""
while [ $# -gt 0 ]; do
    case "$1" in
        --quick) QUICK=1 ;;
        --only) ONLY="${2:-}"; shift ;;
        --out) OUT="${2:-}"; shift ;;
        --oracle) ORACLE="${2:-}"; shift ;;
        *) echo "reproduce.sh: unknown option $1 (--quick, --only N, --out DIR)" >&2; exit 2 ;;
    esac
    shift
done
[ -x "$BIN" ] || { echo "reproduce.sh: $BIN missing: build first (README)" >&2; exit 2; }
case "$ONLY" in [0-5]) ;; *) echo "reproduce.sh: --only takes 1..5, not '$ONLY'" >&2; exit 2 ;; esac
[ -n "$OUT" ] || { OUT=docs/validation/reproduction; [ "$QUICK" = 1 ] && OUT=docs/validation/reproduction/quick; }
mkdir -p "$OUT"
want() { [ "$ONLY" = 0 ] || [ "$ONLY" = "$1" ]; }
say() { echo "reproduce.sh: $*" >&2; }
if [ "$QUICK" = 1 ]; then D=60; T=40; RAMP="--warmup 60 --settle 20 --window 10 --step 0.02"; else D=300; T=200; RAMP="--step 0.01"; fi

if want 1; then
    say "1. velocity profile on slopes (continuation there and back; a = 1, k = 2, 1.2, 0.2)"
    $BIN continuation --cars 5 --a 1 --parameter slope --from 0 --to 0.1 $RAMP --vary k=2,1.2,0.2 \
        -o "$OUT/profile_slope.tsv" > /dev/null
    $PY scripts/plot_continuation.py "$OUT/profile_slope.tsv" -o "$OUT/profile_slope.png" > /dev/null
    # from rest at fixed grades (what the replica, which has no ramp, can be compared on)
    TF=$([ "$QUICK" = 1 ] && echo 60 || echo 120); T0=$((TF - 20))
    {
        echo "# scripts/reproduce.sh: 5 cars, a = 1, from rest at each grade, mean velocity up the slope over t = $T0-$TF s"
        printf 'k\tgrade\tsnakesweep_v_up\treplica_v_up\n'
        for k in 2 1.2; do for g in 0 0.02 0.04 0.06; do
            v=$($BIN simulate --cars 5 --a 1 --k $k --slope $g --duration $TF --transient $T0 --json -o "$OUT/rest_slope.h5" --force |
                $PY -c 'import json,sys; print(json.load(sys.stdin)["v_slope"])')
            r=nan
            if [ -n "$ORACLE" ]; then
                r=$("$ORACLE" k=$k a=1 cars=5 slope=$g T=$TF t0=$T0 | sed -n 's/.*v_up=\([-0-9.e]*\).*/\1/p')
            fi
            printf '%s\t%s\t%s\t%s\n' $k $g "$v" "$r"
        done; done
    } > "$OUT/slope_from_rest.tsv"
fi

if want 2; then
    say "2. the paper's three modes: omega(t) of the first and the last car, labelled"
    for ak in "1 1" "1 5"; do
        set -- $ak
        f="$OUT/mode_a$1_k$2.h5"
        $BIN simulate --cars 5 --a "$1" --k "$2" --duration $D --transient $T --force -q -o "$f"
        $BIN classify "$f" > /dev/null
        $PY scripts/plot_run.py "$f" -o "$OUT/mode_a$1_k$2.png" > /dev/null
    done
    # (0.5, 0.5) does not start from rest: it is reached by lowering a from 1 at k = 0.5; its
    # omega(t) is the recorded end of that continuation (the last value kept, recorded)
    $BIN continuation --cars 5 --parameter a --from 1 --to 0.5 --step 0.1 --vary k=0.5 \
        $([ "$QUICK" = 1 ] && echo "--warmup 60 --settle 20 --window 10") --force -o "$OUT/mode_a0.5_k0.5_continuation.tsv" > /dev/null
    $BIN continuation --cars 5 --parameter a --from 1 --to 0.5 --step 0.1 --one-way --vary k=0.5 \
        $([ "$QUICK" = 1 ] && echo "--warmup 60 --settle 20 --window 10") --record $((D - T)) \
        --record-h5 "$OUT/mode_a0.5_k0.5.h5" --force > /dev/null
    $BIN classify "$OUT/mode_a0.5_k0.5.h5" > /dev/null
    $PY scripts/plot_run.py "$OUT/mode_a0.5_k0.5.h5" -o "$OUT/mode_a0.5_k0.5.png" > /dev/null
    $BIN simulate --cars 5 --a 0.5 --k 0.5 --duration $D --transient $T --force -q -o "$OUT/mode_a0.5_k0.5_from_rest.h5"
    $BIN classify "$OUT/mode_a0.5_k0.5_from_rest.h5" > /dev/null
fi

if want 3; then
    say "3. (k, a) phase diagram of 5 cars on flat ground, k_c(start) and k_c(cycle) marked"
    if [ "$QUICK" = 1 ]; then
        cfg=$(mktemp --suffix .toml)
        printf '[fixed]\ncars = 5\nduration = 40\ntransient = 25\n[vary]\na = {from = 0.5, to = 2.0, num = 5}\nk = {from = 0.2, to = 5.0, step = 0.6}\n[adaptive]\nlevels = 1\n' > "$cfg"
    else
        cfg=sweeps/examples/phase_ka_adaptive.toml
    fi
    $BIN run "$cfg" -o "$OUT/phase_ka.h5" --force -q
    $PY scripts/plot_phase_diagram.py "$OUT/phase_ka.h5" --x k --y a --kc docs/validation/kc/kc_a.tsv -o "$OUT/phase_ka.png" > /dev/null
fi

if want 4; then
    say "4. ground traces: bouncing between walls, pushing boxes, intersecting slopes"
    # the original's wall scene (fkubandt/wheeled_snake_robots, replica env = 1) in the train's frame
    $BIN simulate --cars 5 --k 2 --a 1 --duration 40 --transient 20 --force -q -o "$OUT/trace_walls.h5" \
        --wall 4.446,0,10,1.5707963267948966,0.3,1.5 --wall -4.854,0,8,1.5707963267948966,0.3,1
    $PY scripts/plot_trace.py "$OUT/trace_walls.h5" -o "$OUT/trace_walls.png" > /dev/null
    # its boxes scene (replica env = 2): boxes 0.2 x 0.4 x 0.2 m, 0.3 kg, 6 m ahead, one 3 m to the left
    $BIN simulate --cars 5 --k 2 --a 1 --duration $([ "$QUICK" = 1 ] && echo 60 || echo 120) --transient 20 --force -q \
        -o "$OUT/trace_boxes.h5" --box 6,0,2.6179938779914944 --box 6,3,2.6179938779914944
    $PY scripts/plot_trace.py "$OUT/trace_boxes.h5" -o "$OUT/trace_boxes.png" > /dev/null
    # intersecting slopes (the paper's Fig. 1, right): a 2 % slope between two 15 % flanks
    $BIN run sweeps/examples/intersecting_slopes.toml -o "$OUT/trace_slopes.h5" --force -q
    $PY scripts/plot_trace.py "$OUT/trace_slopes.h5" --at 0,30,60,90,120 -o "$OUT/trace_slopes.png" > /dev/null
fi

if want 5; then
    say "5. a heterogeneous train: cars 2-4 with k = 0.2, below k_c = 0.34, and the all-0.2 train"
    $BIN simulate --cars 5 --car-k 2,0.2,0.2,0.2,2 --duration $D --transient $T --force -q -o "$OUT/hetero.h5"
    $BIN simulate --cars 5 --car-k 0.2,0.2,0.2,0.2,0.2 --duration $D --transient $T --force -q -o "$OUT/hetero_all_sub.h5"
    $PY scripts/plot_run.py "$OUT/hetero.h5" -o "$OUT/hetero.png" > /dev/null
fi
say "done: $OUT"
