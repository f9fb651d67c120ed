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

#include "csph_material_reader.h"

#include "comm.h"
#include "error.h"

#include <cmath>
#include <cstdlib>

using namespace LAMMPS_NS;
using CSPH::Material;
using CSPH::MaterialModel;

static const char *const MODELS =
    "linear/volumetric kappa K | neohookean mu G kappa K | j2 mu G kappa K yield Y hardening H";

/* ---------------------------------------------------------------------- */

CSPHMaterialReader::CSPHMaterialReader(LAMMPS *lmp, const std::string &cmd) :
    Pointers(lmp), command(cmd)
{
}

/* ---------------------------------------------------------------------- */

double CSPHMaterialReader::positive_value(const std::vector<std::string> &words, size_t pos,
                                          const std::string &where) const
{
  const std::string &key = words[pos];
  if (pos + 1 >= words.size()) error->all(FLERR, "{}: missing value of {} {}", command, key, where);
  const std::string &word = words[pos + 1];
  if (!utils::is_double(word))
    error->all(FLERR, "{}: {} must be a number, got '{}' {}", command, key, word, where);
  const double value = std::strtod(word.c_str(), nullptr);
  if (!std::isfinite(value) || value <= 0.0)
    error->all(FLERR, "{}: {} must be positive and finite, got {} {}", command, key, word, where);
  return value;
}

/* ---------------------------------------------------------------------- */

double CSPHMaterialReader::non_negative_value(const std::vector<std::string> &words, size_t pos,
                                              const std::string &where) const
{
  if (pos + 1 < words.size() && utils::is_double(words[pos + 1]) &&
      std::strtod(words[pos + 1].c_str(), nullptr) == 0.0)
    return 0.0;
  return positive_value(words, pos, where);
}

/* ---------------------------------------------------------------------- */

Material CSPHMaterialReader::parse(const std::vector<std::string> &words, size_t &pos,
                                   const std::string &where) const
{
  if (pos >= words.size())
    error->all(FLERR, "{}: missing material model {}; expected {}", command, where, MODELS);
  Material material;
  const std::string &model = words[pos++];
  std::vector<std::string> required;
  if (model == "linear/volumetric") {
    material.model = MaterialModel::LINEAR_VOLUMETRIC;
    required = {"kappa"};
  } else if (model == "neohookean") {
    material.model = MaterialModel::NEO_HOOKEAN;
    required = {"mu", "kappa"};
  } else if (model == "j2") {
    material.model = MaterialModel::J2_PLASTIC;
    required = {"mu", "kappa", "yield", "hardening"};
  } else {
    error->all(FLERR, "{}: unknown material model '{}' {}; expected {}", command, model, where,
               MODELS);
  }
  for (const auto &key : required) {
    if (pos >= words.size() || words[pos] != key)
      error->all(FLERR, "{}: material {} needs '{} <value>' {}, got '{}'", command, model, key,
                 where, pos < words.size() ? words[pos] : std::string("end of line"));
    // a perfectly plastic material has no hardening
    const double value = key == "hardening" ? non_negative_value(words, pos, where)
                                            : positive_value(words, pos, where);
    if (key == "kappa") material.kappa = value;
    if (key == "mu") material.mu = value;
    if (key == "yield") material.yield = value;
    if (key == "hardening") material.hardening = value;
    pos += 2;
  }
  return material;
}

/* ----------------------------------------------------------------------
   material file: one entry per line, "name model key value ...", # comments
   rank 0 reads it, all ranks parse the same text so that errors are collective
------------------------------------------------------------------------- */

Material CSPHMaterialReader::read_file(const std::string &filename, const std::string &entry) const
{
  std::string text;
  int status = 0;
  if (comm->me == 0) {
    FILE *fp = utils::open_potential(filename, lmp, nullptr);
    if (fp) {
      char line[1024];
      while (fgets(line, sizeof(line), fp)) text += line;
      fclose(fp);
      status = 1;
    }
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, world);
  if (!status)
    error->all(FLERR,
               "{}: cannot open material file {}; it is searched in the current folder "
               "and in LAMMPS_POTENTIALS",
               command, filename);
  int length = text.size();
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  text.resize(length);
  MPI_Bcast(&text[0], length, MPI_CHAR, 0, world);

  std::vector<std::string> names;
  int lineno = 0;
  Material found;
  bool have = false;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const auto words = utils::split_words(utils::trim_comment(text.substr(start, end - start)));
    start = end + 1;
    ++lineno;
    if (words.empty()) continue;
    const std::string where = fmt::format("in material file {} line {}", filename, lineno);
    for (const auto &name : names)
      if (name == words[0]) error->all(FLERR, "{}: duplicate entry '{}' {}", command, name, where);
    names.push_back(words[0]);
    size_t pos = 1;
    const Material material = parse(words, pos, where);
    if (pos != words.size())
      error->all(FLERR, "{}: unexpected word '{}' {}", command, words[pos], where);
    if (words[0] == entry) {
      found = material;
      have = true;
    }
  }
  if (!have)
    error->all(FLERR, "{}: material file {} has no entry '{}' (entries: {})", command, filename,
               entry, names.empty() ? std::string("none") : utils::join_words(names, " "));
  return found;
}
