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
  for variant in ":csph/tlsph active x" "_hg0:csph/tlsph active x hourglass 0"; do
    name=bar1d_N$n${variant%%:*}
    "$lmp" -in "$here/in.bar1d" -var N "$n" -var pair "${variant#*:}" -var out "$name.dat" \
      -log "log.$name" -screen none -nocite
    grep '^CSPH bar1d' "log.$name"
  done
done
/usr/bin/python3 "$here/plot_bar1d.py" "$here/out"

# the paper's comparison at 40 particles: total Lagrangian, standard updated Lagrangian and
# eta-stabilised updated Lagrangian (the incremental form of csph/ulsph), reference updated
# every 3 steps, eta = 0.3; beside them the package defaults: total Lagrangian with hourglass
# control and the direct updated Lagrangian form
for method in "tl:csph/tlsph active x hourglass 0" \
              "ul:csph/ulsph active x update 3 gradient incremental hourglass 0" \
              "sul:csph/ulsph active x update 3 gradient incremental eta 0.3" \
              "tlhg:csph/tlsph active x" "uld:csph/ulsph active x update 3 distortion 0"; do
  name=${method%%:*}
  "$lmp" -in "$here/in.bar1d" -var N 40 -var pair "${method#*:}" -var out "bar1d_$name.dat" \
    -log "log.bar1d_$name" -screen none -nocite
  echo "$name: $(grep '^CSPH bar1d' "log.bar1d_$name")"
done
/usr/bin/python3 "$here/plot_bar1d_methods.py" "$here/out"
