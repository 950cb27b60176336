#!/usr/bin/env bash
# How many of N random start-goal pairs (uniform, 0.2 rad inside the Franka's joint limits; Python's random with
# a fixed seed) kef plan refuses as in collision: with the shipped Franka ('--robot franka') and with Franka's
# published-mesh URDF and the shipped SRDF. The two counts, and the number of pairs on which they differ.
#   benchmarks/franka_refusals.sh [KEF] [REFERENCE_URDF] [N] [SEED]
set -euo pipefail
cd "$(dirname "$0")/.."
kef=${1:-build/bin/kef}
reference=${2:-../shared/reference/franka/panda.urdf}
pairs=${3:-100}
seed=${4:-2026}
joints=panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,panda_joint7
refused() {  # 1 when kef plan refuses the pair as in collision, else 0
    local said
    said=$("$kef" plan "$@" --time 0.01 --planner RRTstar 2>&1 || true)
    if [[ $said == *"is in collision"* ]]; then echo 1; else echo 0; fi
}
shipped=0 published=0 differ=0
while read -r start goal; do
    a=$(refused --robot franka --start "$start" --goal "$goal")
    b=$(refused --robot "$reference" --joints "$joints" --srdf robots/franka_panda/franka_panda.srdf \
        --start "$start" --goal "$goal")
    shipped=$((shipped + a)) published=$((published + b))
    [[ $a == "$b" ]] || differ=$((differ + 1))
done < <(python3 - "$pairs" "$seed" <<'PY'
import random, sys
random.seed(int(sys.argv[2]))
lo = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
hi = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
q = lambda: ",".join("%.6f" % random.uniform(l + 0.2, h - 0.2) for l, h in zip(lo, hi))
for _ in range(int(sys.argv[1])):
    print(q(), q())
PY
)
echo "pairs $pairs: refused with franka $shipped, with the published-mesh URDF and the shipped SRDF $published, differing $differ"
