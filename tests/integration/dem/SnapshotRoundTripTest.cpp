// Parallel HDF5 snapshots, written by every rank collectively (run under mpirun -np 2), read back
// on rank 0 with the serial API: every id once per frame, values bitwise equal (HDF5 stores the
// doubles as written), schema attributes present, the XDMF sidecar names every frame.
#include "coupling/ParticleSnapshotSchema.hpp"
#include "dem/SnapshotWriter.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace schema = ligfoam::coupling::snapshot_schema;
using ligfoam::coupling::ParticleBatch;

namespace {
// A value that depends on particle, frame and component only: what any rank wrote is checkable.
double value(std::int64_t id, int frame, int k) { return 1e-3 * static_cast<double>(id) + 0.1 * frame + 1e-6 * k; }

std::vector<double> readDoubles(hid_t file, const char* name) {
    hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    hid_t space = H5Dget_space(set);
    std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(space);
    H5Dclose(set);
    return out;
}
std::vector<std::int64_t> readInts(hid_t file, const char* name) {
    hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    hid_t space = H5Dget_space(set);
    std::vector<std::int64_t> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(space);
    H5Dclose(set);
    return out;
}
}  // namespace

TEST(SnapshotWriter, RoundTripFromAllRanks) {
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const std::filesystem::path file = std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/snapshots.np" +
                                       std::to_string(size) + ".h5";
    if (rank == 0) {
        std::filesystem::remove(file);
        std::filesystem::remove(std::filesystem::path(file).replace_extension(".xdmf"));
    }
    MPI_Barrier(MPI_COMM_WORLD);
    const std::int64_t total = 1001;  // ids 1..1001 dealt round-robin: uneven counts per rank
    const int frames = 3;
    {
        ligfoam::dem::SnapshotWriter writer(MPI_COMM_WORLD, file, R"({"case":"test"})", {0.15, 0.2, 0.01});
        for (int f = 0; f < frames; ++f) {
            ParticleBatch b;
            // frame 1: rank 0 holds nothing (a rank without particles must still take part)
            for (std::int64_t id = 1; id <= total; ++id) {
                const int owner = f == 1 ? 1 % size : static_cast<int>((id + f) % size);
                if (owner != rank) continue;
                b.id.push_back(id);
                for (int k = 0; k < 3; ++k) {
                    b.position.push_back(value(id, f, k));
                    b.velocity.push_back(-value(id, f, k));
                }
                b.diameter.push_back(1.14e-3);
            }
            writer.writeFrame(0.02 * f, 5000 * f, b);
        }
        EXPECT_EQ(writer.frameCount(), frames);
        // Writing into an existing file is refused (earlier output is never overwritten).
        EXPECT_THROW(ligfoam::dem::SnapshotWriter(MPI_COMM_WORLD, file, "{}", {0.15, 0.2, 0.01}), std::runtime_error);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank != 0) return;

    hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(h5, 0);
    std::int64_t version = 0;
    hid_t attr = H5Aopen(h5, schema::attrVersion, H5P_DEFAULT);
    H5Aread(attr, H5T_NATIVE_INT64, &version);
    H5Aclose(attr);
    EXPECT_EQ(version, schema::version);
    const auto time = readDoubles(h5, schema::frameTime);
    const auto step = readInts(h5, schema::frameStep);
    const auto offset = readInts(h5, schema::frameOffset);
    const auto count = readInts(h5, schema::frameCount);
    const auto id = readInts(h5, schema::particleId);
    const auto x = readDoubles(h5, schema::particlePosition);
    const auto v = readDoubles(h5, schema::particleVelocity);
    H5Fclose(h5);
    ASSERT_EQ(time.size(), static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f) {
        EXPECT_EQ(time[f], 0.02 * f);
        EXPECT_EQ(step[f], 5000 * f);
        EXPECT_EQ(count[f], total);
        EXPECT_EQ(offset[f], total * f);
        std::set<std::int64_t> seen;
        for (std::int64_t r = offset[f]; r < offset[f] + count[f]; ++r) {
            EXPECT_TRUE(seen.insert(id[r]).second) << "id " << id[r] << " twice in frame " << f;
            for (int k = 0; k < 3; ++k) {
                ASSERT_EQ(x[3 * r + k], value(id[r], f, k)) << "frame " << f << " id " << id[r];
                ASSERT_EQ(v[3 * r + k], -value(id[r], f, k));
            }
        }
        EXPECT_EQ(seen.size(), static_cast<std::size_t>(total));
    }
    std::ifstream xdmf(std::filesystem::path(file).replace_extension(".xdmf"));
    std::stringstream text;
    text << xdmf.rdbuf();
    EXPECT_NE(text.str().find("<Time Value=\"0.040000000000000001\"/>"), std::string::npos);
    EXPECT_NE(text.str().find("</Xdmf>"), std::string::npos);
}

// A run killed after its checkpoint has written frames past it: resuming keeps the checkpoint's
// frames, drops the rest, and the frames written again appear once, with the new values.
TEST(SnapshotWriter, ResumeKeepsTheCheckpointFramesAndDropsLaterOnes) {
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const std::filesystem::path file = std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/snapshots.resume.np" +
                                       std::to_string(size) + ".h5";
    const auto xdmfFile = std::filesystem::path(file).replace_extension(".xdmf");
    if (rank == 0) {
        std::filesystem::remove(file);
        std::filesystem::remove(xdmfFile);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    const std::int64_t total = 101;
    auto frame = [&](int valueFrame) {
        ParticleBatch b;
        for (std::int64_t id = 1; id <= total; ++id) {
            if (static_cast<int>(id % size) != rank) continue;
            b.id.push_back(id);
            for (int k = 0; k < 3; ++k) {
                b.position.push_back(value(id, valueFrame, k));
                b.velocity.push_back(0.0);
            }
            b.diameter.push_back(1.14e-3);
        }
        return b;
    };
    {
        ligfoam::dem::SnapshotWriter writer(MPI_COMM_WORLD, file, "{}", {0.15, 0.2, 0.01});
        for (int f = 0; f < 3; ++f) writer.writeFrame(0.02 * f, 10 * f, frame(f));
    }
    using Resume = ligfoam::dem::SnapshotWriter::Resume;
    EXPECT_THROW(ligfoam::dem::SnapshotWriter(MPI_COMM_WORLD, file, Resume{4}), std::runtime_error);
    EXPECT_THROW(ligfoam::dem::SnapshotWriter(MPI_COMM_WORLD, file.string() + ".missing", Resume{1}),
                 std::runtime_error);
    {
        ligfoam::dem::SnapshotWriter writer(MPI_COMM_WORLD, file, Resume{2});  // checkpoint after frame 1
        EXPECT_EQ(writer.frameCount(), 2);
        writer.writeFrame(0.04, 20, frame(7));
        writer.writeFrame(0.06, 30, frame(8));
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank != 0) return;
    hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(h5, 0);
    const auto time = readDoubles(h5, schema::frameTime);
    const auto offset = readInts(h5, schema::frameOffset);
    const auto id = readInts(h5, schema::particleId);
    const auto x = readDoubles(h5, schema::particlePosition);
    H5Fclose(h5);
    ASSERT_EQ(time, (std::vector<double>{0.0, 0.02, 0.04, 0.06}));
    ASSERT_EQ(id.size(), static_cast<std::size_t>(4 * total));
    const int valueFrame[4] = {0, 1, 7, 8};
    for (int f = 0; f < 4; ++f) {
        EXPECT_EQ(offset[f], total * f);
        for (std::int64_t r = offset[f]; r < offset[f] + total; ++r) {
            ASSERT_EQ(x[3 * r], value(id[r], valueFrame[f], 0)) << "frame " << f << " id " << id[r];
        }
    }
    std::ifstream xdmf(xdmfFile);
    std::stringstream text;
    text << xdmf.rdbuf();
    const std::string sidecar = text.str();
    for (const char* grid : {"\"frame0\"", "\"frame1\"", "\"frame2\"", "\"frame3\""}) {
        const auto at = sidecar.find(grid);
        EXPECT_NE(at, std::string::npos) << grid;
        EXPECT_EQ(sidecar.find(grid, at + 1), std::string::npos) << grid << " twice";
    }
    EXPECT_EQ(sidecar.find("\"frame4\""), std::string::npos);
    EXPECT_NE(sidecar.find("</Xdmf>"), std::string::npos);
}

TEST(SnapshotWriter, IntervalMustBeWholeSteps) {
    EXPECT_EQ(ligfoam::dem::stepsBetweenSnapshots(50, 4e-6), 5000);
    EXPECT_EQ(ligfoam::dem::stepsBetweenSnapshots(50, 1e-6), 20000);
    try {
        ligfoam::dem::stepsBetweenSnapshots(50, 3e-6);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("the interval is 6666.67 DEM steps; it must be a whole number"),
                  std::string::npos) << e.what();
    }
}
