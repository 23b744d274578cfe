#pragma once
// Streams the frames of a snapshot file through the calibration, one frame in memory at a time.
#include "analysis/Calibration.hpp"
#include "analysis/SnapshotReader.hpp"

namespace ligfoam::analysis {

struct FrameRange {
    long first = 0;    // first frame index
    long last = -1;    // last frame index (inclusive); -1: the last frame of the file
};

// Throws CalibrationError for an empty or out-of-file range (with the file's frame count).
CalibrationResult calibrateSnapshots(const SnapshotReader& reader, const CalibrationOptions& options,
                                     const FrameRange& range = {});

}  // namespace ligfoam::analysis
