#!/usr/bin/env bash
# The thin ring crushed between two plates until its inner surfaces meet, with self contact
# (total and updated Lagrangian) and without it (the inner surfaces pass through each other).
# Writes out/ring_crush.png (snapshots of both) and out/ring_crush.md (energy drift while the
# plates hold, overlap, the gap between the inner surfaces).
#   examples/ring_crush/run.sh [path/to/lmp]        (about 20 s on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
mkdir -p "$here/out"
cd "$here/out"
"$lmp" -in ../in.ring_crush -var out self -log self.log -screen none
"$lmp" -in ../in.ring_crush -var out self_ul20 -var body csph/ulsph -var settings "update 20" \
    -log self_ul20.log -screen none
"$lmp" -in ../in.ring_crush -var out none -var self no -log none.log -screen none
{
  echo "# Crushed ring (examples/ring_crush/run.sh)"
  echo
  echo '```'
  grep -h "^CSPH ring crush" self.log self_ul20.log none.log
  /usr/bin/python3 ../plot_ring_crush.py "self contact, TL=self" "self contact, UL20=self_ul20" \
      "no self contact=none"
  echo '```'
} > ring_crush.md
rm -f ./*.dump ./*.energy.dat ./*.log
cat ring_crush.md
