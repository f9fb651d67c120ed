// Physics of pair style csph/tlsph through LAMMPS: exact deformation gradients
// for affine motion, equilibrium under uniform stress, momentum conservation,
// forces as the energy gradient, objectivity, partners that survive restart,
// data files and MPI-free state.

#include "csph_test_fixture.h"

#include "fix.h"
#include "update.h"

using namespace CSPHTest;

namespace {

const char *const NEOHOOKEAN = "pair_coeff * * neohookean mu 1.0e5 kappa 1.0e6 support 2.0";

struct AffineCase {
    const char *name;
    int dimension;     // LAMMPS dimension
    int active;        // active directions: 1 = x, 2 = xy, 3 = xyz
    const char *style; // pair_style arguments
};

class AffineMotion : public LammpsFixture, public ::testing::WithParamInterface<AffineCase> {};

} // namespace

// x = A X + c maps every particle, interior, face, edge and corner, to F = A
// exactly
TEST_P(AffineMotion, GivesExactDeformationGradient)
{
    const AffineCase &param = GetParam();
    const int n             = 6;
    make_block(n, param.active >= 2 ? n : 1, param.active >= 3 ? n : 1, 0.2, param.dimension);
    commands({std::string("pair_style csph/tlsph ") + param.style, NEOHOOKEAN});
    run0();
    const Mat3 A = random_deformation(0.3, param.active);
    const Vec3 c(0.3, -0.2, param.active >= 3 ? 0.1 : 0.0);
    set_positions([&](const Vec3 &X) -> Vec3 {
        return A * X + c;
    });
    run0();
    double **state = peratom("F");
    double worst   = 0.0;
    for (int i = 0; i < nlocal(); i++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                worst = std::max(worst, std::abs(state[i][3 * a + b] - A(a, b)));
    EXPECT_LT(worst, 1.0e-12) << "largest |F - A| over " << nlocal() << " particles";
}

INSTANTIATE_TEST_SUITE_P(CSPH, AffineMotion,
                         ::testing::Values(AffineCase{"cubic3d", 3, 3, ""},
                                           AffineCase{"wendland3d", 3, 3, "kernel wendland"},
                                           AffineCase{"cubic2d", 2, 2, ""},
                                           AffineCase{"line1d", 3, 1, "active x"}),
                         [](const auto &info) {
                             return std::string(info.param.name);
                         });

class TLSPH : public LammpsFixture {
protected:
    void perturbed_body(int n = 5, double perturb = 0.2, const char *coeff = NEOHOOKEAN)
    {
        make_block(n, n, n, perturb);
        commands({"pair_style csph/tlsph", coeff});
        run0();
    }
    void random_state(double amplitude)
    {
        auto *atom   = lmp->atom;
        const Mat3 A = random_deformation(0.1);
        for (int i = 0; i < atom->nlocal; i++) {
            const Vec3 x = A * reference(i);
            for (int d = 0; d < 3; d++)
                atom->x[i][d] = x[d] + uniform(-amplitude, amplitude);
        }
    }
    double max_force() const
    {
        double largest = 0.0;
        for (int i = 0; i < nlocal(); i++)
            largest = std::max(largest, force(i).norm());
        return largest;
    }
};

// a uniform stress is in equilibrium: particles whose partners all have
// complete neighbourhoods feel no force, the surface carries the traction
TEST_F(TLSPH, UniformStressLeavesInteriorUnloaded)
{
    const int n = 8;
    make_block(n, n, n, 0.0);
    commands({"pair_style csph/tlsph", NEOHOOKEAN});
    run0();
    const Mat3 A = random_deformation(0.1);
    set_positions([&](const Vec3 &X) -> Vec3 {
        return A * X;
    });
    run0();
    double interior = 0.0;
    int ninterior   = 0;
    for (int i = 0; i < nlocal(); i++) {
        const Vec3 X = reference(i);
        if (X.minCoeff() > 1.5 && X.maxCoeff() < n - 2.5) {
            interior = std::max(interior, force(i).norm());
            ninterior++;
        }
    }
    EXPECT_EQ(ninterior, 64);
    ASSERT_GT(max_force(), 1.0e3);
    EXPECT_LT(interior, 1.0e-10 * max_force());
}

// pair forces are antisymmetric and P F^T is symmetric: no net force, no net
// torque
TEST_F(TLSPH, ConservesLinearAndAngularMomentum)
{
    perturbed_body(6);
    random_state(0.05);
    run0();
    Vec3 total = Vec3::Zero(), torque = Vec3::Zero();
    double scale = 0.0;
    for (int i = 0; i < nlocal(); i++) {
        total += force(i);
        torque += position(i).cross(force(i));
        scale += force(i).norm() * (1.0 + position(i).norm());
    }
    ASSERT_GT(scale, 1.0e3);
    EXPECT_LT(total.norm(), 1.0e-13 * scale);
    EXPECT_LT(torque.norm(), 1.0e-13 * scale);
}

// internal forces are minus the gradient of the discrete strain energy sum_j
// V0_j psi(F_j)
TEST_F(TLSPH, ForcesAreMinusEnergyGradient)
{
    for (const char *coeff :
         {NEOHOOKEAN, "pair_coeff * * linear/volumetric kappa 1.0e6 support 2.0"}) {
        command("clear");
        perturbed_body(5, 0.2, coeff);
        random_state(0.05);
        run0();
        std::vector<Vec3> forces(nlocal());
        for (int i = 0; i < nlocal(); i++)
            forces[i] = force(i);
        const double h = 1.0e-6;
        for (int trial = 0; trial < 12; trial++) {
            const int i        = std::uniform_int_distribution<>(0, nlocal() - 1)(rng);
            const int d        = trial % 3;
            double *xi         = lmp->atom->x[i];
            const double saved = xi[d];
            xi[d]              = saved + h;
            run0();
            const double up = energy();
            xi              = lmp->atom->x[i];
            xi[d]           = saved - h;
            run0();
            const double down     = energy();
            lmp->atom->x[i][d]    = saved;
            const double gradient = (up - down) / (2.0 * h);
            EXPECT_NEAR(-gradient, forces[i][d], 1.0e-6 * (1.0 + std::abs(forces[i][d])))
                << coeff << ", atom " << i << " direction " << d;
        }
    }
}

// a rigid rotation and translation of the reference gives no strain, no stress,
// no force
TEST_F(TLSPH, RigidRotationIsStressFree)
{
    perturbed_body(6);
    const Mat3 R = rotation(0.5, 0.35);
    set_positions([&](const Vec3 &X) -> Vec3 {
        return R * X + Vec3(1.0, 0.5, 0.5);
    });
    run0();
    double **state = peratom("stress energy");
    double stress = 0.0, strain_energy = 0.0;
    for (int i = 0; i < nlocal(); i++) {
        for (int c = 0; c < 6; c++)
            stress = std::max(stress, std::abs(state[i][c]));
        strain_energy += state[i][6];
    }
    EXPECT_LT(stress, 1.0e-9 * 1.0e5);
    EXPECT_LT(std::abs(strain_energy), 1.0e-12 * 1.0e5 * nlocal());
    EXPECT_LT(max_force(), 1.0e-9 * 1.0e5);
}

// partners are fixed in the reference configuration: a stretch far beyond the
// support does not change them, and a restart or a data file carries them on
TEST_F(TLSPH, ReferenceSurvivesLargeStretchRestartAndDataFile)
{
    perturbed_body(5, 0.1);
    command("comm_modify cutoff 8.0");
    Mat3 A  = Mat3::Identity();
    A(0, 0) = 1.8;
    A(1, 2) = 0.4;
    set_positions([&](const Vec3 &X) -> Vec3 {
        return A * X;
    });
    run0();
    const auto check = [&](const char *stage) {
        double **state = peratom("F");
        double worst   = 0.0;
        for (int i = 0; i < nlocal(); i++)
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    worst = std::max(worst, std::abs(state[i][3 * a + b] - A(a, b)));
        EXPECT_LT(worst, 1.0e-12) << stage;
    };
    check("after stretch");
    const std::string base = ::testing::TempDir() + "csph_stretch";
    command("write_restart " + base + ".restart");
    command("write_data " + base + ".data");
    command("clear");
    command("read_restart " + base + ".restart");
    run0();
    check("after read_restart");
    command("clear");
    commands({"units si", "atom_style csph", "boundary f f f", "read_data " + base + ".data",
              "pair_style csph/tlsph", NEOHOOKEAN, "comm_modify cutoff 8.0"});
    run0();
    check("after read_data");
}

// the atom style round-trips volume, reference density and reference position
TEST_F(TLSPH, DataFileKeepsReferenceState)
{
    perturbed_body(3, 0.2);
    command("set atom 5 volume 0.7");
    const std::string file = ::testing::TempDir() + "csph_state.data";
    std::vector<double> mass(nlocal()), volume(nlocal());
    std::vector<Vec3> ref(nlocal());
    for (int i = 0; i < nlocal(); i++) {
        mass[i]   = lmp->atom->rmass[i];
        volume[i] = lmp->atom->vfrac[i];
        ref[i]    = reference(i);
    }
    command("write_data " + file);
    command("clear");
    commands({"units si", "atom_style csph", "boundary f f f", "read_data " + file});
    for (int i = 0; i < nlocal(); i++) {
        const int m    = lmp->atom->map(lmp->atom->tag[i]);
        const int orig = lmp->atom->tag[m] - 1;
        EXPECT_DOUBLE_EQ(lmp->atom->rmass[m], mass[orig]);
        EXPECT_DOUBLE_EQ(lmp->atom->vfrac[m], volume[orig]);
        EXPECT_LT((reference(m) - ref[orig]).norm(), 1.0e-15);
    }
}

// the zero-energy-mode indicator vanishes for affine motion and not for a
// zig-zag field
TEST_F(TLSPH, NonaffineIndicator)
{
    perturbed_body(5, 0.2);
    const Mat3 A = random_deformation(0.2);
    set_positions([&](const Vec3 &X) -> Vec3 {
        return A * X;
    });
    double **state = peratom("nonaffine");
    double largest = 0.0;
    for (int i = 0; i < nlocal(); i++)
        largest = std::max(largest, state[i][0]);
    EXPECT_LT(largest, 1.0e-12);
    set_positions([&](const Vec3 &X) -> Vec3 {
        const long sign = (std::lround(X[0]) + std::lround(X[1]) + std::lround(X[2])) % 2;
        return A * X + Vec3(0.01 * (sign ? 1.0 : -1.0), 0.0, 0.0);
    });
    state           = peratom("nonaffine");
    double smallest = 1.0;
    for (int i = 0; i < nlocal(); i++)
        smallest = std::min(smallest, state[i][0]);
    EXPECT_GT(smallest, 1.0e-3);
}

// a Dirichlet particle held by fix setforce + zero velocity moves exactly like
// one left out of the integrated group; held (inactive) directions of a 1-D
// body stay at rest
TEST_F(TLSPH, DirichletParticlesAndHeldDirections)
{
    std::vector<Vec3> final_positions[2];
    for (int variant = 0; variant < 2; variant++) {
        command("clear");
        make_block(12, 1, 1, 0.0);
        commands({"pair_style csph/tlsph active x",
                  "pair_coeff * * linear/volumetric kappa 1.0e6 support 2.0", "group left id 1",
                  "group rest subtract all left", "region right block 8.5 INF INF INF INF INF",
                  "group right region right", "velocity right set 1.0 0.3 -0.2",
                  "timestep 1.0e-3"});
        if (variant == 0) {
            command("fix move rest csph/integrate");
        } else {
            commands({"fix move all csph/integrate", "fix hold left setforce 0.0 0.0 0.0",
                      "velocity left set 0.0 0.0 0.0"});
        }
        command("run 300 post no");
        for (int i = 0; i < nlocal(); i++)
            final_positions[variant].push_back(position(i));
        for (int i = 0; i < nlocal(); i++) {
            EXPECT_EQ(position(i)[1], reference(i)[1]);
            EXPECT_EQ(position(i)[2], reference(i)[2]);
        }
        const int left = lmp->atom->map(1);
        EXPECT_EQ(position(left)[0], reference(left)[0]);
    }
    double largest = 0.0, moved = 0.0;
    for (int i = 0; i < nlocal(); i++) {
        largest = std::max(largest, (final_positions[0][i] - final_positions[1][i]).norm());
        moved   = std::max(moved, (final_positions[0][i] - reference(i)).norm());
    }
    EXPECT_GT(moved, 0.05);
    EXPECT_EQ(largest, 0.0);
}

// fix csph/dt: C times the shortest partner distance over the P-wave speed
TEST_F(TLSPH, StableTimeStepFromWaveSpeed)
{
    make_block(4, 4, 4, 0.0);
    commands({"pair_style csph/tlsph", NEOHOOKEAN, "fix dt all csph/dt 0.3", "run 0 post no"});
    const double speed = std::sqrt((1.0e6 + 4.0 / 3.0 * 1.0e5) / 1000.0);
    EXPECT_NEAR(lmp->update->dt, 0.3 * 1.0 / speed, 1.0e-12 / speed);
    Mat3 A  = Mat3::Identity();
    A(2, 2) = 0.8;
    set_positions([&](const Vec3 &X) -> Vec3 {
        return A * X;
    });
    command("run 0 post no");
    EXPECT_NEAR(lmp->update->dt, 0.3 * 0.8 / speed, 1.0e-12 / speed);
}

// fix csph/dt on a plastic body: the spacing is the larger of the shortest partner distance and
// the reference spacing V0^(1/3) times the smallest principal stretch of the fitted F, so a pair
// that comes closer than F says (plastic flow, with the hourglass energy limited) does not
// shorten the step; an elastic body keeps the shortest distance
TEST_F(TLSPH, PlasticTimeStepFollowsTheFittedCompression)
{
    const double speed = std::sqrt((1.0e6 + 4.0 / 3.0 * 1.0e5) / 1000.0);
    const auto step = [&](const char *coeff) {
        command("clear");
        make_block(5, 5, 5, 0.0);
        commands({"pair_style csph/tlsph", coeff, "fix dt all csph/dt 0.3", "run 0 post no"});
        Mat3 A  = Mat3::Identity();
        A(2, 2) = 0.8;
        set_positions([&](const Vec3 &X) -> Vec3 {
            return A * X;
        });
        command("run 0 post no");
        const double affine = lmp->update->dt;
        // the centre atom halfway to its lower neighbour
        int centre = -1;
        for (int i = 0; i < nlocal(); i++)
            if ((reference(i) - Vec3(2.0, 2.0, 2.0)).norm() < 1.0e-12) centre = i;
        EXPECT_GE(centre, 0);
        lmp->atom->x[centre][2] -= 0.4;
        command("run 0 post no");
        return std::make_pair(affine, lmp->update->dt);
    };
    const auto elastic = step(NEOHOOKEAN);
    const auto plastic =
        step("pair_coeff * * j2 mu 1.0e5 kappa 1.0e6 yield 1.0e9 hardening 0.0 support 2.0");
    EXPECT_NEAR(elastic.first, 0.3 * 0.8 / speed, 1.0e-12 / speed);
    EXPECT_NEAR(plastic.first, 0.3 * 0.8 / speed, 1.0e-12 / speed);
    EXPECT_NEAR(elastic.second, 0.3 * 0.4 / speed, 1.0e-12 / speed);
    EXPECT_GT(plastic.second, 0.3 * 0.6 / speed);
    EXPECT_LE(plastic.second, 0.3 * 0.8 / speed * (1.0 + 1.0e-12));
}

// new pair settings or coefficients after the first run rebuild partners and
// weights
TEST_F(TLSPH, ChangedSettingsRebuildPartners)
{
    perturbed_body(5, 0.1);
    random_state(0.05);
    run0();
    const std::vector<Vec3> cubic = [&] {
        std::vector<Vec3> all;
        for (int i = 0; i < nlocal(); i++)
            all.push_back(force(i));
        return all;
    }();
    const auto largest_change = [&] {
        run0();
        double change = 0.0;
        for (int i = 0; i < nlocal(); i++)
            change = std::max(change, (force(i) - cubic[i]).norm());
        return change / max_force();
    };
    command("pair_style csph/tlsph kernel wendland"); // settings alone
    EXPECT_GT(largest_change(), 1.0e-3);
    command("pair_style csph/tlsph");
    EXPECT_LT(largest_change(), 1.0e-12);
    double **state      = peratom("partners");
    const double before = state[0][0];
    command("pair_coeff * * neohookean mu 1.0e5 kappa 1.0e6 support 2.5"); // coefficients
    state = peratom("partners");
    EXPECT_GT(state[0][0], before);
}

// the hourglass energy vanishes for every affine motion and only adds to
// non-affine states
TEST_F(TLSPH, HourglassEnergyVanishesForAffineMotion)
{
    double energies[2][2]; // [hourglass 0, 2][affine, perturbed]
    for (int strong = 0; strong < 2; strong++) {
        command("clear");
        rng.seed(7);
        make_block(5, 5, 5, 0.2);
        commands(
            {strong ? "pair_style csph/tlsph hourglass 2" : "pair_style csph/tlsph hourglass 0",
             NEOHOOKEAN});
        run0();
        const Mat3 A = random_deformation(0.2);
        set_positions([&](const Vec3 &X) -> Vec3 {
            return A * X + Vec3(0.1, 0.2, 0.3);
        });
        run0();
        energies[strong][0] = energy();
        random_state(0.05);
        run0();
        energies[strong][1] = energy();
    }
    EXPECT_NEAR(energies[1][0], energies[0][0], 1.0e-12 * energies[0][0]);
    EXPECT_GT(energies[1][1], energies[0][1] * (1.0 + 1.0e-3));
}

// the weakest zero-energy mode of a square or cubic lattice, u = e (-1)^X along
// any direction, has no stiffness without hourglass control and f = -4 alpha G
// V u / spacing^2 with it, in 2-D and 3-D alike (the normalisation by tr M /
// dimensions)
TEST_F(TLSPH, HourglassModeStiffnessIsDimensionIndependent)
{
    const double mu = 1.0e5, amplitude = 1.0e-4;
    for (const int dimension : {2, 3})
        for (const double alpha : {0.0, 0.25, 0.8}) {
            command("clear");
            make_block(8, 8, dimension == 3 ? 8 : 1, 0.0, dimension);
            commands({fmt::format("pair_style csph/tlsph hourglass {}", alpha), NEOHOOKEAN});
            run0();
            const Vec3 direction = Vec3(0.6, 0.8, 0.0);
            set_positions([&](const Vec3 &X) -> Vec3 {
                return X + ((std::lround(X[0]) % 2) ? -amplitude : amplitude) * direction;
            });
            run0();
            const double predicted = 4.0 * alpha * mu * amplitude;
            int checked            = 0;
            for (int i = 0; i < nlocal(); i++) {
                const Vec3 X        = reference(i);
                const bool interior = X[0] > 1.5 && X[0] < 5.5 && X[1] > 1.5 && X[1] < 5.5 &&
                                      (dimension == 2 || (X[2] > 1.5 && X[2] < 5.5));
                if (!interior) continue;
                const double sign = (std::lround(X[0]) % 2) ? -1.0 : 1.0;
                EXPECT_LT((force(i) + sign * predicted * direction).norm(), 1.0e-9 * mu * amplitude)
                    << dimension << "-D, alpha " << alpha << ", X = " << X.transpose();
                checked++;
            }
            EXPECT_EQ(checked, dimension == 3 ? 64 : 16);
        }
}

// fix csph/dt includes the hourglass stiffness: the modulus max(K + 4G/3, 6
// alpha G) in 3-D
TEST_F(TLSPH, StableTimeStepIncludesHourglassStiffness)
{
    for (const double alpha : {0.25, 4.0}) {
        command("clear");
        make_block(4, 4, 4, 0.0);
        commands({fmt::format("pair_style csph/tlsph hourglass {}", alpha), NEOHOOKEAN,
                  "fix dt all csph/dt 0.3", "run 0 post no"});
        const double modulus = std::max(1.0e6 + 4.0 / 3.0 * 1.0e5, 6.0 * alpha * 1.0e5);
        const double speed   = std::sqrt(modulus / 1000.0);
        EXPECT_NEAR(lmp->update->dt, 0.3 / speed, 1.0e-12 / speed) << "alpha " << alpha;
    }
}

// J2 plasticity through the pair style: under an affine radial path (uniaxial strain in
// steps, one force evaluation each, every particle's F exact) each particle's equivalent
// plastic strain is the closed form of the return map, the stress lies on the yield surface,
// the plastic work is positive, and the state survives a restart and further loading
TEST_F(TLSPH, PlasticBlockFollowsTheReturnMapThroughRestart)
{
    const char *const J2 =
        "pair_coeff * * j2 mu 1.0e5 kappa 1.0e6 yield 2.0e3 hardening 1.0e4 support 2.0";
    const double shear = 1.0e5, yield = 2.0e3, hardening = 1.0e4;
    const auto expected = [&](double e) {
        const double excess = 2.0 * shear * e * std::sqrt(2.0 / 3.0) - std::sqrt(2.0 / 3.0) * yield;
        return excess > 0.0 ? std::sqrt(2.0 / 3.0) * excess / (2.0 * shear + 2.0 * hardening / 3.0)
                            : 0.0;
    };
    make_block(5, 5, 5, 0.2);
    commands({"pair_style csph/tlsph", J2, "comm_modify cutoff 8.0"});
    run0();
    const auto stretch = [&](double e) {
        Mat3 A  = Mat3::Identity();
        A(0, 0) = std::exp(e);
        set_positions([&](const Vec3 &X) -> Vec3 {
            return A * X;
        });
        run0();
    };
    const auto check = [&](double e, const char *stage) {
        double **state   = peratom("plastic_strain plastic_work stress");
        double worst     = 0.0;
        double surface   = 0.0;
        double least_work = HUGE_VAL;
        for (int i = 0; i < nlocal(); i++) {
            worst           = std::max(worst, std::abs(state[i][0] - expected(e)));
            least_work      = std::min(least_work, state[i][1]);
            // sigma = diag(s_xx, s_yy, s_yy): J |dev sigma| = sqrt(2/3) J |s_xx - s_yy|
            const double J  = std::exp(e);
            const double dev = std::sqrt(2.0 / 3.0) * J * std::abs(state[i][2] - state[i][3]);
            surface = std::max(surface, std::abs(dev - std::sqrt(2.0 / 3.0) *
                                                           (yield + hardening * state[i][0])));
        }
        EXPECT_LT(worst, 1.0e-10) << stage;
        EXPECT_LT(surface, 1.0e-6 * yield) << stage;
        EXPECT_GT(least_work, 0.0) << stage;
    };
    for (int step = 1; step <= 10; step++) stretch(0.005 * step);
    ASSERT_GT(expected(0.05), 0.01);
    check(0.05, "after loading");
    const std::string base = ::testing::TempDir() + "csph_plastic";
    command("write_restart " + base + ".restart");
    command("clear");
    command("read_restart " + base + ".restart");
    command("comm_modify cutoff 8.0");
    run0();
    check(0.05, "after read_restart");
    for (int step = 11; step <= 14; step++) stretch(0.005 * step);
    check(0.07, "after loading on");
}
