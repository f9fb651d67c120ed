#!/usr/bin/env bash
# Flow round a rigid disc: the default csph/ulsph (every stencil rebuilt every 20 steps) at
# D/dx = 10 and 14, and csph/tlsph at 10, which fails. Writes out/*.dat, out/*.dump,
# out/flow.md (drag over the last D of travel against 6 + pi, energy balance), out/flow.png
# (drag against travel) and out/*_snapshots.png (particles coloured by plastic strain).
#   examples/flow_round/run.sh [path/to/lmp]        (about 30 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
mkdir -p "$here/out"
cd "$here/out"

run() {    # name resolution pair seconds-between-dumps
  "$lmp" -in "$here/in.flow_round" -var data "block_$2.data" -var nd "$2" -var pair "$3" \
    -var shared "$here/flow_round.shared" -var out "$1" -var dump_every "$4" \
    -log "log.$1" -screen none -nocite || echo "$1: stopped, see log.$1"
}

for n in 10 14; do
  /usr/bin/python3 "$here/make_block.py" --resolution "$n" "block_$n.data"
done
run ul_10 10 "csph/ulsph update 20" 0.02 &
run tl_10 10 "csph/tlsph" 0.005
wait
run ul_14 14 "csph/ulsph update 20" 0.02
/usr/bin/python3 "$here/analyse_flow.py" flow "UL D/dx=10=ul_10" "UL D/dx=14=ul_14" \
  "TL D/dx=10=tl_10"
