#include "analysis/CalibrateSnapshots.hpp"

#include "analysis/CalibrationError.hpp"

#include <fmt/format.h>

namespace ligfoam::analysis {

CalibrationResult calibrateSnapshots(const SnapshotReader& reader, const CalibrationOptions& options,
                                     const FrameRange& range) {
    validateOptions(options);
    const long frames = static_cast<long>(reader.frameCount());
    const long last = range.last < 0 ? frames - 1 : range.last;
    if (range.first < 0 || range.first > last || last >= frames) {
        throw CalibrationError(fmt::format("'{}': frame range [{}, {}] is not inside the file's {} frames [0, {}]",
                                           reader.path(), range.first, range.last, frames, frames - 1));
    }
    const SlabGrid grid = SlabGrid::fromBed(reader.bedSize(), options.nominalCellSize, options.slabCount);
    CalibrationAccumulator accumulator(grid, options);
    ParticleFrameBuffer buffer;
    for (long f = range.first; f <= last; ++f) {
        reader.readFrame(static_cast<std::size_t>(f), buffer);
        accumulator.addFrame(buffer.view());
    }
    return accumulator.finish();
}

}  // namespace ligfoam::analysis
