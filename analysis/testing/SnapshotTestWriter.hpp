#pragma once
// A small serial writer of the particle-snapshot schema (coupling/ParticleSnapshotSchema.hpp)
// for tests and benchmarks: it lays files out as the DEM writer does (flat, appendable particle
// datasets, one frame-table row per frame), and can plant the faults the reader must catch.
#include "analysis/SlabGrid.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ligfoam::analysis::testing {

struct SnapshotFrame {
    double time = 0.0;
    std::int64_t step = 0;
    std::vector<double> position;   // N x 3 [m]
    std::vector<double> velocity;   // N x 3 [m/s]
    std::vector<double> diameter;   // N [m]
};

struct SnapshotFaults {
    std::string schemaName;          // empty: the schema's name
    std::int64_t version = -1;       // < 0: the schema's version
    std::string omitDataset;         // e.g. "particles/velocity"
    std::int64_t dropParticleRows = 0;   // shrink /particles/* by this many rows at the end
    bool dropLastFrameTimeRow = false;   // /frames/time one row short
};

class SnapshotTestWriter {
public:
    SnapshotTestWriter(const std::string& path, const BedSize& bed, SnapshotFaults faults = {});
    ~SnapshotTestWriter();   // closes the file, applying the end-of-file faults
    SnapshotTestWriter(const SnapshotTestWriter&) = delete;
    SnapshotTestWriter& operator=(const SnapshotTestWriter&) = delete;

    void append(const SnapshotFrame& frame);

private:
    std::int64_t file_ = -1;
    SnapshotFaults faults_;
    std::int64_t rows_ = 0;
    std::int64_t frames_ = 0;
    std::int64_t nextId_ = 1;
};

}  // namespace ligfoam::analysis::testing
