/* ----------------------------------------------------------------------
   csph_modes: frequencies of the linearised total Lagrangian CSPH operator on
   the finite bodies of the examples (the 1-D bar, the 2-D plate): the largest,
   hence the Courant number at which fix csph/dt's rule becomes unstable, and
   the lowest, hence the plate's period. LAMMPS-independent.
------------------------------------------------------------------------- */

#include "csph_modes.h"
#include "csph_time_step.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace CSPH;
using namespace CSPH::Dispersion;

namespace {

const char *USAGE =
    "usage: csph_modes bar [N] [--hourglass ALPHA]\n"
    "       csph_modes plate [particles across] [--hourglass ALPHA]\n"
    "       csph_modes plate-series [--hourglass ALPHA]\n"
    "The bodies of examples/bar1d (N particles, held at x = 0) and examples/plate2d\n"
    "(H/dx + 1 particles across, clamped over x <= 0).\n";

[[noreturn]] void fail(const std::string &message)
{
  std::fprintf(stderr, "csph_modes: %s\n%s", message.c_str(), USAGE);
  std::exit(2);
}

// examples/bar1d: L = 1 m, kappa = 2.5e8 Pa, rho = 1000, end volumes halved, x = 0 held
Body bar(int n)
{
  Body body;
  body.dim = 1;
  body.density = 1000.0;
  body.material.kappa = 2.5e8;
  const double spacing = 1.0 / (n - 1);
  body.support = 2.0 * spacing;
  for (int i = 0; i < n; i++) {
    body.position.emplace_back(i * spacing, 0.0, 0.0);
    body.volume.push_back((i == 0 || i == n - 1 ? 0.5 : 1.0) * spacing);
    body.held.push_back(i == 0);
  }
  return body;
}

// examples/plate2d: L = 0.2, H = 0.02, clamped over -L/4 <= x <= 0, E = 2 MPa, nu = 0.3975
Body plate(int across)
{
  Body body;
  body.dim = 2;
  body.density = 1000.0;
  const double young = 2.0e6, nu = 0.3975, length = 0.2, height = 0.02;
  body.material.model = MaterialModel::NEO_HOOKEAN;
  body.material.mu = young / (2.0 * (1.0 + nu));
  body.material.kappa = young / (3.0 * (1.0 - 2.0 * nu));
  const double dx = height / (across - 1);
  body.support = 2.0 * dx;
  const int clamped = int(std::lround(0.25 * length / dx)), along = int(std::lround(length / dx));
  for (int i = -clamped; i <= along; i++)
    for (int j = 0; j < across; j++) {
      body.position.emplace_back(i * dx, (j - 0.5 * (across - 1)) * dx, 0.0);
      body.volume.push_back(dx * dx);
      body.held.push_back(i <= 0);
    }
  return body;
}

// thin-plate theory for the plate of examples/plate2d
double plate_theory_period()
{
  const double young = 2.0e6, nu = 0.3975, rho = 1000.0, height = 0.02, k = 1.875 / 0.2;
  return 2.0 * M_PI /
      std::sqrt(young * height * height * std::pow(k, 4) / (12.0 * rho * (1 - nu * nu)));
}

// T(h) = T* + C h^p through three resolutions: the observed order p (bisection) and T*
std::pair<double, double> richardson(const double h[3], const double T[3])
{
  const double ratio = (T[0] - T[1]) / (T[1] - T[2]);
  auto mismatch = [&](double p) {
    return (std::pow(h[0], p) - std::pow(h[1], p)) / (std::pow(h[1], p) - std::pow(h[2], p)) -
        ratio;
  };
  double low = 0.1, high = 8.0;
  if (mismatch(low) * mismatch(high) > 0.0) return {NAN, NAN};
  for (int it = 0; it < 100; it++) {
    const double mid = 0.5 * (low + high);
    (mismatch(low) * mismatch(mid) <= 0.0 ? high : low) = mid;
  }
  const double p = 0.5 * (low + high);
  const double limit =
      T[2] - (T[1] - T[2]) * std::pow(h[2], p) / (std::pow(h[1], p) - std::pow(h[2], p));
  return {p, limit};
}

// the first-mode period of the plate at 7 to 41 particles across (sparse inverse iteration),
// against thin-plate theory and the Richardson extrapolation of the three finest
void plate_series(double hourglass)
{
  const int sizes[] = {7, 11, 15, 21, 29, 41};
  std::vector<double> periods, spacings;
  std::printf("| particles across | dx | period (s) | vs thin-plate theory |\n"
              "|---:|---:|---:|---:|\n");
  for (int across : sizes) {
    Body body = plate(across);
    body.hourglass = hourglass;
    periods.push_back(2.0 * M_PI / lowest_frequency(body));
    spacings.push_back(0.02 / (across - 1));
    std::printf("| %d | H/%d | %.5f | %+.2f %% |\n", across, across - 1, periods.back(),
                100.0 * (periods.back() / plate_theory_period() - 1.0));
  }
  const int n = int(periods.size());
  const double h[3] = {spacings[n - 3], spacings[n - 2], spacings[n - 1]};
  const double T[3] = {periods[n - 3], periods[n - 2], periods[n - 1]};
  const auto [order, limit] = richardson(h, T);
  std::printf("\nRichardson from H/%d, H/%d, H/%d: observed order %.2f, period %.5f s "
              "(%+.2f %% from thin-plate theory %.5f s)\n",
              sizes[n - 3] - 1, sizes[n - 2] - 1, sizes[n - 1] - 1, order, limit,
              100.0 * (limit / plate_theory_period() - 1.0), plate_theory_period());
  for (int i = 0; i < n; i++)
    std::printf("H/%d: %+.3f %% from the extrapolation\n", sizes[i] - 1,
                100.0 * (periods[i] / limit - 1.0));
}

// velocity Verlet is stable for omega dt < 2; fix csph/dt takes dt = C spacing / sqrt(M / rho)
double critical_courant(const Body &body, double omega_max)
{
  const double spacing = (body.position[1] - body.position[0]).norm();
  const double speed =
      std::sqrt(stiffest_modulus(body.material, body.hourglass, body.dim) / body.density);
  return 2.0 * speed / (omega_max * spacing);
}

}    // namespace

int main(int argc, char **argv)
{
  if (argc < 2) fail("which body?");
  const std::string scene = argv[1];
  if (scene != "bar" && scene != "plate" && scene != "plate-series") fail("unknown body " + scene);
  int size = scene == "bar" ? 40 : 11;
  double hourglass = 0.25;
  for (int i = 2; i < argc; i++) {
    const std::string arg = argv[i];
    if (arg == "--hourglass" && i + 1 < argc) {
      hourglass = std::strtod(argv[++i], nullptr);
      if (!(hourglass >= 0.0)) fail("--hourglass must be non-negative");
    } else {
      size = std::atoi(argv[i]);
      if (size < 3) fail("the size must be an integer of at least 3, got " + arg);
    }
  }
  if (scene == "plate-series") {
    plate_series(hourglass);
    return 0;
  }
  Body body = scene == "bar" ? bar(size) : plate(size);
  body.hourglass = hourglass;
  const std::vector<double> omega = body_frequencies(body);
  std::printf("csph_modes %s %d, hourglass %g: %zu free directions\n", scene.c_str(), size,
              hourglass, omega.size());
  std::printf("largest omega %.6g rad/s, critical Courant of fix csph/dt %.4f\n", omega.back(),
              critical_courant(body, omega.back()));
  if (scene == "bar") {
    // held-free bar: omega_1 = pi c / (2 L), the period 4 L / c of examples/bar1d
    const double c = std::sqrt(body.material.kappa / body.density), theory = 4.0 / c;
    std::printf("first mode: period %.6g s (continuum 4 L / c = %.6g s, %+.3f %%)\n",
                2.0 * M_PI / omega.front(), theory,
                100.0 * (2.0 * M_PI / omega.front() / theory - 1.0));
  }
  if (scene == "plate") {
    const double theory = plate_theory_period();
    std::printf("first mode: period %.5f s (thin-plate theory %.5f s, %+.2f %%)\n",
                2.0 * M_PI / omega.front(), theory,
                100.0 * (2.0 * M_PI / omega.front() / theory - 1.0));
  }
  if (omega.front() < 0.0)
    std::printf("UNSTABLE: negative stiffness, omega^2 = %g\n", -omega.front() * omega.front());
  return 0;
}
