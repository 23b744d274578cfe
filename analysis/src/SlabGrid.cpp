#include "analysis/SlabGrid.hpp"

#include "analysis/CalibrationError.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ligfoam::analysis {

SlabGrid SlabGrid::fromBed(const BedSize& bed, double nominalCellSize, int slabCount) {
    if (!(bed.width > 0.0 && bed.height > 0.0 && bed.thickness > 0.0)) {
        throw CalibrationError(fmt::format("bed size [{} {} {}] m: every dimension must be > 0", bed.width,
                                           bed.height, bed.thickness));
    }
    SlabGrid g;
    g.bed = bed;
    g.nx = static_cast<int>(std::lround(bed.width / nominalCellSize));
    g.ny = static_cast<int>(std::lround(bed.height / nominalCellSize));
    g.slabs = slabCount;
    if (g.nx < 1 || g.ny < 1) {
        throw CalibrationError(fmt::format("bed {} x {} m with cell size {} m gives {} x {} cells; need >= 1 each",
                                           bed.width, bed.height, nominalCellSize, g.nx, g.ny));
    }
    g.dx = bed.width / g.nx;
    g.dy = bed.height / g.ny;
    g.dz = bed.thickness / slabCount;
    return g;
}

}  // namespace ligfoam::analysis
