#!/usr/bin/env bash
# Simple shear of a plane-strain J2 layer to gamma = 6: csph/tlsph, the default csph/ulsph
# (update 20), update 3, the plastic memory off, the yield-limited hourglass energy. Writes
# out/*.dat, out/*.final and out/shear.md, out/shear.png (analyse_shear.py).
#   examples/simple_shear/run.sh [path/to/lmp]        (about 5 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
mkdir -p "$here/out"
cd "$here/out"

run() {    # name pair
  "$lmp" -in "$here/in.simple_shear" -var data layer.data -var pair "$2" -var out "$1" \
    -var final "$1.final" -log "log.$1" -screen none -nocite || true
}

/usr/bin/python3 "$here/make_layer.py" layer.data
run tl "csph/tlsph" &
run ul "csph/ulsph update 20"
wait
run ul3 "csph/ulsph update 3" &
run memory_none "csph/ulsph update 20 memory none"
wait
run yield "csph/ulsph update 20 hourglass/yield 0.1"
/usr/bin/python3 "$here/analyse_shear.py" shear "csph/tlsph=tl" "csph/ulsph update 20=ul" \
  "update 3=ul3" "update 20 memory none=memory_none" "update 20 hourglass/yield 0.1=yield"
