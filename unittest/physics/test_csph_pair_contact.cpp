// pair_style csph/contact through LAMMPS: forces minus the gradient of the energy, exact
// momenta, a body at rest on another under gravity, stencil partners never in contact,
// separate bodies never joined by the stencils of the updated Lagrangian, and its errors.

#include "csph_test_fixture.h"

#include "csph_stencil.h"
#include "update.h"
#include "pair_csph.h"

#include <cmath>

using namespace CSPHTest;

namespace {

const char *const MATERIAL = "neohookean mu 1.0e5 kappa 1.0e6 support 2.0";
// the P-wave modulus of MATERIAL: the stiffness of one contact in 2-D (csph_contact.h)
const double CONTACT_STIFFNESS = 1.0e6 + 4.0 / 3.0 * 1.0e5;

class CSPHContact : public LammpsFixture {
protected:
    // 2-D, unit spacing, volume 1, density 1000: block A (type `type_a`) of nx x 4 particles
    // at x = 0 .. nx-1, y = 0 .. 3, and block B (type `type_b`) of 4 x 4 at x from `bx`, y from
    // `by`, with the given body style, contact settings and contact coefficients
    void two_blocks(int nx, double bx, double by, int type_a, int type_b, const std::string &body,
                    const std::vector<std::string> &contacts, const std::string &settings = "")
    {
        commands({"units si", "dimension 2", "boundary f f p", "atom_style csph",
                  "region box block -10 30 -10 30 -0.5 0.5 units box", "create_box 2 box",
                  "lattice sq 1.0",
                  fmt::format("region a block -0.5 {} -0.5 3.5 -0.5 0.5 units box", nx - 0.5),
                  fmt::format("create_atoms {} region a", type_a),
                  fmt::format("lattice sq 1.0 origin {} {} 0.0", bx - std::floor(bx),
                              by - std::floor(by)),
                  fmt::format("region b block {} {} {} {} -0.5 0.5 units box", bx - 0.5, bx + 3.5,
                              by - 0.5, by + 3.5),
                  fmt::format("create_atoms {} region b", type_b), "set group all volume 1.0",
                  "set group all mass 1000.0", "comm_modify vel yes",
                  "pair_style hybrid/overlay " + body + " csph/contact " + settings,
                  fmt::format("pair_coeff * * {} {}", first_word(body), MATERIAL)});
        for (const auto &line : contacts)
            command("pair_coeff " + line + " csph/contact");
        command("neighbor 0.3 bin");
    }
    static std::string first_word(const std::string &words)
    {
        return words.substr(0, words.find(' '));
    }

    LAMMPS_NS::Pair *contact() const { return lmp->force->pair_match("csph/contact", 1); }
    double contact_energy() const { return contact()->eng_vdwl; }
    double touching_pairs() const { return contact()->pvector[0]; }
    int type(int i) const { return lmp->atom->type[i]; }
    void shift_type(int t, double dx)
    {
        for (int i = 0; i < nlocal(); i++)
            if (type(i) == t) lmp->atom->x[i][0] += dx;
    }
};

} // namespace

// the total force (body and contact) against central differences of the total energy, at
// atoms on both sides of an interface that four pairs cross
TEST_F(CSPHContact, ForcesAreMinusTheEnergyGradient)
{
    two_blocks(4, 4.3, 0.0, 1, 2, "csph/tlsph", {"1 2"});
    run0();
    shift_type(2, -0.6);
    shake_positions(0.05);
    run0();
    ASSERT_GT(touching_pairs(), 3.0);
    ASSERT_GT(contact_energy(), 0.0);
    auto *atom  = lmp->atom;
    int checked = 0;
    for (int i = 0; i < nlocal(); i++) {
        if (std::abs(atom->x[i][0] - 3.4) > 1.0) continue;
        run0();
        const Vec3 analytic = force(i);
        for (int d = 0; d < 2; d++) {
            const double h = 1.0e-6, x = atom->x[i][d];
            atom->x[i][d] = x + h;
            run0();
            const double plus = energy();
            atom->x[i][d]     = x - h;
            run0();
            const double minus = energy();
            atom->x[i][d]      = x;
            EXPECT_NEAR(analytic[d], -(plus - minus) / (2.0 * h),
                        1.0e-5 * CONTACT_STIFFNESS * h + 1.0e-6 * std::abs(analytic[d]))
                << "atom " << atom->tag[i] << " direction " << d;
        }
        checked++;
    }
    EXPECT_GE(checked, 8);
}

// the blocks collide with random velocities: the linear momentum is exact with friction, the
// angular momentum too without it (the penalty is central)
TEST_F(CSPHContact, MomentaAreExact)
{
    for (const bool friction : {false, true}) {
        SCOPED_TRACE(friction ? "friction 0.3" : "frictionless");
        if (friction) {
            TearDown();
            SetUp();
        }
        two_blocks(4, 4.3, 0.5, 1, 2, "csph/tlsph", {"1 2"}, friction ? "friction 0.3" : "");
        auto *atom = lmp->atom;
        for (int i = 0; i < nlocal(); i++) {
            atom->v[i][0] = (type(i) == 2 ? -8.0 : 2.0) + uniform(-1.0, 1.0);
            atom->v[i][1] = uniform(-1.0, 1.0) + (type(i) == 2 ? -3.0 : 0.0);
        }
        const auto momenta = [&]() {
            Vec3 p      = Vec3::Zero();
            double spin = 0.0;
            for (int i = 0; i < nlocal(); i++) {
                p += atom->rmass[i] * Vec3::Map(atom->v[i]);
                spin += atom->rmass[i] *
                        (atom->x[i][0] * atom->v[i][1] - atom->x[i][1] * atom->v[i][0]);
            }
            return std::make_pair(p, spin);
        };
        const auto [p0, spin0] = momenta();
        commands({"fix move all csph/integrate", "timestep 0.005"});
        double most_touching = 0.0;
        for (int chunk = 0; chunk < 20; chunk++) {
            command("run 10 post no");
            most_touching = std::max(most_touching, touching_pairs());
        }
        const auto [p1, spin1] = momenta();
        ASSERT_GE(most_touching, 2.0) << "the blocks hardly touched";
        EXPECT_LT((p1 - p0).norm(), 1.0e-10 * p0.norm());
        if (!friction) EXPECT_NEAR(spin1, spin0, 1.0e-10 * std::abs(spin0));
    }
}

// a 4 x 4 block under gravity on a 6 x 4 block whose bottom row is held, its particles above
// the gaps of the row below (a particle on top of another is an unstable rest of point
// contacts): it settles on the eight contacts below it, whose normal forces carry its weight,
// and does not sink through
TEST_F(CSPHContact, BodyRestsOnAnotherUnderGravity)
{
    two_blocks(6, 1.5, 3.9, 1, 2, "csph/tlsph", {"1 2"});
    const double g = 10.0, weight = 16 * 1000.0 * g;
    commands({"group top type 2", "region floor block INF INF -0.5 0.5 INF INF units box",
              "group floor region floor", "group mobile subtract all floor",
              "fix move mobile csph/integrate", "fix dt all csph/dt 0.3",
              fmt::format("fix gravity top addforce 0.0 {} 0.0", -1000.0 * g),
              "fix damp mobile viscous 2.0e4", "run 6000 post no"});
    auto *atom     = lmp->atom;
    double carried = 0.0, closest = 1.0e9, fastest = 0.0;
    for (int i = 0; i < nlocal(); i++) {
        if (type(i) == 2) fastest = std::max(fastest, Vec3::Map(atom->v[i]).norm());
        for (int j = 0; j < nlocal(); j++) {
            if (type(i) != 2 || type(j) != 1) continue;
            const Vec3 offset = position(i) - position(j);
            closest           = std::min(closest, offset.norm());
            if (offset.norm() < 1.0)
                carried += CONTACT_STIFFNESS * (1.0 - offset.norm()) * offset.y() / offset.norm();
        }
    }
    EXPECT_NEAR(carried, weight, 1.0e-3 * weight);
    EXPECT_GT(closest, 0.95);
    EXPECT_LT(fastest, 1.0e-4);
    EXPECT_EQ(touching_pairs(), 8.0);
}

// self contact: in a block compressed to 0.6 of its length every pair closer than the
// touching distance is a pair of stencil partners, so nothing touches; a second block of the
// same type touches it when pushed against it if the two started more than the self contact
// reach (3 supports) apart, and not if they started within it
TEST_F(CSPHContact, StencilPartnersNeverTouch)
{
    for (const double start : {10.0, 7.0}) {
        SCOPED_TRACE(fmt::format("second block from x = {}", start));
        if (start != 10.0) {
            TearDown();
            SetUp();
        }
        two_blocks(4, start, 0.0, 1, 1, "csph/tlsph", {"1 1"});
        run0();
        const auto compress = [&](double shift) {
            auto *atom = lmp->atom;
            for (int i = 0; i < nlocal(); i++)
                atom->x[i][0] = 0.6 * atom->x0[i][0] + (atom->x0[i][0] > 5.0 ? shift : 0.0);
            run0();
        };
        compress(5.0);
        EXPECT_EQ(touching_pairs(), 0.0);
        EXPECT_EQ(contact_energy(), 0.0);
        // the second block's first column 0.6 from the first block's last
        compress(2.4 - 0.6 * start);
        EXPECT_EQ(touching_pairs(), start == 10.0 ? 4.0 : 0.0);
        EXPECT_EQ(contact_energy() > 0.0, start == 10.0);
    }
}

// the convected updated Lagrangian rebuilds every stencil in the current configuration: no row
// joins two blocks of types with contact coefficients, nor two blocks of one type with self
// contact that started farther apart than its reach; without contact coefficients rows do
TEST_F(CSPHContact, SeparateBodiesShareNoStencil)
{
    struct Case {
        const char *name;
        double start;
        int type_b;
        const char *contact;
        bool joined;
    };
    const Case cases[] = {{"types 1 and 2 touch", 4.3, 2, "1 2", false},
                          {"self contact of type 1", 10.0, 1, "1 1", false},
                          {"no contact between types 1 and 2", 4.3, 2, "1 1", true}};
    bool first         = true;
    for (const auto &c : cases) {
        SCOPED_TRACE(c.name);
        if (!first) {
            TearDown();
            SetUp();
        }
        first = false;
        two_blocks(4, c.start, 0.0, 1, c.type_b, "csph/ulsph update 1", {c.contact});
        run0();
        // the second block's first column 1.3 from the first block's last: within the support
        auto *atom = lmp->atom;
        for (int i = 0; i < nlocal(); i++)
            if (atom->x0[i][0] > 3.5) atom->x[i][0] -= c.start - 4.3;
        command("run 2 post no");
        auto *pair = LAMMPS_NS::PairCSPH::instance(lmp, "test");
        int joined = 0;
        for (int i = 0; i < nlocal(); i++) {
            const LAMMPS_NS::tagint *ids = pair->stencil().ids(i);
            for (int k = 0; k < pair->stencil().count(i); k++)
                joined += (atom->x0[atom->map(ids[k])][0] > 3.5) != (atom->x0[i][0] > 3.5);
        }
        EXPECT_EQ(joined > 0, c.joined) << joined << " partners across the blocks";
    }
}

// fix csph/dt takes the contact's time (2/C*) sqrt(m / sum k) of a particle in contact when
// it is shorter than the wave crossing time: a penalty 400 times the material's, four pairs
// head on, one contact per particle
TEST_F(CSPHContact, StiffContactShortensTheTimeStep)
{
    two_blocks(4, 4.3, 0.0, 1, 2, "csph/tlsph", {"1 2"}, "stiffness 400");
    commands({"fix dt all csph/dt 0.3", "run 0 post no"});
    const double apart = lmp->update->dt;
    shift_type(2, -0.4);
    command("run 0 post no");
    ASSERT_EQ(touching_pairs(), 4.0);
    const double stiffness = 400.0 * CONTACT_STIFFNESS;
    EXPECT_NEAR(lmp->update->dt, 0.3 * 2.0 / 1.10 * std::sqrt(1000.0 / stiffness), 1e-12);
    EXPECT_LT(lmp->update->dt, 0.5 * apart);
}

TEST_F(CSPHContact, Errors)
{
    two_blocks(4, 4.3, 0.0, 1, 2, "csph/tlsph", {});
    const auto expect_error = [&](const std::string &line, const std::string &text) {
        const std::string message = error_of(line);
        EXPECT_NE(message.find(text), std::string::npos)
            << "command: " << line << "\nexpected: " << text << "\ngot: " << message;
    };
    expect_error("pair_style csph/contact bogus 1",
                 "unknown keyword bogus; expected stiffness, distance, friction or slip");
    expect_error("pair_style csph/contact stiffness 0", "stiffness must be positive, got 0");
    expect_error("pair_style csph/contact friction -1", "friction must be >= 0, got -1");
    expect_error("pair_coeff 1 2 csph/contact 3", "takes two types and nothing else");
    commands({"pair_style hybrid/overlay csph/tlsph csph/contact friction 0.2",
              fmt::format("pair_coeff * * csph/tlsph {}", MATERIAL), "pair_coeff 1 2 csph/contact",
              "comm_modify vel no"});
    expect_error("run 0", "friction requires comm_modify vel yes");
    commands({"pair_style hybrid/overlay csph/tlsph csph/contact",
              fmt::format("pair_coeff 1 1 csph/tlsph {}", MATERIAL), "pair_coeff 2 2 none",
              "pair_coeff 1 2 csph/contact"});
    expect_error("run 0", "type 2 has contact coefficients but no material");
    commands({"pair_style hybrid/overlay lj/cut 1.0 csph/contact", "pair_coeff * * lj/cut 1 1",
              "pair_coeff 1 2 csph/contact"});
    expect_error("run 0", "Pair style csph/contact requires a csph pair style");
    commands({"pair_style csph/tlsph", fmt::format("pair_coeff * * {}", MATERIAL),
              "compute overlap all csph/atom overlap"});
    expect_error("run 0", "Compute csph/atom overlap requires pair_style csph/contact");
}
