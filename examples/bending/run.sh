#!/usr/bin/env bash
# Plane-strain pure bending of a J2 beam to its limit moment: 10 and 20 particles over the
# height at nu = 0.49, 10 at nu = 0.3, G/k = 1000. Writes out/*.dat and out/bending.md (M / M_p
# at kappa H = 0.03 against the closed form, the elastic stiffness, the energy balance).
#   examples/bending/run.sh [path/to/lmp]        (about 4 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
mkdir -p "$here/out"
cd "$here/out"

run() {    # name across nu
  "$lmp" -in "$here/in.bending" -var data "beam_$2.data" -var across "$2" -var nu "$3" \
    -var out "$1" -log "log.$1" -screen none -nocite
}

for n in 10 20; do /usr/bin/python3 "$here/make_beam.py" --across "$n" "beam_$n.data"; done
run beam_20_0.49 20 0.49 &
run beam_10_0.49 10 0.49
run beam_10_0.3 10 0.3
wait
/usr/bin/python3 "$here/analyse_bending.py" bending "10 across=beam_10_0.49.dat:0.49" \
  "20 across=beam_20_0.49.dat:0.49" "10 across=beam_10_0.3.dat:0.3"
