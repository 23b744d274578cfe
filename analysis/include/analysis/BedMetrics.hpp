#pragma once
// The comparison metrics of docs/physics.md §5 on thickness-averaged plane frames (no I/O).
//
// - FieldAverager: time-averaged alpha_s per cell (plain mean over frames) and time-averaged
//   solids velocity per cell, solids-weighted: sum_t alpha v / sum_t alpha (a Favre mean; the
//   DEM's cells are sometimes empty, and the mean solids flux is then <alpha v> = <alpha> <v>).
//   Cells that never held solids get NaN velocity. And the variance of alpha_s over the frames
//   per cell (population variance, <alpha^2> - <alpha>^2): a bubbling cell's is large, a
//   homogeneous layer's near 0, whatever their mean.
// - holdUpProfile: alpha_s averaged over x per row (time-averaged map in, profile out).
// - rowAtHeight / convectionCellCount: the vertical velocity across x at a height, and the
//   number of convection cells = number of sign changes of that profile, ignoring values within
//   a dead band |v| <= deadBand and NaN (a wall-down, centre-up profile - + - has 2 changes:
//   2 cells; - + - + - has 4).
// - findBubbles: cells with alpha_s < threshold, 4- or 8-connected regions; regions touching
//   the top row (the freeboard and bubbles erupting into it) and regions smaller than
//   minCells are left out. D_b = sqrt(4 area / pi), centroid = mean cell centre.
// - trackBubbles: pairs bubbles of consecutive frames: mutual nearest centroids within
//   maxSpeed * dt and area ratio <= maxAreaRatio (larger changes are coalescence or splitting);
//   rise velocity = centroid dy / dt, D_b and height the pair's means.
// - binStatistics: mean, sample standard deviation and count of values by bins of a key.
#include "analysis/PlaneFields.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace ligfoam::analysis {

class FieldAverager {
public:
    explicit FieldAverager(const PlaneGrid& grid);
    void add(const PlaneFrame& frame);
    std::size_t frames() const { return frames_; }
    std::vector<double> meanSolidsFraction() const;
    std::vector<double> solidsFractionVariance() const;
    std::vector<double> meanVelocityX() const;   // NaN where no solids in any frame
    std::vector<double> meanVelocityY() const;

private:
    PlaneGrid grid_;
    std::size_t frames_ = 0;
    std::vector<double> sumAlpha_, sumAlphaSquared_, sumFluxX_, sumFluxY_;
};

std::vector<double> holdUpProfile(const PlaneGrid& grid, const std::vector<double>& solidsFraction);

// Row whose cell holds `height`; throws CompareError when it is outside (0, H).
int rowAtHeight(const PlaneGrid& grid, double height);
std::vector<double> rowValues(const PlaneGrid& grid, const std::vector<double>& field, int row);

int convectionCellCount(const std::vector<double>& verticalVelocity, double deadBand);

// Height [m] where the profile last falls from >= level to < level going up (linear
// interpolation between row centres); NaN if it never does.
double surfaceHeight(const PlaneGrid& grid, const std::vector<double>& holdUp, double level);

struct Bubble {
    double area;        // [m^2]
    double diameter;    // D_b = sqrt(4 area / pi) [m]
    double centroidX;   // [m]
    double centroidY;   // [m]
    int cells;
};

struct BubbleOptions {
    double threshold = 0.3;   // alpha_s below this is bubble
    int connectivity = 4;     // 4 or 8
    int minCells = 4;         // smaller regions are not counted
};

std::vector<Bubble> findBubbles(const PlaneGrid& grid, const std::vector<double>& solidsFraction,
                                const BubbleOptions& options);

struct TrackOptions {
    double maxSpeed = 1.5;        // [m/s]: farthest centroid displacement per dt
    double maxAreaRatio = 1.5;    // larger/smaller area of a pair
    int minFrames = 3;            // a bubble's path needs this many frames for a fitted rise velocity
};

struct BubbleTrack {
    double diameter;   // [m]
    double height;     // [m]
    double riseVelocity;   // [m/s]
};

std::vector<BubbleTrack> trackBubbles(const std::vector<Bubble>& before, const std::vector<Bubble>& after,
                                      double dt, const TrackOptions& options);

// The pairs (index in before, index in after) that trackBubbles makes.
std::vector<std::pair<std::size_t, std::size_t>> pairBubbles(const std::vector<Bubble>& before,
                                                             const std::vector<Bubble>& after, double dt,
                                                             const TrackOptions& options);

struct BinStatistics {
    std::vector<double> edges;    // n + 1
    std::vector<double> mean;     // n (NaN if empty)
    std::vector<double> stdDev;   // n (NaN if fewer than 2)
    std::vector<long> count;      // n
};

// Bins [edges[i], edges[i+1]); keys outside the edges are not counted.
BinStatistics binStatistics(const std::vector<double>& keys, const std::vector<double>& values,
                            const std::vector<double>& edges);

// Edges lo, lo + width, ... up to the first edge >= hi.
std::vector<double> uniformEdges(double lo, double hi, double width);

// Least-squares k of v = k sqrt(g D) through the origin; NaN without tracks.
double riseCoefficient(const std::vector<BubbleTrack>& tracks, double gravity);

}  // namespace ligfoam::analysis
