// Physics of pair style csph/ulsph through LAMMPS. Default (gradient direct):
// without updates it is the total Lagrangian form; rebuilt rows keep F exact
// for affine motion and find their partners in the current configuration, only
// where the stencil is distorted; forces are minus the energy gradient between
// updates; rotating bodies stay stress free. The paper's incremental form: the
// same properties, and the zig-zag stiffness of its eta stabilisation. Every
// test that relies on an update asserts that one took place.

#include "csph_test_fixture.h"

#include "pair_csph.h"
#include "update.h"
#include "utils.h"

using namespace CSPHTest;

namespace {

const char *const NEOHOOKEAN = "pair_coeff * * neohookean mu 1.0e5 kappa 1.0e6 support 2.0";

class ULSPH : public LammpsFixture {
protected:
    std::vector<Vec3> forces() const
    {
        std::vector<Vec3> all(nlocal());
        for (int i = 0; i < nlocal(); i++)
            all[i] = force(i);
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
    // counters of pair csph/ulsph since it was created
    double counter(const char *name)
    {
        int dim       = -1;
        auto *counted = static_cast<double *>(lmp->force->pair->extract(name, dim));
        EXPECT_NE(counted, nullptr) << name;
        return counted ? *counted : -1.0;
    }
    // one step without time integration: a reference update is due at step 1 with
    // update 1
    void step() { command("run 1 post no"); }
    // the settings of the pair style, as a pair_style line gives them
    std::string settings() const
    {
        auto *pair = dynamic_cast<LAMMPS_NS::PairCSPH *>(lmp->force->pair);
        EXPECT_NE(pair, nullptr);
        return pair ? pair->settings_text() : "";
    }
    void rotate_through_updates(const std::string &style);
    int partners_of(int id)
    {
        const int i = lmp->atom->map(id);
        EXPECT_GE(i, 0);
        return int(peratom("F J partners")[i][10]);
    }
};

} // namespace

// with no reference updates the updated Lagrangian forms are the total
// Lagrangian one
TEST_F(ULSPH, WithoutUpdatesEqualsTotalLagrangian)
{
    for (const char *hourglass : {"", "hourglass 0"}) {
        std::vector<Vec3> reference_forces;
        for (const std::string style :
             {"csph/tlsph", "csph/ulsph update 0", "csph/ulsph update 0 gradient incremental"}) {
            command("clear");
            rng.seed(99);
            make_block(5, 5, 5, 0.2);
            // the styles' cutoffs differ, and with them the order in which LAMMPS sorts the
            // atoms: keep the order, so that the same random displacements meet the same atoms
            commands({"atom_modify sort 0 0.0", "pair_style " + style + " " + hourglass, NEOHOOKEAN,
                      "run 0 post no"});
            const Mat3 A = random_deformation(0.1);
            set_positions([&](const Vec3 &X) -> Vec3 {
                return A * X;
            });
            shake_positions(0.03);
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
            EXPECT_LT(worst, 1.0e-12 * scale) << style << " " << hourglass;
        }
    }
}

// F stays exact for affine motion through several reference updates, at every
// particle
TEST_F(ULSPH, AffineMotionStaysExactAcrossUpdates)
{
    for (const char *style : {"csph/ulsph update 1 gradient direct distortion 0",
                              "csph/ulsph update 1 gradient incremental",
                              "csph/ulsph update 1 gradient incremental eta 0.3",
                              "csph/ulsph update 1 gradient convected"}) {
        command("clear");
        make_block(6, 6, 6, 0.2);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        const double before = counter("rebuilt_rows");
        Mat3 total          = Mat3::Identity();
        for (int stage = 0; stage < 3; stage++) {
            total = random_deformation(0.08) * total;
            set_positions([&](const Vec3 &X) -> Vec3 {
                return total * X;
            });
            step(); // the update at this step rebuilds every row in x = total X
            EXPECT_LT(largest_deviation(total), 1.0e-11) << style << ", after update " << stage;
        }
        EXPECT_EQ(counter("rebuilt_rows") - before, 3.0 * nlocal()) << style;
    }
}

// an update finds partners within the support in the current configuration (26
// of the simple cubic lattice; 8 in its layer and 5 in each neighbouring one
// after a stretch of 1.5)
TEST_F(ULSPH, UpdateRebuildsPartnersInCurrentConfiguration)
{
    for (const char *style : {"csph/ulsph update 1 gradient direct distortion 0.3",
                              "csph/ulsph update 1 gradient incremental"}) {
        command("clear");
        make_block(7, 7, 7, 0.0);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        const int centre = 1 + 3 + 7 * 3 + 49 * 3;
        EXPECT_EQ(partners_of(centre), 26) << style;
        Mat3 A  = Mat3::Identity();
        A(0, 0) = 1.5; // ln 1.5 = 0.41 > 0.3
        set_positions([&](const Vec3 &X) -> Vec3 {
            return A * X;
        });
        step();
        EXPECT_EQ(partners_of(centre), 18) << style;
        EXPECT_LT(largest_deviation(A), 1.0e-12) << style;
    }
}

// the direct form rebuilds only the rows whose stencil stretched past the
// distortion threshold
TEST_F(ULSPH, DirectFormRebuildsDistortedStencilsOnly)
{
    make_block(7, 7, 7, 0.0);
    commands({"pair_style csph/ulsph update 1 gradient direct distortion 0.2", NEOHOOKEAN,
              "run 0 post no"});
    const int centre = 1 + 3 + 7 * 3 + 49 * 3;
    Mat3 A           = Mat3::Identity();
    A(0, 0)          = 1.15; // ln 1.15 = 0.14: below the threshold
    set_positions([&](const Vec3 &X) -> Vec3 {
        return A * X;
    });
    step();
    EXPECT_EQ(counter("rebuilt_rows"), 0.0);
    // stretch the half x > 3 to 1.5 (ln 1.5 = 0.41): the rows there are rebuilt
    set_positions([&](const Vec3 &X) -> Vec3 {
        return Vec3(X[0] <= 3.0 ? X[0] : 3.0 + 1.5 * (X[0] - 3.0), X[1], X[2]);
    });
    command("run 1 post no");
    const double rebuilt = counter("rebuilt_rows");
    EXPECT_GE(rebuilt, 3.0 * 49);
    EXPECT_LE(rebuilt, 4.0 * 49);
    EXPECT_EQ(partners_of(centre - 2), 26); // X = (1, 3, 3), not stretched
    EXPECT_EQ(partners_of(centre + 2), 18); // X = (5, 3, 3), stretched in x
}

// a rebuilt row with more partners than any before widens the store in place
// mid-build: the rows kept and those rebuilt before it stay intact, so F stays
// exact on both sides of a squeezed half
TEST_F(ULSPH, WiderRowsKeepTheOtherRows)
{
    make_block(11, 7, 7, 0.0);
    commands({"pair_style csph/ulsph update 1 gradient direct distortion 0.2", NEOHOOKEAN,
              "run 0 post no"});
    Mat3 squeezed  = Mat3::Identity();
    squeezed(0, 0) = 0.7; // |ln 0.7| = 0.36 > 0.2
    set_positions([&](const Vec3 &X) -> Vec3 {
        return Vec3(X[0] <= 5.0 ? X[0] : 5.0 + 0.7 * (X[0] - 5.0), X[1], X[2]);
    });
    command("run 1 post no");
    EXPECT_GT(counter("rebuilt_rows"), 0.0);
    double **state = peratom("F J partners");
    int plain = 0, widened = 0;
    for (int i = 0; i < nlocal(); i++) {
        const Vec3 X = reference(i);
        // stencils that lie wholly on one side of X = 5
        const bool left = X[0] <= 2.5, right = X[0] >= 8.5;
        if (!left && !right) continue;
        const Mat3 expected = left ? Mat3(Mat3::Identity()) : squeezed;
        double worst        = 0.0;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                worst = std::max(worst, std::abs(state[i][3 * a + b] - expected(a, b)));
        EXPECT_LT(worst, 1.0e-12) << "atom at X = " << X.transpose();
        const bool interior = X[1] >= 2.0 && X[1] <= 4.0 && X[2] >= 2.0 && X[2] <= 4.0;
        if (interior && left && X[0] >= 1.0) plain += int(state[i][10]) == 26;
        if (interior && right && X[0] <= 9.5) widened += int(state[i][10]) > 26;
    }
    EXPECT_EQ(plain, 2 * 9);
    EXPECT_EQ(widened, 9);
}

// between updates the forces are minus the gradient of the energy (strain and
// hourglass)
TEST_F(ULSPH, ForcesAreMinusEnergyGradientBetweenUpdates)
{
    for (const char *style : {"csph/ulsph update 1 gradient direct distortion 0",
                              "csph/ulsph update 1 gradient incremental",
                              "csph/ulsph update 1 gradient incremental eta 0.3",
                              "csph/ulsph update 1 gradient convected"}) {
        command("clear");
        make_block(5, 5, 5, 0.2);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        const Mat3 A = random_deformation(0.15);
        set_positions([&](const Vec3 &X) -> Vec3 {
            return A * X;
        });
        step(); // reference update into x = A X
        ASSERT_EQ(counter("reference_updates"), 1.0) << style;
        ASSERT_EQ(counter("rebuilt_rows"), double(nlocal())) << style;
        shake_positions(0.004);
        run0();
        const std::vector<Vec3> exact = forces();
        const double h                = 1.0e-6;
        for (int trial = 0; trial < 12; trial++) {
            const int i        = std::uniform_int_distribution<>(0, nlocal() - 1)(rng);
            const int d        = trial % 3;
            const double save  = lmp->atom->x[i][d];
            lmp->atom->x[i][d] = save + h;
            run0();
            const double up    = energy();
            lmp->atom->x[i][d] = save - h;
            run0();
            const double down  = energy();
            lmp->atom->x[i][d] = save;
            EXPECT_NEAR(-(up - down) / (2.0 * h), exact[i][d],
                        1.0e-6 * (1.0 + std::abs(exact[i][d])))
                << style << ", atom " << i << " direction " << d;
        }
        EXPECT_EQ(counter("reference_updates"), 1.0) << style; // run 0 updates nothing
    }
}

// a rigidly rotated body, its rows rebuilt at every update, stays free of
// stress and force
TEST_F(ULSPH, RotationThroughUpdatesStaysStressFree)
{
    for (const char *style : {"csph/ulsph update 1 gradient direct distortion 0",
                              "csph/ulsph update 1 gradient convected"}) {
        command("clear");
        rotate_through_updates(style);
    }
}

void ULSPH::rotate_through_updates(const std::string &style)
{
    make_block(5, 5, 5, 0.2);
    commands({"pair_style " + style, NEOHOOKEAN, "run 0 post no"});
    for (int stage = 1; stage <= 4; stage++) {
        const Mat3 R = rotation(0.4 * stage, 0.3 * stage);
        set_positions([&](const Vec3 &X) -> Vec3 {
            return R * X + Vec3(0.5, -0.2, 0.1);
        });
        step();
        double largest = 0.0;
        for (int i = 0; i < nlocal(); i++)
            largest = std::max(largest, force(i).norm());
        EXPECT_LT(largest, 1.0e-9 * 1.0e5) << style << ", stage " << stage;
        EXPECT_LT(std::abs(energy()), 1.0e-12 * 1.0e5 * nlocal()) << style << ", stage " << stage;
    }
    EXPECT_EQ(counter("rebuilt_rows"), 4.0 * nlocal()) << style;
}

// scale_support shrinks the support of a compressed particle with J^(1/3) at an
// update
TEST_F(ULSPH, ScaledSupportFollowsCompression)
{
    for (const auto &[style, expected] :
         {std::make_pair("csph/ulsph update 1 gradient incremental", 44),
          std::make_pair("csph/ulsph update 1 gradient incremental scale_support yes", 36)}) {
        command("clear");
        make_block(9, 7, 7, 0.0);
        commands({std::string("pair_style ") + style, NEOHOOKEAN, "run 0 post no"});
        Mat3 A  = Mat3::Identity();
        A(0, 0) = 0.7;
        set_positions([&](const Vec3 &X) -> Vec3 {
            return A * X;
        });
        step();
        EXPECT_EQ(partners_of(1 + 3 + 7 * 3 + 49 * 4), expected) << style;
    }
}

// the zig-zag mode u_i = e (-1)^i of a uniform 1-D row: no restoring force
// without stabilisation, f_i = -16 eta^2 kappa A u_i / spacing with the paper's
// (omega = 4 eta c / spacing) and f_i = -4 alpha kappa A u_i / spacing with the
// hourglass energy (omega = 2 sqrt(alpha) c / spacing), in both forms
TEST_F(ULSPH, ZigZagModeStiffness)
{
    const double kappa = 1.0e6, amplitude = 1.0e-4;
    struct Case {
        std::string style;
        double stiffness;
    };
    for (const Case &c : {Case{"csph/ulsph update 0 gradient incremental hourglass 0", 0.0},
                          Case{"csph/ulsph update 0 gradient incremental eta 0.3", 16 * 0.09},
                          Case{"csph/ulsph update 0 hourglass 0.25", 4 * 0.25},
                          Case{"csph/tlsph hourglass 0.7", 4 * 0.7}}) {
        command("clear");
        make_block(16, 1, 1, 0.0);
        commands({"pair_style " + c.style + " active x",
                  fmt::format("pair_coeff * * linear/volumetric kappa {} support 2.0", kappa),
                  "run 0 post no"});
        set_positions([&](const Vec3 &X) -> Vec3 {
            const int i = int(std::lround(X[0]));
            return X + Vec3(amplitude * ((i % 2) ? -1.0 : 1.0), 0.0, 0.0);
        });
        run0();
        const double predicted = c.stiffness * kappa * amplitude; // spacing 1, volume 1
        for (int i = 0; i < nlocal(); i++) {
            const double X = reference(i)[0];
            if (X < 4.5 || X > 10.5) continue; // away from the ends
            const double u = position(i)[0] - X;
            EXPECT_NEAR(force(i)[0], -predicted * (u > 0 ? 1.0 : -1.0),
                        1.0e-6 * (predicted + 1.0e-3 * kappa * amplitude))
                << c.style << ", X = " << X;
        }
    }
}

// every keyword of both pair styles, each away from its default, comes back
// from a restart file with the value given: the settings after read_restart
// equal those after pair_style, and name every keyword of the pair_style line
TEST_F(ULSPH, EveryKeywordSurvivesRestart)
{
    const std::vector<std::string> styles = {
        "csph/tlsph kernel wendland active x hourglass 0.4 hourglass/yield 0.0417",
        "csph/ulsph kernel wendland active x hourglass 0.4 hourglass/yield 0.0417 update 7 "
        "gradient direct distortion 0.2",
        "csph/ulsph kernel wendland active x hourglass 0 hourglass/yield 0.0417 update 7 "
        "gradient incremental adaptive 0.01 eta 0.2 hscale 1.5 hframe local scale_support yes",
        "csph/ulsph kernel wendland active x hourglass 0.4 hourglass/yield 0.0417 update 7 "
        "gradient convected reweight 0.2"};
    const std::string file = ::testing::TempDir() + "csph_settings.restart";
    for (const std::string &style : styles) {
        command("clear");
        make_block(6, 1, 1, 0.0);
        commands({"pair_style " + style, NEOHOOKEAN, "run 0 post no"});
        const std::string given              = settings();
        const std::vector<std::string> words = LAMMPS_NS::utils::split_words(style);
        for (size_t w = 1; w + 1 < words.size(); w += 2)
            EXPECT_NE(given.find(words[w] + " " + words[w + 1]), std::string::npos)
                << words[w] << " in " << given;
        command("write_restart " + file);
        command("clear");
        command("read_restart " + file);
        EXPECT_EQ(settings(), given) << style;
        run0();
        EXPECT_EQ(settings(), given) << style << ", after a run";
    }
}

// the convected form: while the partners stay, a rebuild keeps their weights and carries their
// rest offsets, so that the forces after any number of rebuilds are those of csph/tlsph to
// round-off, also for a non-affine deformation (a stretch of 5 to 7 % with a shear and noise:
// the lattice neighbours at twice the spacing, outside the support, stay outside)
TEST_F(ULSPH, ConvectedEqualsTotalLagrangianWhilePartnersStay)
{
    std::vector<Vec3> reference;
    for (const std::string style : {"csph/tlsph", "csph/ulsph update 1 gradient convected"}) {
        command("clear");
        rng.seed(7);
        make_block(6, 6, 6, 0.0);
        // the same atom order for both styles (see WithoutUpdatesEqualsTotalLagrangian)
        commands({"atom_modify sort 0 0.0", "pair_style " + style, NEOHOOKEAN, "run 0 post no"});
        for (int stage = 1; stage <= 3; stage++) {
            Mat3 A  = (1.04 + 0.01 * stage) * Mat3::Identity();
            A(0, 1) = 0.02 * stage;
            set_positions([&](const Vec3 &X) -> Vec3 {
                return A * X;
            });
            shake_positions(0.01);
            step();
        }
        if (reference.empty()) {
            reference = forces();
            continue;
        }
        EXPECT_EQ(counter("rebuilt_rows"), 3.0 * nlocal());
        double worst = 0.0, scale = 0.0;
        for (int i = 0; i < nlocal(); i++) {
            worst = std::max(worst, (force(i) - reference[i]).norm());
            scale = std::max(scale, reference[i].norm());
        }
        EXPECT_LT(worst, 1.0e-9 * scale);
    }
}

// a rebuild of the convected form leaves the strain energy and the stress of every particle
// as they were, also when partners come and go and the material flows plastically
TEST_F(ULSPH, ConvectedRebuildKeepsStrainEnergyAndStress)
{
    for (const char *material : {NEOHOOKEAN, "pair_coeff * * j2 mu 1.0e5 kappa 1.0e6 yield "
                                             "3000.0 hardening 1.0e4 support 2.0"}) {
        command("clear");
        rng.seed(21);
        make_block(6, 6, 6, 0.1);
        commands({"pair_style csph/ulsph update 2 gradient convected", material, "run 0 post no"});
        // a shear of 0.3 and a squeeze: partners join and leave, the J2 block yields
        set_positions([&](const Vec3 &X) -> Vec3 {
            return Vec3(X[0] + 0.3 * X[1], X[1], 0.8 * X[2]);
        });
        shake_positions(0.05);
        step(); // step 1: no update, the state of this step
        double **before = peratom("energy stress");
        std::vector<std::vector<double>> saved(nlocal(), std::vector<double>(7));
        for (int i = 0; i < nlocal(); i++)
            for (int c = 0; c < 7; c++)
                saved[i][c] = before[i][c];
        const double updates = counter("reference_updates");
        step(); // step 2: the update rebuilds every row at the same positions
        EXPECT_EQ(counter("reference_updates"), updates + 1.0);
        double **after      = peratom("energy stress");
        double worst_energy = 0.0, worst_stress = 0.0, scale = 0.0;
        for (int i = 0; i < nlocal(); i++) {
            worst_energy = std::max(worst_energy, std::abs(after[i][0] - saved[i][0]));
            for (int c = 1; c < 7; c++) {
                worst_stress = std::max(worst_stress, std::abs(after[i][c] - saved[i][c]));
                scale        = std::max(scale, std::abs(saved[i][c]));
            }
        }
        EXPECT_LT(worst_stress, 1.0e-9 * scale) << material;
        EXPECT_LT(worst_energy, 1.0e-9 * scale) << material;
    }
}

// as a sub-style of pair_style hybrid/overlay (beside a pair style that does nothing) the
// convected form moves the atoms as it does alone: LAMMPS trims a sub-style's lists to its
// cutoff, which must reach the partners the form keeps beyond the support (update 20: the
// form's own occasional list); a shear flow makes partners come and go. Without the margin in
// the cutoff the two differ by 0.16 here
TEST_F(ULSPH, SubStyleOfHybridMovesAsThePlainStyle)
{
    std::vector<Vec3> alone;
    for (const std::string style :
         {"csph/ulsph update 20", "hybrid/overlay csph/ulsph update 20 zero 0.5"}) {
        command("clear");
        rng.seed(3);
        make_block(5, 5, 5, 0.1);
        commands({"atom_modify sort 0 0.0", "pair_style " + style});
        if (style.rfind("hybrid", 0) == 0)
            commands({"pair_coeff * * csph/ulsph neohookean mu 1.0e5 kappa 1.0e6 support 2.0",
                      "pair_coeff * * zero"});
        else
            command(NEOHOOKEAN);
        commands({"comm_modify cutoff 4.0", "neighbor 0.3 bin",
                  "velocity all ramp vx -8.0 8.0 y 0.0 4.0 units box",
                  "fix move all csph/integrate", "timestep 0.002", "run 150 post no"});
        std::vector<Vec3> moved(nlocal());
        for (int i = 0; i < nlocal(); i++)
            moved[lmp->atom->tag[i] - 1] = position(i);
        if (alone.empty()) {
            alone = moved;
            // the top layer slides past the bottom one by more than the support
            double lowest = 0.0, highest = 0.0;
            for (int i = 0; i < nlocal(); i++) {
                lowest  = std::min(lowest, position(i).x() - reference(i).x());
                highest = std::max(highest, position(i).x() - reference(i).x());
            }
            const double slide = highest - lowest;
            EXPECT_GT(slide, 2.0) << "the shear is too small to move partners out of rows";
            continue;
        }
        double worst = 0.0;
        for (size_t k = 0; k < moved.size(); k++)
            worst = std::max(worst, (moved[k] - alone[k]).norm());
        EXPECT_LT(worst, 1.0e-10);
    }
}

// fix csph/dt on a plastic body of the convected form: as for csph/tlsph, the spacing of a
// stencil is the larger of the shortest partner distance and V0^(1/3) lambda_min(F), with
// F = f F_r, also after a rebuild has moved the compression into F_r; so a pair that comes
// closer than F says does not shorten the step. The direct form keeps the shortest distance.
TEST_F(ULSPH, PlasticTimeStepFollowsTheConvectedCompression)
{
    const double speed = std::sqrt((1.0e6 + 4.0 / 3.0 * 1.0e5) / 1000.0);
    const auto steps   = [&](const std::string &style) {
        command("clear");
        make_block(5, 5, 5, 0.0);
        commands({"pair_style " + style,
                    "pair_coeff * * j2 mu 1.0e5 kappa 1.0e6 yield 1.0e9 hardening 0.0 support 2.0",
                    "fix dt all csph/dt 0.3", "run 0 post no"});
        Mat3 A  = Mat3::Identity();
        A(2, 2) = 0.8;
        set_positions([&](const Vec3 &X) -> Vec3 {
            return A * X;
        });
        const double before = counter("rebuilt_rows");
        step();
        EXPECT_EQ(counter("rebuilt_rows") - before, nlocal()) << style;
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
    const auto convected = steps("csph/ulsph update 1");
    const auto direct    = steps("csph/ulsph update 1 gradient direct distortion 0");
    EXPECT_NEAR(convected.first, 0.3 * 0.8 / speed, 1.0e-12 / speed);
    EXPECT_GT(convected.second, 0.3 * 0.6 / speed);
    EXPECT_LE(convected.second, 0.3 * 0.8 / speed * (1.0 + 1.0e-12));
    EXPECT_NEAR(direct.second, 0.3 * 0.4 / speed, 1.0e-12 / speed);
}
