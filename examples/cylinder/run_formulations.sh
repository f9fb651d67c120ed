#!/usr/bin/env bash
# The bending cylinder (1845 particles, 4.5 s) with total Lagrangian CSPH, the standard updated
# Lagrangian form and the eta-stabilised one (eta = 0.3, h in the laboratory frame and in each
# particle's own frame), reference updated every 3 and every 20 steps. Writes
# out/formulations.md (tip error against TL, energy drift, zero-energy-mode indicator, cost) and
# out/formulations.png.            examples/cylinder/run_formulations.sh [path/to/lmp]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
export LAMMPS_POTENTIALS=${LAMMPS_POTENTIALS:-$here/../../potentials}
mkdir -p "$here/out"
cd "$here/out"
/usr/bin/python3 "$here/make_cylinder.py" --spacing 0.081 cylinder_h0.081.data
for case in "tl:csph/tlsph" \
            "ul3:csph/ulsph update 3" "ul20:csph/ulsph update 20" \
            "sul3:csph/ulsph update 3 eta 0.3" "sul20:csph/ulsph update 20 eta 0.3" \
            "sul3_local:csph/ulsph update 3 eta 0.3 hframe local" \
            "sul20_local:csph/ulsph update 20 eta 0.3 hframe local"; do
  name=form_${case%%:*}
  "$lmp" -in "$here/in.cylinder" -var data cylinder_h0.081.data -var spacing 0.081 \
    -var tend 4.5 -var pair "${case#*:}" -var out "$name" -log "log.$name" -screen none -nocite \
    || echo "${case%%:*}: run failed (see out/log.$name)"
  echo "${case%%:*}: $(grep '^CSPH cylinder' "log.$name")"
done
/usr/bin/python3 "$here/analyse_formulations.py" "$here/out"
