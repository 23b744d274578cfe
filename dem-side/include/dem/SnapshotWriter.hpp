#pragma once
// Particle snapshots to HDF5 (schema: coupling/ParticleSnapshotSchema.hpp, docs/snapshot-schema.md)
// with an XDMF 2 sidecar for ParaView: open the .xdmf with ParaView's "XDMF Reader" (checked with
// ParaView 5.11: every frame, all fields; its Xdmf3 readers reject the HyperSlab items). Every rank writes its own particles collectively with
// parallel HDF5 (MPI-IO): no rank ever holds more than its own particles. Each frame is flushed
// before writeFrame returns, so a crash keeps every earlier frame.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/ParticleBatch.hpp"

namespace ligfoam::dem {

class SnapshotWriter {
public:
    // Creates `file` (it must not exist: earlier output is never overwritten) and
    // `file` with extension .xdmf beside it. `caseJson` is a JSON object of the case parameters,
    // stored as the root attribute "case". Collective over `comm`.
    SnapshotWriter(MPI_Comm comm, const std::filesystem::path& file, const std::string& caseJson,
                   const std::array<double, 3>& bedSize);
    // Resumes `file` (written by this class) after a crash: keeps its first `keepFrames` frames
    // (those of the checkpoint the run resumes from), drops any written after them, and rewrites
    // the XDMF sidecar to match; new frames are appended. Throws std::runtime_error, naming the
    // file, if it is not a snapshot file of this schema or holds fewer than `keepFrames` frames.
    // Collective over `comm`.
    struct Resume {
        std::int64_t keepFrames;
    };
    SnapshotWriter(MPI_Comm comm, const std::filesystem::path& file, Resume resume);
    ~SnapshotWriter();
    SnapshotWriter(const SnapshotWriter&) = delete;
    SnapshotWriter& operator=(const SnapshotWriter&) = delete;

    // Appends one frame: this rank's particles, at simulated time `time` [s] and DEM `step`.
    // Collective: every rank calls it, with zero particles if it has none.
    void writeFrame(double time, std::int64_t step, const coupling::ParticleBatch& local);

    std::int64_t frameCount() const { return frames_; }
    const std::filesystem::path& file() const { return file_; }

private:
    void writeXdmfHeader() const;
    void appendXdmfFrame(double time, std::int64_t offset, std::int64_t count) const;

    MPI_Comm comm_;
    std::filesystem::path file_;
    std::filesystem::path xdmf_;
    std::int64_t fileId_ = -1;  // hid_t, kept opaque here
    std::int64_t frames_ = 0;
    std::int64_t rows_ = 0;     // particle rows written so far
};

// DEM steps between two snapshots at `rateHz` with DEM step `timeStep` [s]. Throws
// std::invalid_argument (naming both values) unless 1/(rate dt) is a whole number to 1e-9.
std::int64_t stepsBetweenSnapshots(double rateHz, double timeStep);

}  // namespace ligfoam::dem
