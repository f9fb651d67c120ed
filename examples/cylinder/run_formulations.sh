#!/usr/bin/env bash
# The bending cylinder (1845 particles, 4.5 s) with total Lagrangian CSPH, the standard updated
# Lagrangian form and the eta-stabilised one, reference updated every 3 and every 20 steps.
# In 3-D the stabilisation needs eta = 1 (h in the laboratory frame and in each particle's own
# frame); the paper's 1-D value 0.3 is run for contrast, and eta = 1 every 6 steps at half the
# and a third of the time step (the same update times as every 3) show that the energy error is
# a time-step error.
# Writes out/formulations.md (tip error against TL, energy drift, zero-energy-mode indicator,
# cost) and out/formulations.png.      examples/cylinder/run_formulations.sh [path/to/lmp]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
export LAMMPS_POTENTIALS=${LAMMPS_POTENTIALS:-$here/../../potentials}
mkdir -p "$here/out"
cd "$here/out"
/usr/bin/python3 "$here/make_cylinder.py" --spacing 0.081 cylinder_h0.081.data
# name:courant:pair style
for case in "tl:0.3:csph/tlsph" \
            "ul3:0.3:csph/ulsph update 3" "ul20:0.3:csph/ulsph update 20" \
            "sul3:0.3:csph/ulsph update 3 eta 1.0" "sul20:0.3:csph/ulsph update 20 eta 1.0" \
            "sul6_half_dt:0.15:csph/ulsph update 6 eta 1.0" \
            "sul9_third_dt:0.1:csph/ulsph update 9 eta 1.0" \
            "sul3_local:0.3:csph/ulsph update 3 eta 1.0 hframe local" \
            "sul20_local:0.3:csph/ulsph update 20 eta 1.0 hframe local" \
            "sul3_eta0.3:0.3:csph/ulsph update 3 eta 0.3"; do
  name=form_${case%%:*}
  rest=${case#*:}
  "$lmp" -in "$here/in.cylinder" -var data cylinder_h0.081.data -var spacing 0.081 \
    -var tend 4.5 -var courant "${rest%%:*}" -var pair "${rest#*:}" -var out "$name" \
    -log "log.$name" -screen none -nocite || echo "${case%%:*}: run failed (see out/log.$name)"
  echo "${case%%:*}: $(grep '^CSPH cylinder' "log.$name")"
done
/usr/bin/python3 "$here/analyse_formulations.py" "$here/out"
