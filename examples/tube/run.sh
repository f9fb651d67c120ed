#!/usr/bin/env bash
# Thick-walled tube: the inner ring driven (nodes layout) at nu = 0.3, 0.45 and 0.49, 10 and 20
# rings across, and the rigid-disc wall (cells layout) at nu = 0.49, 10 across. Writes out/*.dat
# and out/tube.md (collapse, expansion at 1.3 k and elastic stiffness against the finite-strain
# reference and Hill's solution), out/tube.png (p against u_a / a).
#   examples/tube/run.sh [path/to/lmp]        (about 4 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
mkdir -p "$here/out"
cd "$here/out"

run() {    # name layout across nu drive
  "$lmp" -in "$here/in.tube" -var data "tube_$2_$3.data" -var across "$3" -var nu "$4" \
    -var drive "$5" -var drive_file "$here/tube_$5.drive" -var out "$1" -log "log.$1" \
    -screen none -nocite
}

for n in 10 20; do
  /usr/bin/python3 "$here/make_tube.py" --layout nodes --across "$n" "tube_nodes_$n.data"
done
/usr/bin/python3 "$here/make_tube.py" --layout cells --across 10 tube_cells_10.data
run ring_20_0.49 nodes 20 0.49 ring &
run ring_20_0.45 nodes 20 0.45 ring
run ring_20_0.3 nodes 20 0.3 ring
wait
for nu in 0.3 0.45 0.49; do run "ring_10_$nu" nodes 10 "$nu" ring; done &
run wall_10_0.49 cells 10 0.49 wall
wait
/usr/bin/python3 "$here/analyse_tube.py" tube \
  "ring 10, nu 0.3=ring_10_0.3.dat:0.3" "ring 20, nu 0.3=ring_20_0.3.dat:0.3" \
  "ring 10, nu 0.45=ring_10_0.45.dat:0.45" "ring 20, nu 0.45=ring_20_0.45.dat:0.45" \
  "ring 10, nu 0.49=ring_10_0.49.dat:0.49" "ring 20, nu 0.49=ring_20_0.49.dat:0.49" \
  "wall 10, nu 0.49=wall_10_0.49.dat:0.49"
