// gtest main for tests that need MPI (LIGGGHTS sessions, parallel HDF5): MPI_Init around the
// tests. ctest runs each test in its own process (gtest_discover_tests), which LIGGGHTS needs:
// its Error::all calls exit().
#include <gtest/gtest.h>
#include <mpi.h>

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleTest(&argc, argv);
    const int result = RUN_ALL_TESTS();
    MPI_Finalize();
    return result;
}
