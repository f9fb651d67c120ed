/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: CSPH developers
------------------------------------------------------------------------- */

#include "csph_stencil.h"

#include "atom.h"
#include "fix_csph_partners.h"

#include <algorithm>

using namespace LAMMPS_NS;

// The order of a row's partners: ascending ID, so that every sum over them is independent of
// how atoms are spread over processes and threads

/* ----------------------------------------------------------------------
   stored_slot of every image of the stored partners of owned atom j: their
   position in its row, or with mark false -1 again
------------------------------------------------------------------------- */

void CSPHStencil::mark_stored_row(int j, bool mark)
{
  const tagint *ids = store->ids(j);
  const int n = store->count(j);
  for (int p = 0; p < n; p++)
    for (int m = atom->map(ids[p]); m >= 0; m = atom->sametag[m]) stored_slot[m] = mark ? p : -1;
}

/* ----------------------------------------------------------------------
   the candidates inside the support into `found`, in ascending ID order;
   ghost images of one atom share its ID: the one with the lowest index stays.
   Most partners of a rebuilt row are partners of its stored row, whose IDs
   are in order already: they take their place in it, and only the others
   are sorted (their keys, not the candidates: a candidate is three times
   the size of its key) and merged in
------------------------------------------------------------------------- */

void CSPHStencil::keep_sorted_inside(int j)
{
  placed.assign(store->count(j), -1);
  order.clear();
  for (size_t c = 0; c < inside.size(); c++) {
    const int slot = stored_slot[inside[c].index];
    if (slot < 0)
      order.push_back({inside[c].id, inside[c].index, int(c)});
    else if (placed[slot] < 0 || inside[c].index < inside[placed[slot]].index)
      placed[slot] = int(c);
  }
  std::sort(order.begin(), order.end(), [](const SortKey &a, const SortKey &b) {
    return a.id < b.id || (a.id == b.id && a.index < b.index);
  });
  found.index.clear();
  found.fit.clear();
  found.distance.clear();
  size_t o = 0;
  for (const int c : placed) {
    if (c < 0) continue;
    for (; o < order.size() && order[o].id < inside[c].id; o++)
      if (o == 0 || order[o].id != order[o - 1].id) keep_found(inside[order[o].at]);
    keep_found(inside[c]);
  }
  for (; o < order.size(); o++)
    if (o == 0 || order[o].id != order[o - 1].id) keep_found(inside[order[o].at]);
}

void CSPHStencil::keep_found(const Candidate &chosen)
{
  found.index.push_back(chosen.index);
  found.fit.push_back(chosen.fit);
  found.distance.push_back(chosen.distance);
}
