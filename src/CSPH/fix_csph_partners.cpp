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

#include "fix_csph_partners.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   widens the rows of a 2-d array of Memory::create, each `planes` blocks of
   `width` values, to blocks of `wider` values in place: the array grows by
   realloc, so no second copy of it is ever resident, and the blocks of its
   first `nrows` rows move, last first, to their new offsets
------------------------------------------------------------------------- */

template <typename T>
static void widen_rows(Memory *memory, T **&array, int nmax, int nrows, int planes, int width,
                       int wider, const char *name)
{
  T *data = array ? array[0] : nullptr;
  const bigint row = bigint(planes) * width, wider_row = bigint(planes) * wider;
  data = static_cast<T *>(memory->srealloc(data, sizeof(T) * nmax * wider_row, name));
  for (bigint i = nrows - 1; i >= 0; i--)
    for (int p = planes - 1; p >= 0; p--) {
      if (i == 0 && p == 0) continue;
      std::memmove(data + i * wider_row + p * wider, data + i * row + p * width, sizeof(T) * width);
    }
  array = static_cast<T **>(memory->srealloc(array, sizeof(T *) * nmax, name));
  for (int i = 0; i < nmax; i++) array[i] = data + i * wider_row;
}

/* ---------------------------------------------------------------------- */

FixCSPHPartners::FixCSPHPartners(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), npartner(nullptr), partner(nullptr), weight(nullptr), value(nullptr),
    built(0), maxpartner(1), nweight(3), nvalue(0), comm_first(0), comm_count(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix CSPH/PARTNERS command: internal fix, no arguments");
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  stores_ids = 1;
  update_exchange_size();

  FixCSPHPartners::grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) npartner[i] = 0;
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ---------------------------------------------------------------------- */

FixCSPHPartners::~FixCSPHPartners()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(npartner);
  memory->destroy(partner);
  memory->destroy(weight);
  memory->destroy(value);
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::setmask()
{
  return 0;
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::configure(int weights_per_partner, int values_per_atom)
{
  if (weights_per_partner == nweight && values_per_atom == nvalue) return;
  nweight = weights_per_partner;
  nvalue = values_per_atom;
  built = 0;
  memory->destroy(weight);
  memory->destroy(value);
  const int nmax = atom->nmax;
  memory->create(weight, nmax, nweight * maxpartner, "csph/partners:weight");
  if (nvalue) memory->create(value, nmax, nvalue, "csph/partners:value");
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
  update_exchange_size();
  comm_forward = nvalue;
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::update_exchange_size()
{
  maxexchange = 1 + (1 + nweight) * maxpartner + nvalue;
}

/* ----------------------------------------------------------------------
   make room for n partners per atom; existing lists are kept. Each growth
   copies the whole store: the rows of an updated Lagrangian grow a partner
   at a time, so a store of built rows grows by an eighth at once
------------------------------------------------------------------------- */

void FixCSPHPartners::reserve(int n)
{
  if (n <= maxpartner) return;
  reallocate(atom->nmax, built ? std::max(n, maxpartner + maxpartner / 8) : n);
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::reallocate(int nmax, int newmax)
{
  memory->grow(npartner, nmax, "csph/partners:npartner");
  if (nvalue) memory->grow(value, nmax, nvalue, "csph/partners:value");
  if (newmax == maxpartner) {
    memory->grow(partner, nmax, maxpartner, "csph/partners:partner");
    memory->grow(weight, nmax, nweight * maxpartner, "csph/partners:weight");
    return;
  }
  const int nold = partner ? std::min(atom->nlocal, nmax) : 0;
  widen_rows(memory, partner, nmax, nold, 1, maxpartner, newmax, "csph/partners:partner");
  widen_rows(memory, weight, nmax, nold, nweight, maxpartner, newmax, "csph/partners:weight");
  maxpartner = newmax;
  update_exchange_size();
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::grow_arrays(int nmax)
{
  reallocate(nmax, maxpartner);
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::copy_arrays(int i, int j, int /*delflag*/)
{
  npartner[j] = npartner[i];
  std::memcpy(partner[j], partner[i], sizeof(tagint) * npartner[i]);
  std::memcpy(weight[j], weight[i], sizeof(double) * nweight * maxpartner);
  if (nvalue) std::memcpy(value[j], value[i], sizeof(double) * nvalue);
}

/* ----------------------------------------------------------------------
   atoms created after the reference configuration was built have none
------------------------------------------------------------------------- */

void FixCSPHPartners::set_arrays(int i)
{
  npartner[i] = 0;
  for (int c = 0; c < nvalue; c++) value[i][c] = 0.0;
}

/* ---------------------------------------------------------------------- */

double *FixCSPHPartners::set_partners(int i, int n, const tagint *ids)
{
  if (n > maxpartner)
    error->one(FLERR, "Fix CSPH/PARTNERS: atom {} gets {} partners, more than the {} reserved",
               atom->tag[i], n, maxpartner);
  npartner[i] = n;
  std::memcpy(partner[i], ids, sizeof(tagint) * n);
  return weight[i];
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::forward_values(int first, int count)
{
  if (first < 0 || count <= 0 || first + count > nvalue)
    error->all(FLERR, "Fix CSPH/PARTNERS: values {} to {} out of {} cannot be communicated", first,
               first + count - 1, nvalue);
  comm_first = first;
  comm_count = count;
  comm->forward_comm(this, count);
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                       int * /*pbc*/)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int c = 0; c < comm_count; c++) buf[m++] = value[list[i]][comm_first + c];
  return m;
}

void FixCSPHPartners::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < comm_count; c++) value[i][comm_first + c] = buf[m++];
}

/* ----------------------------------------------------------------------
   record of one atom: count, then ID and weights per partner, then its values
------------------------------------------------------------------------- */

int FixCSPHPartners::pack_record(int i, double *buf)
{
  int m = 0;
  buf[m++] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) {
    buf[m++] = ubuf(partner[i][k]).d;
    for (int w = 0; w < nweight; w++) buf[m++] = weight[i][w * maxpartner + k];
  }
  for (int c = 0; c < nvalue; c++) buf[m++] = value[i][c];
  return m;
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::unpack_record(int i, const double *buf)
{
  int m = 0;
  npartner[i] = static_cast<int>(buf[m++]);
  if (npartner[i] > maxpartner)
    error->one(FLERR, "Fix CSPH/PARTNERS: atom {} brings {} partners, more than the {} reserved",
               atom->tag[i], npartner[i], maxpartner);
  for (int k = 0; k < npartner[i]; k++) {
    partner[i][k] = (tagint) ubuf(buf[m++]).i;
    for (int w = 0; w < nweight; w++) weight[i][w * maxpartner + k] = buf[m++];
  }
  for (int c = 0; c < nvalue; c++) value[i][c] = buf[m++];
  return m;
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::pack_exchange(int i, double *buf)
{
  return pack_record(i, buf);
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::unpack_exchange(int nlocal, double *buf)
{
  return unpack_record(nlocal, buf);
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[4] = {double(built), double(maxpartner), double(nweight), double(nvalue)};
  int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 4, fp);
}

/* ----------------------------------------------------------------------
   global state comes before the per-atom records: size the arrays for them
------------------------------------------------------------------------- */

void FixCSPHPartners::restart(char *buf)
{
  const auto *list = (double *) buf;
  configure(static_cast<int>(list[2]), static_cast<int>(list[3]));
  reserve(static_cast<int>(list[1]));
  built = static_cast<int>(list[0]);
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::pack_restart(int i, double *buf)
{
  // first value is the record length including itself, as other fixes skip by it
  const int m = pack_record(i, buf + 1);
  buf[0] = m + 1;
  return m + 1;
}

/* ---------------------------------------------------------------------- */

void FixCSPHPartners::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  unpack_record(nlocal, &extra[nlocal][m + 1]);
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::size_restart(int i)
{
  return 2 + (1 + nweight) * npartner[i] + nvalue;
}

/* ---------------------------------------------------------------------- */

int FixCSPHPartners::maxsize_restart()
{
  return 2 + (1 + nweight) * maxpartner + nvalue;
}

/* ---------------------------------------------------------------------- */

double FixCSPHPartners::memory_usage()
{
  const double nmax = atom->nmax;
  return nmax *
      (sizeof(int) + maxpartner * (sizeof(tagint) + nweight * sizeof(double)) +
       double(nvalue) * sizeof(double));
}
