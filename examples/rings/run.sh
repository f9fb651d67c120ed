#!/usr/bin/env bash
# The colliding rubber rings at 1 mm spacing (4392 particles) to 16 ms with the total
# Lagrangian, the updated Lagrangian (every stencil rebuilt every 20 steps) and, to measure
# what the contact costs, the total Lagrangian without contact (the rings pass through each
# other). Writes out/rings_energy.png, out/tl_snapshots.png, out/ul20_snapshots.png and
# out/rings.md (energy balance, overlap, rebound speed, cost per step).
#   examples/rings/run.sh [path/to/lmp]        (about 40 s on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
mkdir -p "$here/out"
cd "$here/out"
rings=(-in ../in.rings -var geometry ../rings.geometry)
"$lmp" "${rings[@]}" -var out tl -log tl.log -screen none
"$lmp" "${rings[@]}" -var out ul20 -var body csph/ulsph -var settings "update 20" -log ul20.log \
    -screen none
# cost per step with and without contact over the first 1.3 ms (one run, one timing breakdown)
"$lmp" "${rings[@]}" -var out cost_contact -var tend 1.3e-3 -log cost_contact.log -screen none
"$lmp" "${rings[@]}" -var out cost_none -var contact no -var tend 1.3e-3 -log cost_none.log \
    -screen none
{
  echo "# Colliding rings (examples/rings/run.sh)"
  echo
  echo '```'
  /usr/bin/python3 ../plot_rings.py TL=tl UL20=ul20
  for run in cost_contact cost_none; do
    awk -v run=$run '/^Loop time/ {t=$4; n=$9; s=""} /^(Pair|Neigh|Modify) +\|/ {s = s sprintf(" %s %.1f", $1, $5/n*1e6)}
         END {printf "%s: %d steps, %.1f us per step (%s us per step)\n", run, n, t/n*1e6, s}' $run.log
  done
  grep -h "reference updates" ul20.log | tail -1
  echo '```'
} > rings.md
rm -f ./*.dump ./*.energy.dat ./*.log
cat rings.md
