// Bad input to the CSPH styles stops with a message that names the command, the
// bad value and what is allowed; run-time failures name the atom.

#include "csph_test_fixture.h"

#include <cstdio>

using namespace CSPHTest;

namespace {

class CSPHErrors : public LammpsFixture {
protected:
    void body(int n = 4) { make_block(n, n, n, 0.1); }
    void expect_error(const std::string &line, const std::string &text)
    {
        const std::string message = error_of(line);
        EXPECT_NE(message.find(text), std::string::npos)
            << "command: " << line << "\nexpected: " << text << "\ngot: " << message;
    }
};

const char *const GOOD_COEFF = "pair_coeff * * neohookean mu 1.0e5 kappa 1.0e6 support 2.0";

} // namespace

TEST_F(CSPHErrors, PairStyleArguments)
{
    body();
    expect_error("pair_style csph/tlsph kernel gauss",
                 "unknown kernel gauss; expected cubic or wendland");
    expect_error("pair_style csph/tlsph active w", "invalid active directions w");
    expect_error("pair_style csph/tlsph active xx", "invalid active directions xx");
    expect_error("pair_style csph/tlsph bogus 1", "unknown keyword bogus");
    expect_error("pair_style csph/tlsph kernel", "missing value after kernel");
    expect_error("pair_style csph/tlsph eta 0.3",
                 "unknown keyword eta; expected kernel, active, hourglass or hourglass/yield");
    expect_error("pair_style csph/tlsph hourglass -1", "hourglass must be >= 0 and finite");
    expect_error("pair_style csph/tlsph hourglass/yield 0",
                 "hourglass/yield must be a fraction of the yield stress > 0 or none (no limit), "
                 "got 0");
    expect_error("pair_style csph/ulsph hourglass/yield -0.1",
                 "hourglass/yield must be a fraction of the yield stress > 0 or none");
    expect_error("pair_style csph/ulsph gradient incremental eta -0.3",
                 "eta must be >= 0 and finite, got -0.3");
    expect_error("pair_style csph/ulsph gradient direct distortion -1",
                 "distortion must be >= 0 and finite");
    expect_error("pair_style csph/ulsph gradient total",
                 "unknown gradient total; expected convected, direct or incremental");
    expect_error("pair_style csph/ulsph update -1", "update interval must be >= 0");
    expect_error("pair_style csph/ulsph gradient incremental hscale 0",
                 "hscale must be positive and finite");
    expect_error("pair_style csph/ulsph gradient incremental hframe body",
                 "unknown hframe body; expected lab or local");
    expect_error("pair_style csph/ulsph gradient incremental adaptive inf",
                 "Expected floating point parameter instead of 'inf'");
    expect_error("pair_style csph/ulsph reweight -0.2", "reweight must be >= 0 and finite, got -0.2");
    expect_error("pair_style csph/ulsph memory 0", "memory must be positive and finite, got 0");
    expect_error("pair_style csph/ulsph memory abc",
                 "Expected floating point parameter instead of 'abc'");
    expect_error("pair_style csph/ulsph bogus 1",
                 "expected kernel, active, hourglass, hourglass/yield, update, gradient, "
                 "reweight, memory, distortion, adaptive, eta, hscale, hframe or scale_support");
}

// pair_style hybrid takes one csph sub-style (they would share the partner
// store)
TEST_F(CSPHErrors, OneCSPHSubStyleOfHybrid)
{
    commands({"units si", "atom_style csph", "region box block -2 6 -2 6 -2 6 units box",
              "create_box 2 box", "lattice sc 1.0",
              "region body block -0.5 3.5 -0.5 3.5 -0.5 3.5 units box",
              "create_atoms 1 region body", "set group all volume 1.0", "set group all mass 1000.0",
              "set atom 1*10 type 2", "pair_style hybrid csph/tlsph csph/ulsph",
              "pair_coeff 1 1 csph/tlsph neohookean mu 1e5 kappa 1e6 support 2",
              "pair_coeff 2 2 csph/ulsph neohookean mu 1e5 kappa 1e6 support 2",
              "pair_coeff 1 2 none"});
    expect_error("run 0", "pair_style hybrid supports one csph sub-style, found several");
}

// a keyword of another form of csph/ulsph is an error of the pair_style command, as is the
// plastic memory of the convected form with the yield limit of the hourglass energy;
// the two stabilisations of the incremental form exclude each other when a run
// starts
TEST_F(CSPHErrors, UpdatedLagrangianForms)
{
    body();
    const std::vector<std::pair<std::string, std::string>> at_once = {
        {"csph/ulsph eta 0.3", "eta belongs to gradient incremental, not convected"},
        {"csph/ulsph gradient direct adaptive 0.01",
         "adaptive belongs to gradient incremental, not direct"},
        {"csph/ulsph scale_support yes", "scale_support belongs to gradient incremental"},
        {"csph/ulsph gradient incremental distortion 0.1",
         "distortion belongs to gradient direct, not incremental"},
        {"csph/ulsph gradient convected eta 0.3", "eta belongs to gradient incremental, not convected"},
        {"csph/ulsph distortion 0.3", "distortion belongs to gradient direct, not convected"},
        {"csph/ulsph gradient direct memory 0.1",
         "memory belongs to gradient convected, not direct"},
        {"csph/ulsph hourglass/yield 0.03 memory 0.05",
         "memory 0.05 with hourglass/yield 0.03: the yield limit replaces the plastic memory"},
        {"csph/ulsph memory 0.1 hourglass/yield 0.5",
         "memory 0.1 with hourglass/yield 0.5: the yield limit replaces the plastic memory"}};
    for (const auto &[style, message] : at_once)
        expect_error("pair_style " + style, message);
    const std::vector<std::pair<std::string, std::string>> at_run = {
        {"csph/ulsph gradient incremental hframe local", "hframe sets the eta stabilisation"},
        {"csph/ulsph gradient incremental eta 0.3 hourglass 0.25",
         "eta and hourglass are alternative stabilisations"}};
    for (const auto &[style, message] : at_run) {
        commands({"pair_style " + style, GOOD_COEFF});
        expect_error("run 0", message);
    }
}

TEST_F(CSPHErrors, PairCoeffArguments)
{
    body();
    command("pair_style csph/tlsph");
    expect_error("pair_coeff * * neohookean mu -1 kappa 1 support 2", "mu must be positive");
    expect_error("pair_coeff * * neohookean mu abc kappa 1 support 2",
                 "mu must be a number, got 'abc'");
    expect_error("pair_coeff * * neohookean mu 1e400 kappa 1 support 2",
                 "mu must be positive and finite");
    expect_error("pair_coeff * * neohookean mu nan kappa 1 support 2", "mu must be a number");
    expect_error("pair_coeff * * neohookean mu 1 support 2", "needs 'kappa <value>'");
    expect_error("pair_coeff * * rubber mu 1 kappa 1 support 2", "unknown material model 'rubber'");
    expect_error("pair_coeff * * neohookean mu 1 kappa 1", "missing 'support <radius>'");
    expect_error("pair_coeff * * neohookean mu 1 kappa 1 support 0", "support must be positive");
    expect_error("pair_coeff * * j2 mu 1 kappa 1 support 2", "needs 'yield <value>'");
    expect_error("pair_coeff * * j2 mu 1 kappa 1 yield 0 hardening 1 support 2",
                 "yield must be positive");
    expect_error("pair_coeff * * j2 mu 1 kappa 1 yield 1 hardening -1 support 2",
                 "hardening must be positive");
    expect_error("pair_coeff * * neohookean mu 1 kappa 1 support 2 extra 3",
                 "unknown keyword extra");
    expect_error("pair_coeff * * linear/volumetric kappa", "missing value of kappa");
    expect_error("pair_coeff 1 2 linear/volumetric kappa 1 support 2",
                 "Numeric index 2 is out of bounds");
    expect_error("pair_coeff * *", "Illegal pair_coeff command: missing argument(s)");
}

TEST_F(CSPHErrors, MaterialFiles)
{
    body();
    command("pair_style csph/tlsph");
    expect_error("pair_coeff * * file no_such_file.csph rubber support 2",
                 "cannot open material file no_such_file.csph");
    expect_error("pair_coeff * * file materials.csph no_such_entry support 2",
                 "has no entry 'no_such_entry' (entries: bar_setA cylinder_rubber taylor_copper "
                 "taylor_copper_elastic)");
    const std::string file = ::testing::TempDir() + "csph_bad.csph";
    FILE *fp               = fopen(file.c_str(), "w");
    fputs("# comment\n\ngood linear/volumetric kappa 1e6\nbad neohookean mu 1e5 "
          "kappa -3\n",
          fp);
    fclose(fp);
    expect_error("pair_coeff * * file " + file + " good support 2",
                 "kappa must be positive and finite, got -3 in material file " + file + " line 4");
    fp = fopen(file.c_str(), "w");
    fputs("a linear/volumetric kappa 1e6\na linear/volumetric kappa 2e6\n", fp);
    fclose(fp);
    expect_error("pair_coeff * * file " + file + " a support 2", "duplicate entry 'a'");
    fp = fopen(file.c_str(), "w");
    fputs("a linear/volumetric kappa 1e6 mu 3\n", fp);
    fclose(fp);
    expect_error("pair_coeff * * file " + file + " a support 2", "unexpected word 'mu'");
}

TEST_F(CSPHErrors, SetupRequirements)
{
    body();
    commands({"newton off on", "pair_style csph/tlsph", GOOD_COEFF});
    expect_error("run 0", "requires newton pair on");
    command("clear");
    commands({"units si", "atom_style atomic", "region box block 0 4 0 4 0 4", "create_box 1 box",
              "pair_style csph/tlsph", GOOD_COEFF});
    expect_error("run 0", "requires atom style csph");
}

TEST_F(CSPHErrors, AtomStyleAndDataFile)
{
    expect_error("atom_style csph extra", "Atom style csph takes no arguments, got extra");
    const std::string file = ::testing::TempDir() + "csph_bad_volume.data";
    FILE *fp               = fopen(file.c_str(), "w");
    fputs("bad volume\n\n1 atoms\n1 atom types\n\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 "
          "zlo zhi\n\n"
          "Atoms # csph\n\n1 1 0.0 1000.0 0.5 0.5 0.5 0.5 0.5 0.5\n",
          fp);
    fclose(fp);
    commands({"units si", "atom_style csph"});
    expect_error("read_data " + file, "Invalid volume 0 of atom 1 in Atoms section of data file");
    command("clear");
    commands({"units si", "atom_style csph", "region box block 0 1 0 1 0 1", "create_box 1 box",
              "compute state all csph/atom J"});
    expect_error("run 0", "Compute csph/atom requires a csph pair style");
    command("uncompute state");
    command("fix dt all csph/dt 0.3");
    expect_error("run 0", "Fix csph/dt requires a csph pair style");
}

TEST_F(CSPHErrors, DegenerateNeighbourhoods)
{
    body();
    commands({"pair_style csph/tlsph", "pair_coeff * * linear/volumetric kappa 1e6 support 0.5"});
    expect_error("run 0", "has no partners within its support radius 0.5");
    command("clear");
    make_block(4, 4, 1,
               0.0); // a single layer in a 3-D problem: partners are coplanar
    commands({"pair_style csph/tlsph", GOOD_COEFF});
    expect_error("run 0", "gradient correction matrix of atom 1 is singular");
}

TEST_F(CSPHErrors, ThickBodyWithHeldDirections)
{
    body();
    commands({"pair_style csph/tlsph active x", GOOD_COEFF});
    expect_error("run 0", "in a held direction: with the active keyword the body must be");
}

TEST_F(CSPHErrors, RespaIsRefused)
{
    body();
    commands({"pair_style csph/tlsph", GOOD_COEFF, "fix move all csph/integrate",
              "run_style respa 2 1"});
    expect_error("run 0", "Fix csph/integrate does not support run_style respa");
}

// warnings go to the screen: run a second instance that writes it to a file
TEST_F(CSPHErrors, IllConditionedAndLargeStepWarnings)
{
    delete lmp;
    const std::string screen = ::testing::TempDir() + "csph_warnings.txt";
    const char *args[]       = {"csph_test", "-log", "none", "-screen", screen.c_str(), "-nocite"};
    lmp                      = new LAMMPS_NS::LAMMPS(6, const_cast<char **>(args), MPI_COMM_WORLD);
    make_block(4, 4, 2, 0.0);
    for (int i = 0; i < nlocal(); i++) { // two layers 0.001 apart: nearly coplanar partners
        lmp->atom->x[i][2] *= 1.0e-3;
        lmp->atom->x0[i][2] *= 1.0e-3;
    }
    commands({"pair_style csph/tlsph", GOOD_COEFF, "fix move all csph/integrate", "timestep 0.1",
              "run 0 post no"});
    delete lmp;
    lmp      = nullptr;
    FILE *fp = fopen(screen.c_str(), "r");
    ASSERT_NE(fp, nullptr);
    std::string text;
    char line[1024];
    while (fgets(line, sizeof(line), fp))
        text += line;
    fclose(fp);
    EXPECT_NE(text.find("32 particles have an ill-conditioned gradient correction"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("explicit CSPH is stable only up to about 1.1 (fix csph/dt)"),
              std::string::npos)
        << text;
}

TEST_F(CSPHErrors, SmallPeriodicBoxAndLateAtoms)
{
    commands({"units si", "atom_style csph", "boundary p f f", "lattice sc 1.0",
              "region box block 0 3 -1 4 -1 4 units box", "create_box 1 box",
              "region body block 0 3 -0.5 3.5 -0.5 3.5 units box", "create_atoms 1 region body",
              "set group all volume 1.0", "set group all mass 1000.0", "pair_style csph/tlsph",
              GOOD_COEFF});
    expect_error("run 0", "periodic box length 3 in x must exceed twice the largest support");
    command("clear");
    body();
    commands({"pair_style csph/tlsph", GOOD_COEFF, "run 0 post no",
              "create_atoms 1 single 1.5 1.5 8.0 units box"});
    expect_error("run 0", "has no reference partners: atoms created after the first run");
}

TEST_F(CSPHErrors, InvertedParticle)
{
    body();
    commands({"pair_style csph/tlsph", GOOD_COEFF, "run 0 post no"});
    set_positions([](const Vec3 &X) -> Vec3 {
        return Vec3(-X[0], X[1], X[2]);
    });
    expect_error("run 0", "is inverted or undefined (J = ");
}

TEST_F(CSPHErrors, FixAndComputeArguments)
{
    body();
    commands({"pair_style csph/tlsph", GOOD_COEFF});
    expect_error("fix dt all csph/dt -1", "Courant factor must be positive and finite, got -1");
    expect_error("fix dt all csph/dt 0.3 every -2", "every must be >= 0");
    expect_error("fix dt all csph/dt 0.3 often 2", "unknown keyword often");
    expect_error("fix move all csph/integrate extra", "unexpected argument extra");
    expect_error("compute c all csph/atom J strain", "unknown keyword strain");
}
