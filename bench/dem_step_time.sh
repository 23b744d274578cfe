#!/usr/bin/env bash
# DEM step time of the full packed bed on 1 and 2 ranks, and the cost of one HDF5 snapshot, in
# one run, side by side. Needs the packed bed (scripts/pack-bed.sh) and a built tree.
# Reference seen on an idle machine of this kind: 13.3 ms per step on 1 rank, 6.5 ms on 2.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LIGFOAM_BUILD_DIR:-$root/build}
restart=${1:-$root/run/packedBed/packedBed.restart}
steps=${STEPS:-500}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=()
for np in 1 2; do
  line=$(mpirun -np "$np" "$build/bench/dem/ligfoam-bench-dem" --restart "$restart" \
         --work "$root/run/bench-dem" --steps "$steps" | tail -n1)
  echo "$line"
  out+=("$line")
done
t1=$(echo "${out[0]}" | awk '{for(i=1;i<NF;i++) if($i=="step_ms") print $(i+1)}')
t2=$(echo "${out[1]}" | awk '{for(i=1;i<NF;i++) if($i=="step_ms") print $(i+1)}')
awk -v a="$t1" -v b="$t2" 'BEGIN { printf "speed-up 2 ranks / 1 rank: %.2f  (parallel efficiency %.2f)\n", a/b, a/b/2 }'
