#!/usr/bin/env bash
# DEM step time of the full packed bed on 1 and 2 ranks, with the paper's linear contacts
# (hooke/stiffness) and with Hertz-Mindlin, and the cost of one HDF5 snapshot, in one run, side
# by side. Needs the packed bed (ligfoam pack-bed) and a built tree. Both laws step at case 1's
# 4e-6 s, so the ratio is the cost of the law per step (Hertz at its own step rule would differ).
# Seen on this machine (2 cores, the full bed, 300 steps): hooke/stiffness 15.3 ms per step on 1 rank and
# 8.2 on 2; hertz 18.6 and 9.0, i.e. 1.21 and 1.10 times hooke.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LIGFOAM_BUILD_DIR:-$root/build}
restart=${1:-$root/run/packedBed/packedBed.restart}
steps=${STEPS:-500}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
declare -A ms
for model in hooke/stiffness hertz; do
  for np in 1 2; do
    line=$(mpirun -np "$np" "$build/bench/dem/ligfoam-bench-dem" --restart "$restart" --contact-model "$model" \
           --work "$root/run/bench-dem" --steps "$steps" | tail -n1)
    echo "$model: $line"
    ms[$model,$np]=$(echo "$line" | awk '{for(i=1;i<NF;i++) if($i=="step_ms") print $(i+1)}')
  done
done
for model in hooke/stiffness hertz; do
  awk -v m="$model" -v a="${ms[$model,1]}" -v b="${ms[$model,2]}" \
    'BEGIN { printf "%-16s speed-up 2 ranks / 1 rank: %.2f  (parallel efficiency %.2f)\n", m, a/b, a/b/2 }'
done
for np in 1 2; do
  awk -v n="$np" -v a="${ms[hertz,$np]}" -v b="${ms[hooke/stiffness,$np]}" \
    'BEGIN { printf "%d rank(s): hertz / hooke per step %.2f\n", n, a/b }'
done
