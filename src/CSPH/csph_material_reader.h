/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifndef LMP_CSPH_MATERIAL_READER_H
#define LMP_CSPH_MATERIAL_READER_H

#include "pointers.h"

#include "csph_material.h"

namespace LAMMPS_NS {

// Reads CSPH material laws from command words ("neohookean mu 1e5 kappa 1e6") or from named
// entries of a material file in the LAMMPS potentials search path. Errors name the command or
// the file and line, the bad word and what is allowed.
class CSPHMaterialReader : protected Pointers {
 public:
  CSPHMaterialReader(class LAMMPS *, const std::string &command);

  // parses a model and its parameters from words[pos...]; pos ends after the last parameter
  CSPH::Material parse(const std::vector<std::string> &words, size_t &pos,
                       const std::string &where) const;
  CSPH::Material read_file(const std::string &filename, const std::string &entry) const;
  // the value after words[pos] (the keyword) as a positive finite number
  double positive_value(const std::vector<std::string> &words, size_t pos,
                        const std::string &where) const;
  // 0, or as positive_value
  double non_negative_value(const std::vector<std::string> &words, size_t pos,
                            const std::string &where) const;

 private:
  std::string command;
};

}    // namespace LAMMPS_NS

#endif
