#pragma once
// Streaming reader of the HDF5 particle snapshots (coupling/ParticleSnapshotSchema.hpp), frame
// by frame. The constructor checks the schema name and version, the bed size, every dataset's
// presence, type class and shape, and the frame table (equal lengths, at least one frame,
// every frame inside the particle rows); each failure is a CalibrationError naming the file
// and the dataset or attribute.
#include "analysis/SlabGrid.hpp"
#include "analysis/WallSampler.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ligfoam::analysis {

struct FrameRecord {
    double time;
    std::int64_t step;
    std::int64_t offset;
    std::int64_t count;
};

// Buffers of one frame, reused between frames.
struct ParticleFrameBuffer {
    std::vector<double> position, velocity, diameter;
    ParticleFrameView view() const {
        return ParticleFrameView{position.data(), velocity.data(), diameter.data(), diameter.size()};
    }
};

class SnapshotReader {
public:
    explicit SnapshotReader(const std::string& path);
    ~SnapshotReader();
    SnapshotReader(const SnapshotReader&) = delete;
    SnapshotReader& operator=(const SnapshotReader&) = delete;

    const std::string& path() const { return path_; }
    BedSize bedSize() const { return bed_; }
    const std::string& caseJson() const { return caseJson_; }   // "{}" if the attribute is absent
    std::size_t frameCount() const { return frames_.size(); }
    const FrameRecord& frame(std::size_t i) const { return frames_[i]; }

    void readFrame(std::size_t i, ParticleFrameBuffer& buffer) const;

private:
    std::string path_;
    std::int64_t file_ = -1;   // hid_t
    std::int64_t positionSet_ = -1, velocitySet_ = -1, diameterSet_ = -1;
    BedSize bed_{};
    std::string caseJson_ = "{}";
    std::vector<FrameRecord> frames_;
    std::int64_t rows_ = 0;
};

}  // namespace ligfoam::analysis
