#!/usr/bin/env bash
# Cook's membrane at kappa / mu = 5000 and at nu = 0.3, 8, 16 and 32 columns, and the mixed
# finite-element reference on 8, 16 and 32 grids. Writes out/*.dat and out/cook.md.
#   examples/cook_membrane/run.sh [path/to/lmp]        (about 5 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=$(realpath "${1:-$here/../../build/lmp}")
mkdir -p "$here/out"
cd "$here/out"

run() {    # columns label kappa
  "$lmp" -in "$here/in.cook" -var data "cook_$1.data" -var across "$1" -var kappa "$3" \
    -var out "cook_$1_$2" -log "log.cook_$1_$2" -screen none -nocite
}

for n in 8 16 32; do /usr/bin/python3 "$here/make_cook.py" --across "$n" "cook_$n.data"; done
(for n in 8 16 32; do run "$n" nu0.3 173.75e6; done) &
for n in 8 16 32; do run "$n" kappa5000 400889.8e6; done
wait
printf '| material | columns | top corner (mm) |\n|---|---:|---:|\n' > cook.md
for label in kappa5000 nu0.3; do
  for n in 8 16 32; do
    echo "| $label | $n | $(tail -n 1 "cook_${n}_$label.dat" | awk '{printf "%.4f", $3}') |" >> cook.md
  done
done
echo >> cook.md
/usr/bin/python3 "$here/cook_reference.py" --grids 8 16 32 | sed 's/^/    kappa\/mu = 5000, FE: /' >> cook.md
/usr/bin/python3 "$here/cook_reference.py" --grids 8 16 32 --kappa 173.75 | sed 's/^/    nu = 0.3, FE: /' >> cook.md
cat cook.md
