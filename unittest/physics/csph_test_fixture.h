// Shared fixture for CSPH tests that drive a LAMMPS instance through input commands.

#ifndef CSPH_TEST_FIXTURE_H
#define CSPH_TEST_FIXTURE_H

#include "atom.h"
#include "compute.h"
#include "exceptions.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

namespace CSPHTest {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

class LammpsFixture : public ::testing::Test {
protected:
    LAMMPS_NS::LAMMPS *lmp = nullptr;
    std::mt19937 rng{12345};

    void SetUp() override
    {
        const char *args[] = {"csph_test", "-log", "none", "-screen", "none", "-nocite"};
        lmp                = new LAMMPS_NS::LAMMPS(6, const_cast<char **>(args), MPI_COMM_WORLD);
    }
    void TearDown() override
    {
        delete lmp;
        lmp = nullptr;
    }

    void command(const std::string &line) { lmp->input->one(line); }
    void commands(const std::vector<std::string> &lines)
    {
        for (const auto &line : lines)
            command(line);
    }

    double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); }

    // nx x ny x nz particles of unit spacing, volume and density 1000, in a non-periodic box;
    // reference and current positions perturbed by `perturb` spacings
    void make_block(int nx, int ny, int nz, double perturb, int dimension = 3)
    {
        const double zlo = dimension == 2 ? -0.5 : -8.0, zhi = dimension == 2 ? 0.5 : nz + 8.0;
        commands(
            {"units si", fmt::format("dimension {}", dimension),
             dimension == 2 ? "boundary f f p" : "boundary f f f", "atom_style csph",
             dimension == 2 ? "lattice sq 1.0" : "lattice sc 1.0",
             fmt::format("region box block -8 {} -8 {} {} {} units box", nx + 8, ny + 8, zlo, zhi),
             "create_box 1 box",
             fmt::format("region body block -0.5 {} -0.5 {} -0.5 {} units box", nx - 0.5, ny - 0.5,
                         dimension == 2 ? 0.49 : nz - 0.5),
             "create_atoms 1 region body", "set group all volume 1.0",
             "set group all mass 1000.0"});
        auto *atom = lmp->atom;
        for (int i = 0; i < atom->nlocal; i++)
            for (int d = 0; d < dimension; d++) {
                if (nx == 1 && d == 0) continue;
                if (ny == 1 && d == 1) continue;
                if (nz == 1 && d == 2) continue;
                atom->x[i][d] += uniform(-perturb, perturb);
                atom->x0[i][d] = atom->x[i][d];
            }
    }

    // adds a uniform random displacement in [-amplitude, amplitude] to every coordinate
    void shake_positions(double amplitude)
    {
        for (int i = 0; i < lmp->atom->nlocal; i++)
            for (int d = 0; d < 3; d++)
                lmp->atom->x[i][d] += uniform(-amplitude, amplitude);
    }

    void set_positions(const std::function<Vec3(const Vec3 &)> &map)
    {
        auto *atom = lmp->atom;
        for (int i = 0; i < atom->nlocal; i++) {
            const Vec3 x = map(reference(i));
            for (int d = 0; d < 3; d++)
                atom->x[i][d] = x[d];
        }
    }

    Vec3 reference(int i) const { return Vec3::Map(lmp->atom->x0[i]); }
    Vec3 position(int i) const { return Vec3::Map(lmp->atom->x[i]); }
    Vec3 force(int i) const { return Vec3::Map(lmp->atom->f[i]); }
    int nlocal() const { return lmp->atom->nlocal; }

    void run0() { command("run 0 post no"); }
    double energy() const { return lmp->force->pair->eng_vdwl; }

    // per-atom values of a compute csph/atom with the given keywords for the current positions
    double **peratom(const std::string &keywords)
    {
        if (!lmp->modify->get_compute_by_id("state"))
            command("compute state all csph/atom " + keywords);
        run0();
        auto *compute = lmp->modify->get_compute_by_id("state");
        compute->compute_peratom();
        return compute->array_atom;
    }

    // random matrix I + scale*R with positive determinant
    Mat3 random_deformation(double scale, int dimension = 3)
    {
        Mat3 A = Mat3::Identity();
        for (int a = 0; a < dimension; a++)
            for (int b = 0; b < dimension; b++)
                A(a, b) += uniform(-scale, scale);
        return A;
    }

    // the message of the error a command raises ("" if none)
    std::string error_of(const std::string &line)
    {
        try {
            command(line);
        } catch (LAMMPS_NS::LAMMPSException &e) {
            return e.what();
        }
        return "";
    }
};

inline Mat3 rotation(double angle_z, double angle_x)
{
    return (Eigen::AngleAxisd(angle_z, Vec3::UnitZ()) * Eigen::AngleAxisd(angle_x, Vec3::UnitX()))
        .toRotationMatrix();
}

} // namespace CSPHTest

#endif
