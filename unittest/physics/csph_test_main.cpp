// main() of the CSPH tests that drive LAMMPS: MPI around googletest.

#include <gtest/gtest.h>
#include <mpi.h>

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleTest(&argc, argv);
    const int failures = RUN_ALL_TESTS();
    MPI_Finalize();
    return failures;
}
