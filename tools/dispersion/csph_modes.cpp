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
  if (scene != "bar" && scene != "plate") fail("unknown body " + scene);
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
    const double young = 2.0e6, nu = 0.3975, rho = 1000.0, height = 0.02, k = 1.875 / 0.2;
    const double theory = 2.0 * M_PI /
        std::sqrt(young * height * height * std::pow(k, 4) / (12.0 * rho * (1 - nu * nu)));
    std::printf("first mode: period %.5f s (thin-plate theory %.5f s, %+.2f %%)\n",
                2.0 * M_PI / omega.front(), theory,
                100.0 * (2.0 * M_PI / omega.front() / theory - 1.0));
  }
  if (omega.front() < 0.0)
    std::printf("UNSTABLE: negative stiffness, omega^2 = %g\n", -omega.front() * omega.front());
  return 0;
}
