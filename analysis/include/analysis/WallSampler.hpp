#pragma once
// One frame of particles -> the wall-face samples of docs/physics.md §3 (no I/O).
//
// Per slab cell: particle count and the arithmetic mean of V_y over the centres inside it.
// Per x-y cell: alpha_s of the wall region of each wall and of the whole column, from the exact
// sphere-box intersection volume (coupling/SphereBoxVolume).
// Per wall face (front z = 0: slabs 1, 2; rear z = Z: slabs 6, 5; n into the bed):
//   V_wall = 1.5 V_1 - 0.5 V_2,   (dV_y/dn)_wall = (V_2 - V_1) / Delta,
// unless the cell is excluded: centre closer than the distributor exclusion to y = 0; centre
// within the surface exclusion below the local surface (top of the highest cell of the column
// whose full-thickness alpha_s >= the surface threshold) or above it; a column with no such
// cell; fewer than the minimum particle count in either wall slab.
#include "analysis/CalibrationOptions.hpp"
#include "analysis/NoiseCorrectedSlip.hpp"
#include "analysis/SlabGrid.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ligfoam::analysis {

namespace detail {
struct SphereSetup;
struct VolumeJobs;   // the wedges and corners waiting for the batched kernel (WallSampler.cpp)
}

// Borrowed particle arrays of one frame: position and velocity row-major N x 3 [m], [m/s],
// diameter N [m].
struct ParticleFrameView {
    const double* position = nullptr;
    const double* velocity = nullptr;
    const double* diameter = nullptr;
    std::size_t count = 0;
};

enum class Wall { front, rear };

struct WallSample {
    double solidsFraction;   // alpha_s of the wall region
    double wallVelocity;     // V_wall [m/s]
    double wallGradient;     // (dV_y/dn)_wall [1/s], n into the bed
    int ix;
    int iy;
    Wall wall;
    WallSlabStats wallSlab, innerSlab;   // the two slab cells, for the noise-corrected estimator
};

struct ExclusionCounts {
    long distributor = 0;       // wall faces near the distributor
    long surface = 0;           // wall faces near or above the local surface
    long emptyColumn = 0;       // wall faces of columns without a surface cell
    long fewParticles = 0;      // wall faces with a wall slab below the minimum count
    long accepted = 0;
    long particlesOutside = 0;  // centres outside the bed (clamped into the nearest cell)
};

class WallSampler {
public:
    WallSampler(const SlabGrid& grid, const CalibrationOptions& options);
    ~WallSampler();
    WallSampler(WallSampler&&) noexcept;
    WallSampler& operator=(WallSampler&&) noexcept;

    // Bins one frame and returns the accepted wall-face samples (valid until the next call).
    // Throws CalibrationError for a particle with a non-positive diameter, a diameter not
    // smaller than the cell, or a non-finite position (the row is named).
    const std::vector<WallSample>& sampleFrame(const ParticleFrameView& frame);

    const ExclusionCounts& exclusions() const { return exclusions_; }   // summed over frames
    const SlabGrid& grid() const { return grid_; }

    // The last frame's binning, for tests and diagnostics.
    int slabParticleCount(int ix, int iy, int slab) const { return count_[grid_.slabCell(ix, iy, slab)]; }
    double slabMeanVelocity(int ix, int iy, int slab) const;
    double wallSolidsFraction(Wall wall, int ix, int iy) const;
    double columnSolidsFraction(int ix, int iy) const;
    int surfaceRow(int ix) const { return surfaceRow_[static_cast<std::size_t>(ix)]; }   // -1: none

private:
    void addVolume(const detail::SphereSetup& setup, std::size_t row, double zCentre, double radius);
    void addVolumeByBoxes(const double* centre, double radius);
    void addBeyond(int plane, double zCentre, double inverseRadius, double r3, double xDistance, double yDistance,
                   bool cutX, bool cutY, const std::uint32_t* columns);
    void addBeyondOfSetup(const detail::SphereSetup& setup, std::size_t row);
    void queueBeyond(std::uint32_t target, std::uint32_t source, double distance, double cap, double xDistance,
                     double yDistance, double r3, bool cutX, bool cutY, const std::uint32_t* columns);
    void flushJobs();
    void flushJobsIfNearlyFull();   // room for a plane's two wedges and its corner
    double columnVolume(std::size_t column) const;   // [m^3], the three bands' sum
    void collectSamples();
    WallSlabStats slabStats(int ix, int iy, int slab, Wall wall) const;

    SlabGrid grid_;
    CalibrationOptions options_;
    double inverseDx_, inverseDy_, inverseDz_;   // [1/m]
    double wallRegionDepth_;   // 2 Delta or Delta
    std::vector<int> count_;
    std::vector<double> sumVy_;
    std::vector<double> sumVy2_;   // sum of V_y^2 [m^2/s^2], for the within-cell variance
    std::vector<double> sumZ_;     // sum of the centres' z [m], for their mean distance from the wall
    // Sphere volume per x-y cell and z band (front [0, D], middle, rear [Z - D, Z]), band after
    // band, each followed by discard slots for addVolume's empty pieces; a fourth band after
    // them takes the pieces outside the bed (z < 0, z > Z) and the zeros of spheres that
    // straddle no plane.
    static constexpr std::size_t discardSlots = 3;
    static constexpr int discardBand = 3;
    std::size_t bandStride_;
    std::vector<double> bandVolume_;
    double planes_[4];   // the bands' faces: 0, D, Z - D, Z [m]
    std::unique_ptr<detail::VolumeJobs> jobs_;
    std::vector<int> surfaceRow_;
    std::vector<WallSample> samples_;
    ExclusionCounts exclusions_;
};

}  // namespace ligfoam::analysis
