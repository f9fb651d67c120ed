// Physics of pair style csph/ulsph through LAMMPS: without updates it is the total Lagrangian
// form; deformation gradients stay exact for affine motion across reference updates (standard
// and stabilised); forces are minus the energy gradient between updates; the zig-zag mode has
// no stiffness without stabilisation and the predicted stiffness with it.

#include "csph_test_fixture.h"


using namespace CSPHTest;

namespace {

const char *const NEOHOOKEAN = "pair_coeff * * neohookean mu 1.0e5 kappa 1.0e6 support 2.0";

class ULSPH : public LammpsFixture {
 protected:
    std::vector<Vec3> forces() const
    {
        std::vector<Vec3> all(nlocal());
        for (int i = 0; i < nlocal(); i++) all[i] = force(i);
        return all;
    }
    double largest_deviation(const Mat3 &expected)
    {
        double **state = peratom("F");
        double worst   = 0.0;
        for (int i = 0; i < nlocal(); i++)
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    worst = std::max(worst, std::abs(state[i][3 * a + b] - expected(a, b)));
        return worst;
    }
};

} // namespace

// with no reference updates the updated Lagrangian form is the total Lagrangian one
TEST_F(ULSPH, WithoutUpdatesEqualsTotalLagrangian)
{
    std::vector<Vec3> reference_forces;
    for (const char *style : {"csph/tlsph", "csph/ulsph update 0"}) {
        command("clear");
        rng.seed(99);
        make_block(5, 5, 5, 0.2);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        const Mat3 A = random_deformation(0.1);
        set_positions([&](const Vec3 &X) -> Vec3 { return A * X; });
        for (int i = 0; i < nlocal(); i++)
            for (int d = 0; d < 3; d++) lmp->atom->x[i][d] += uniform(-0.03, 0.03);
        run0();
        if (reference_forces.empty()) {
            reference_forces = forces();
            continue;
        }
        double worst = 0.0, scale = 0.0;
        for (int i = 0; i < nlocal(); i++) {
            worst = std::max(worst, (force(i) - reference_forces[i]).norm());
            scale = std::max(scale, reference_forces[i].norm());
        }
        EXPECT_LT(worst, 1.0e-12 * scale);
    }
}

// F = f F_r stays exact for affine motion through several reference updates, at every particle
TEST_F(ULSPH, AffineMotionStaysExactAcrossUpdates)
{
    for (const char *style : {"csph/ulsph adaptive 1e-9", "csph/ulsph adaptive 1e-9 eta 0.3"}) {
        command("clear");
        make_block(6, 6, 6, 0.2);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        Mat3 total = Mat3::Identity();
        for (int stage = 0; stage < 3; stage++) {
            const Mat3 step = random_deformation(0.08);
            total           = step * total;
            set_positions([&](const Vec3 &X) -> Vec3 { return total * X; });
            // the first evaluation sees f = step and flags an update, the second performs it
            EXPECT_LT(largest_deviation(total), 1.0e-11) << style << ", stage " << stage;
            EXPECT_LT(largest_deviation(total), 1.0e-11) << style << ", after update " << stage;
        }
    }
}

// an update re-finds partners within the support in the current configuration
TEST_F(ULSPH, UpdateRebuildsPartnersInCurrentConfiguration)
{
    make_block(7, 7, 7, 0.0);
    commands({"pair_style csph/ulsph adaptive 1e-9", NEOHOOKEAN, "run 0 post no"});
    const int centre = lmp->atom->map(1 + 3 + 7 * 3 + 49 * 3);
    ASSERT_GE(centre, 0);
    EXPECT_EQ(peratom("F J partners")[centre][10], 26.0);
    Mat3 A = Mat3::Identity();
    A(0, 0) = 1.5;
    set_positions([&](const Vec3 &X) -> Vec3 { return A * X; });
    EXPECT_EQ(peratom("F J partners")[centre][10], 26.0);    // update flagged, not yet done
    double **state = peratom("F J partners");                  // run 0 with the update
    EXPECT_EQ(state[centre][10], 18.0);    // 8 in its layer, 5 in each neighbouring layer
    EXPECT_NEAR(state[centre][0], 1.5, 1.0e-12);
    EXPECT_NEAR(state[centre][9], 1.5, 1.0e-12);
}

// scale_support shrinks the support of a compressed particle with J^(1/3) at an update
TEST_F(ULSPH, ScaledSupportFollowsCompression)
{
    for (const auto &[style, expected] :
         {std::make_pair("csph/ulsph adaptive 1e-9", 44.0),
          std::make_pair("csph/ulsph adaptive 1e-9 scale_support yes", 36.0)}) {
        command("clear");
        make_block(9, 7, 7, 0.0);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        const int centre = lmp->atom->map(1 + 3 + 7 * 3 + 49 * 4);
        Mat3 A  = Mat3::Identity();
        A(0, 0) = 0.7;
        set_positions([&](const Vec3 &X) -> Vec3 { return A * X; });
        peratom("F J partners");                                    // flags the update
        EXPECT_EQ(peratom("F J partners")[centre][10], expected) << style;    // performs it
    }
}

// between updates the forces are minus the gradient of sum_j V0_j psi(f_j F_r,j)
TEST_F(ULSPH, ForcesAreMinusEnergyGradientBetweenUpdates)
{
    for (const char *style : {"csph/ulsph adaptive 0.05 update 0",
                              "csph/ulsph adaptive 0.05 update 0 eta 0.3"}) {
        command("clear");
        make_block(5, 5, 5, 0.2);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        const Mat3 A = random_deformation(0.15);
        set_positions([&](const Vec3 &X) -> Vec3 { return A * X; });
        run0();
        run0();    // reference update into x = A X, F_r = A
        for (int i = 0; i < nlocal(); i++)
            for (int d = 0; d < 3; d++) lmp->atom->x[i][d] += uniform(-0.004, 0.004);
        run0();
        const std::vector<Vec3> exact = forces();
        const double h = 1.0e-6;
        for (int trial = 0; trial < 12; trial++) {
            const int i       = std::uniform_int_distribution<>(0, nlocal() - 1)(rng);
            const int d       = trial % 3;
            const double save = lmp->atom->x[i][d];
            lmp->atom->x[i][d] = save + h;
            run0();
            const double up    = energy();
            lmp->atom->x[i][d] = save - h;
            run0();
            const double down  = energy();
            lmp->atom->x[i][d] = save;
            EXPECT_NEAR(-(up - down) / (2.0 * h), exact[i][d], 1.0e-6 * (1.0 + std::abs(exact[i][d])))
                << style << ", atom " << i << " direction " << d;
        }
    }
}

// the zig-zag mode u_i = e (-1)^i of a uniform 1-D row: no restoring force without
// stabilisation, f_i = -16 eta^2 kappa A u_i / spacing with it (omega = 4 eta c / spacing)
TEST_F(ULSPH, ZigZagModeStiffness)
{
    const double kappa = 1.0e6, amplitude = 1.0e-4;
    for (const double eta : {0.0, 0.3}) {
        command("clear");
        make_block(16, 1, 1, 0.0);
        commands({fmt::format("pair_style csph/ulsph active x update 0 eta {}", eta),
                  fmt::format("pair_coeff * * linear/volumetric kappa {} support 2.0", kappa),
                  "run 0 post no"});
        set_positions([&](const Vec3 &X) -> Vec3 {
            const int i = int(std::lround(X[0]));
            return X + Vec3(amplitude * ((i % 2) ? -1.0 : 1.0), 0.0, 0.0);
        });
        run0();
        const double predicted = 16.0 * eta * eta * kappa * amplitude;    // spacing 1, volume 1
        for (int i = 0; i < nlocal(); i++) {
            const double X = reference(i)[0];
            if (X < 4.5 || X > 10.5) continue;    // away from the ends
            const double u = position(i)[0] - X;
            if (eta == 0.0) {
                EXPECT_LT(std::abs(force(i)[0]), 1.0e-9 * kappa * amplitude) << "X = " << X;
            } else {
                EXPECT_NEAR(force(i)[0], -predicted * (u > 0 ? 1.0 : -1.0), 1.0e-6 * predicted)
                    << "X = " << X;
            }
        }
    }
}
