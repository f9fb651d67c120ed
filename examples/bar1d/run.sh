#!/usr/bin/env bash
# The 1-D bar at 40, 80, 160 and 320 particles: each run prints its rms error against the
# analytic solution; plot_bar1d.py then writes out/bar1d.md (table) and out/bar1d.png.
#   examples/bar1d/run.sh [path/to/lmp]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
export LAMMPS_POTENTIALS=${LAMMPS_POTENTIALS:-$here/../../potentials}
mkdir -p "$here/out"
cd "$here/out"
for n in 40 80 160 320; do
  "$lmp" -in "$here/in.bar1d" -var N "$n" -var out "bar1d_N$n.dat" -log "log.bar1d_N$n" \
    -screen none -nocite
  grep '^CSPH bar1d' "log.bar1d_N$n"
done
/usr/bin/python3 "$here/plot_bar1d.py" "$here/out"
