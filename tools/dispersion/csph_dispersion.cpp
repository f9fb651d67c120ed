/* ----------------------------------------------------------------------
   csph_dispersion: dispersion analysis of the CSPH operators on periodic
   lattices (doc/src/Howto_csph_dispersion.rst). LAMMPS-independent.
------------------------------------------------------------------------- */

#include "csph_dispersion_fft.h"
#include "csph_time_step.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

using namespace CSPH;
using namespace CSPH::Dispersion;

namespace {

const char *USAGE =
    "usage: csph_dispersion [--lattice NAME[,NAME...]|all] [--kernel cubic|wendland]\n"
    "         [--support R] [--nu NU] [--hourglass ALPHA[,ALPHA...]] [--eta ETA] [--hscale S]\n"
    "         [--stretch S | --flow S] [--rotate DEGREES] [--grid N] [--csv DIR]\n"
    "Lattices: line, square, hexagonal, cubic, fcc (default: all).\n"
    "Prints, per lattice: for TL without hourglass energy (also the standard UL at an\n"
    "update), TL with it (one row per alpha) and the paper's eta form (--eta 0: none), the\n"
    "largest frequency, the weakest mode away from k = 0, the critical Courant number of fix\n"
    "csph/dt's rule and the resolution for 1 % phase error. Frequencies in units of\n"
    "c_P / spacing. --stretch S: about the uniform stretch S of the elastic material; --flow S:\n"
    "about a J2 solid of its elastic moduli that has flowed plastically to the isochoric\n"
    "compression S along x (elastic strain zero, the unloading tangent), where fix csph/dt\n"
    "takes the plastic rule's spacing (2-D and 3-D lattices). --csv writes omega(k) along the\n"
    "zone's path (plot_dispersion.py).\n";

struct Options {
  std::vector<std::string> lattices{"line", "square", "hexagonal", "cubic", "fcc"};
  KernelType kernel = KernelType::CUBIC_SPLINE;
  double support = 2.0, nu = 0.4, eta = 1.0, hscale = 1.0;
  std::vector<double> hourglass{0.25};
  double stretch = 1.0, flow = 1.0, rotate = 0.0;
  int grid = 0;
  std::string csv;
};

[[noreturn]] void fail(const std::string &message)
{
  std::fprintf(stderr, "csph_dispersion: %s\n%s", message.c_str(), USAGE);
  std::exit(2);
}

double positive_number(const std::string &key, const char *text)
{
  char *end = nullptr;
  const double value = std::strtod(text, &end);
  if (*end != '\0' || !(value >= 0.0))
    fail(key + " needs a non-negative number, got '" + text + "'");
  return value;
}

Options parse(int argc, char **argv)
{
  Options opt;
  for (int i = 1; i < argc; i++) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      std::fputs(USAGE, stdout);
      std::exit(0);
    }
    if (i + 1 >= argc) fail(key + " needs a value");
    const char *value = argv[++i];
    if (key == "--lattice") {
      if (std::string(value) == "all") continue;
      opt.lattices.clear();
      std::istringstream list(value);
      for (std::string item; std::getline(list, item, ',');) opt.lattices.push_back(item);
    } else if (key == "--kernel") {
      const std::string name = value;
      if (name != "cubic" && name != "wendland") fail("--kernel: cubic or wendland, got " + name);
      opt.kernel = name == "cubic" ? KernelType::CUBIC_SPLINE : KernelType::WENDLAND_C2;
    } else if (key == "--csv") {
      opt.csv = value;
    } else if (key == "--hourglass") {
      opt.hourglass.clear();
      std::istringstream list(value);
      for (std::string item; std::getline(list, item, ',');)
        opt.hourglass.push_back(positive_number(key, item.c_str()));
    } else if (key == "--grid") {
      opt.grid = int(positive_number(key, value));
    } else {
      const std::map<std::string, double *> numbers{
          {"--support", &opt.support}, {"--nu", &opt.nu},           {"--eta", &opt.eta},
          {"--hscale", &opt.hscale},   {"--stretch", &opt.stretch}, {"--rotate", &opt.rotate},
          {"--flow", &opt.flow}};
      const auto found = numbers.find(key);
      if (found == numbers.end()) fail("unknown option " + key);
      *found->second = key == "--rotate" ? std::strtod(value, nullptr)
                                         : positive_number(key, value);
    }
  }
  for (const std::string &name : opt.lattices) {
    try {
      lattice_by_name(name);
    } catch (const std::exception &e) {
      fail(e.what());
    }
  }
  if (!(opt.nu >= 0.0 && opt.nu < 0.5)) fail("--nu must lie in [0, 0.5)");
  if (!(opt.support > 1.0)) fail("--support must exceed one spacing");
  if (!(opt.stretch > 0.0)) fail("--stretch must be positive");
  if (!(opt.flow > 0.0)) fail("--flow must be positive");
  if (opt.flow != 1.0 && opt.stretch != 1.0) fail("--stretch and --flow exclude each other");
  for (const std::string &name : opt.lattices)
    if (opt.flow != 1.0 && lattice_by_name(name).dim == 1)
      fail("--flow needs 2-d or 3-d lattices (--lattice), not " + name);
  return opt;
}

// neo-Hookean with P-wave modulus 1 (plane strain in 2-D); the 1-D bar's linear volumetric
// law with kappa = 1, as in the bar example
Material unit_material(int dim, double nu)
{
  Material law;
  if (dim == 1) {
    law.kappa = 1.0;
    return law;
  }
  law.model = MaterialModel::NEO_HOOKEAN;
  const double young = 1.0;
  law.mu = young / (2.0 * (1.0 + nu));
  law.kappa = young / (3.0 * (1.0 - 2.0 * nu));
  const double scale = 1.0 / law.wave_modulus();
  law.mu *= scale;
  law.kappa *= scale;
  return law;
}

Mat3 state(const Options &opt, int dim)
{
  Mat3 F0 = isochoric_compression(opt.flow, dim);
  for (int d = 0; d < dim; d++) F0(d, d) *= opt.stretch;
  if (opt.rotate != 0.0 && dim >= 2) {
    const double a = opt.rotate * M_PI / 180.0;
    Mat3 R = Mat3::Identity();
    R.topLeftCorner(2, 2) << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    F0 = R * F0;
  }
  return F0;
}

struct Form {
  std::string name;
  double hourglass, eta;
};

struct Analysis {
  LatticeSetup setup;
  Stencil stencil;
  Tangent tangent;
  int dim;

  std::vector<double> omega(const Symbol &symbol) const
  {
    return frequencies(stiffness(symbol, stencil, tangent, dim), stencil.volume, dim);
  }
  std::vector<double> omega_at(const Vec3 &k) const
  {
    return omega(direct_symbol(stencil, setup, k));
  }
  std::vector<double> continuum_at(const Vec3 &k) const
  {
    return frequencies(continuum_stiffness(k, stencil, tangent, dim), stencil.volume, dim);
  }
};

Analysis analysis(const Options &opt, const Lattice &lat, const Form &form)
{
  Analysis a;
  a.dim = lat.dim;
  a.setup.lattice = lat;
  a.setup.kernel = opt.kernel;
  a.setup.support = opt.support;
  a.setup.material = unit_material(lat.dim, opt.nu);
  a.setup.F0 = state(opt, lat.dim);
  a.setup.hourglass = form.hourglass;
  a.setup.eta = form.eta;
  a.setup.hscale = opt.hscale;
  a.stencil = build_stencil(a.setup);
  a.tangent = opt.flow != 1.0 ? flowed_tangent(a.setup.material, a.setup.F0, lat.dim)
                              : material_tangent(a.setup.material, a.setup.F0, lat.dim);
  return a;
}

// the spacing that fix csph/dt takes in the state F0: the shortest partner distance, and for a
// plastic particle at least V0^(1/d) lambda_min(F0) (PairCSPH::continuum_spacing)
double rule_spacing(const Analysis &a, bool plastic)
{
  double shortest = HUGE_VAL;
  for (const StencilSite &site : a.stencil.sites)
    if (site.offset.squaredNorm() > 0.0)
      shortest = std::min(shortest, (a.setup.F0 * site.offset).norm());
  if (!plastic) return shortest;
  return std::max(shortest, std::pow(a.stencil.volume, 1.0 / a.dim) * smallest_stretch(a.setup.F0));
}

// the zone summary: largest frequency, the weakest mode where max |reduced - round| >= 1/4
// (half the zone and more: the zig-zag and hourglass modes), the largest hourglass symbol
struct ZoneSummary {
  double omega_max = 0.0, weakest = HUGE_VAL, symbol_max = 0.0, mechanism = HUGE_VAL;
  Vec3 weakest_at = Vec3::Zero();
  std::vector<double> branch_min;
  bool unstable = false;
};

ZoneSummary summarise_zone(const Analysis &a, int grid)
{
  ZoneSummary s;
  s.branch_min.assign(a.dim, HUGE_VAL);
  const double trace = a.stencil.moment.trace();
  for (const ZonePoint &point : zone_symbols(a.stencil, a.setup, grid)) {
    const std::vector<double> omega = a.omega(point.symbol);
    s.omega_max = std::max(s.omega_max, omega.back());
    s.unstable = s.unstable || omega.front() < -1.0e-6;
    s.symbol_max = std::max(s.symbol_max, a.dim * point.symbol.nonaffine / trace);
    if (point.blind) s.mechanism = std::min(s.mechanism, omega.front());
    double far = 0.0;
    for (int d = 0; d < a.dim; d++)
      far = std::max(far, std::abs(point.reduced[d] - std::round(point.reduced[d])));
    if (far < 0.25) continue;
    for (int b = 0; b < a.dim; b++) s.branch_min[b] = std::min(s.branch_min[b], omega[b]);
    if (omega.front() < s.weakest) {
      s.weakest = omega.front();
      s.weakest_at = point.reduced;
    }
  }
  return s;
}

// the number of particles per wavelength below which the largest phase-speed error along
// `direction` exceeds `tolerance` (bisection on |k| from the zone's edge inwards)
// omega_h / omega - 1 per branch (ascending) for a wave of `ppw` particles per wavelength
std::vector<double> phase_errors(const Analysis &a, const Vec3 &direction, double ppw)
{
  const Vec3 k = (2.0 * M_PI / ppw) * direction.normalized();
  const std::vector<double> h = a.omega_at(k), exact = a.continuum_at(k);
  std::vector<double> errors(a.dim);
  for (int b = 0; b < a.dim; b++) errors[b] = h[b] / exact[b] - 1.0;
  return errors;
}

double resolution_for(const Analysis &a, const Vec3 &direction, double tolerance)
{
  auto error = [&](double ppw) {
    double worst = 0.0;
    for (double e : phase_errors(a, direction, ppw)) worst = std::max(worst, std::abs(e));
    return worst;
  };
  double coarse = 2.0, fine = 1000.0;
  if (error(fine) > tolerance) return HUGE_VAL;
  for (int it = 0; it < 60; it++) {
    const double mid = std::sqrt(coarse * fine);
    (error(mid) > tolerance ? coarse : fine) = mid;
  }
  return fine;
}

std::string joined(const std::vector<double> &values, const char *format)
{
  std::string text;
  char buffer[32];
  for (size_t i = 0; i < values.size(); i++) {
    std::snprintf(buffer, sizeof(buffer), format, values[i]);
    text += (i ? " / " : "") + std::string(buffer);
  }
  return text;
}

std::string reduced_text(const Vec3 &f, int dim)
{
  std::ostringstream out;
  out << "(";
  for (int d = 0; d < dim; d++) out << (d ? ", " : "") << f[d];
  out << ")";
  return out.str();
}

void print_form(const Options &opt, const Lattice &lat, const Form &form)
{
  const Analysis a = analysis(opt, lat, form);
  const int grid = opt.grid > 0 ? opt.grid : (lat.dim == 1 ? 256 : lat.dim == 2 ? 64 : 24);
  const ZoneSummary zone = summarise_zone(a, grid);
  const Material &law = a.setup.material;
  const double rule = form.eta > 0.0
      ? stiffest_modulus(law, 0.0, lat.dim, form.eta)
      : stiffest_modulus(law, form.hourglass, lat.dim);
  // velocity Verlet is stable for omega dt < 2; fix csph/dt takes dt = C spacing / sqrt(rule)
  const double critical =
      2.0 * std::sqrt(rule) / (zone.omega_max * rule_spacing(a, opt.flow != 1.0));
  const Vec3 axis = Vec3::Unit(0), diagonal = Vec3(1.0, lat.dim > 1, lat.dim > 2);
  std::printf("| %s | %s | %zu | %.4f | %.4f | %s (lowest at %s) | %.3f | %.3f | %.1f | %.1f |%s\n",
              lat.name.c_str(), form.name.c_str(), a.stencil.sites.size() - 1, zone.omega_max,
              zone.mechanism, joined(zone.branch_min, "%.4f").c_str(),
              reduced_text(zone.weakest_at, lat.dim).c_str(), zone.symbol_max, critical,
              resolution_for(a, axis, 0.01), resolution_for(a, diagonal, 0.01),
              zone.unstable ? " UNSTABLE (negative stiffness)" : "");
}

// phase-speed errors per branch, in %, along an axis at 4, 8 and 16 particles per wavelength
void print_phase_errors(const Options &opt, const Lattice &lat, const Form &form)
{
  const Analysis a = analysis(opt, lat, form);
  std::printf("| %s | %s", lat.name.c_str(), form.name.c_str());
  for (double ppw : {4.0, 8.0, 16.0}) {
    std::vector<double> percent = phase_errors(a, Vec3::Unit(0), ppw);
    for (double &e : percent) e *= 100.0;
    std::printf(" | %s", joined(percent, "%+.2f").c_str());
  }
  std::printf(" |\n");
}

// omega(k) along the usual path of the zone, for plotting (tools/dispersion/plot_dispersion.py)
std::vector<std::pair<std::string, Vec3>> zone_path(const Lattice &lat)
{
  const double pi = M_PI, a = 2.0 * pi / std::sqrt(2.0);    // fcc: 2 pi / cube edge
  if (lat.name == "line") return {{"G", Vec3::Zero()}, {"X", {pi, 0, 0}}};
  if (lat.name == "square")
    return {{"G", Vec3::Zero()}, {"X", {pi, 0, 0}}, {"M", {pi, pi, 0}}, {"G", Vec3::Zero()}};
  if (lat.name == "hexagonal")
    return {{"G", Vec3::Zero()},
            {"M", {0, 2 * pi / std::sqrt(3.0), 0}},
            {"K", {4 * pi / 3, 0, 0}},
            {"G", Vec3::Zero()}};
  if (lat.name == "cubic")
    return {{"G", Vec3::Zero()}, {"X", {pi, 0, 0}},   {"M", {pi, pi, 0}},
            {"G", Vec3::Zero()}, {"R", {pi, pi, pi}}, {"X", {pi, 0, 0}}};
  return {{"G", Vec3::Zero()},          {"X", {a, 0, 0}},    {"W", {a, a / 2, 0}},
          {"L", {a / 2, a / 2, a / 2}}, {"G", Vec3::Zero()}, {"K", {0.75 * a, 0.75 * a, 0}}};
}

void write_path(const Options &opt, const Lattice &lat, const std::vector<Form> &forms)
{
  std::ofstream out(opt.csv + "/dispersion_" + lat.name + ".csv");
  if (!out) fail("cannot write into --csv directory " + opt.csv);
  out << "form,distance,label,kx,ky,kz";
  for (int b = 0; b < lat.dim; b++) out << ",omega" << b;
  out << "\n";
  const auto path = zone_path(lat);
  for (size_t f = 0; f <= forms.size(); f++) {
    // the last pass is the continuum, with the first form's tangent
    const bool continuum = f == forms.size();
    const Analysis a = analysis(opt, lat, forms[continuum ? 0 : f]);
    const std::string name = continuum ? "continuum" : forms[f].name;
    double distance = 0.0;
    for (size_t leg = 0; leg + 1 < path.size(); leg++) {
      const Vec3 from = path[leg].second, to = path[leg + 1].second;
      const int samples = 60;
      for (int s = (leg > 0); s <= samples; s++) {
        const Vec3 k = from + (to - from) * (double(s) / samples);
        const std::string label = s == 0 ? path[leg].first
            : s == samples               ? path[leg + 1].first
                                         : "";
        const std::vector<double> omega = continuum ? a.continuum_at(k) : a.omega_at(k);
        out << name << "," << distance + (to - from).norm() * s / samples << "," << label << ","
            << k[0] << "," << k[1] << "," << k[2];
        for (double w : omega) out << "," << w;
        out << "\n";
      }
      distance += (to - from).norm();
    }
  }
  std::printf("wrote %s/dispersion_%s.csv\n", opt.csv.c_str(), lat.name.c_str());
}

}    // namespace

int main(int argc, char **argv)
{
  const Options opt = parse(argc, argv);
  std::printf("csph_dispersion: kernel %s, support %g spacings, nu %g (1-D: linear volumetric), "
              "state stretch %g plastic flow %g rotation %g deg\n\n",
              opt.kernel == KernelType::CUBIC_SPLINE ? "cubic" : "wendland", opt.support, opt.nu,
              opt.stretch, opt.flow, opt.rotate);
  std::printf(
      "| lattice | form | partners | omega_max | weakest mechanism of TL0 | minimum of each "
      "branch, reduced k >= 1/4 from 0 | max n S/trM | critical Courant of fix csph/dt | ppw for 1 "
      "%% "
      "[100] | ppw for 1 %% diagonal |\n|---|---|---:|---:|---:|---|---:|---:|---:|---:|\n");
  std::vector<Form> forms{{"TL0", 0.0, 0.0}};
  for (double alpha : opt.hourglass) {
    std::ostringstream name;
    name << "TL";
    if (opt.hourglass.size() > 1) name << " alpha " << alpha;
    forms.push_back({name.str(), alpha, 0.0});
  }
  if (opt.eta > 0.0) {
    std::ostringstream name;
    name << "eta " << opt.eta;
    forms.push_back({name.str(), 0.0, opt.eta});
  }
  try {
    for (const std::string &name : opt.lattices) {
      const Lattice lat = lattice_by_name(name);
      for (const Form &form : forms) print_form(opt, lat, form);
      if (!opt.csv.empty()) write_path(opt, lat, forms);
    }
    std::printf("\nPhase-speed error omega_h / omega - 1 in %%, per branch (shear, then "
                "longitudinal), along the first axis\n\n| lattice | form | 4 particles per "
                "wavelength | 8 | 16 |\n|---|---|---|---|---|\n");
    for (const std::string &name : opt.lattices)
      for (const Form &form : forms) print_phase_errors(opt, lattice_by_name(name), form);
  } catch (const std::exception &e) {
    fail(e.what());
  }
  return 0;
}
