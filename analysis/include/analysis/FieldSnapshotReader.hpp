#pragma once
// Reader of the HDF5 field snapshots of TFM runs (coupling/FieldSnapshotSchema.hpp), frame by
// frame. The constructor checks the schema name and version, bed_size, grid_cells, every
// dataset's presence, type class and shape, and that the fields hold every listed frame; each
// failure is a CompareError naming the file and the dataset or attribute.
#include "analysis/SlabGrid.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ligfoam::analysis {

class FieldSnapshotReader {
public:
    explicit FieldSnapshotReader(const std::string& path);
    ~FieldSnapshotReader();
    FieldSnapshotReader(const FieldSnapshotReader&) = delete;
    FieldSnapshotReader& operator=(const FieldSnapshotReader&) = delete;

    const std::string& path() const { return path_; }
    BedSize bedSize() const { return bed_; }
    int nx() const { return cells_[0]; }
    int ny() const { return cells_[1]; }
    int nz() const { return cells_[2]; }
    const std::string& caseJson() const { return caseJson_; }   // "{}" if absent
    std::size_t frameCount() const { return time_.size(); }
    double frameTime(std::size_t i) const { return time_[i]; }
    std::int64_t frameStep(std::size_t i) const { return step_[i]; }

    // alpha: nz*ny*nx values (index (iz*ny + iy)*nx + ix); velocity: 3 per cell.
    void readFrame(std::size_t i, std::vector<double>& alpha, std::vector<double>& velocity) const;

private:
    std::string path_;
    std::int64_t file_ = -1;   // hid_t
    std::int64_t alphaSet_ = -1, velocitySet_ = -1;
    BedSize bed_{};
    int cells_[3] = {0, 0, 0};
    std::string caseJson_ = "{}";
    std::vector<double> time_;
    std::vector<std::int64_t> step_;
};

}  // namespace ligfoam::analysis
