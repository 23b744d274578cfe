#pragma once
// Bubble paths over many frames, for rise velocities fitted over several frames instead of one
// frame-pair difference (a centroid jitters by a fraction of a cell from frame to frame; over a
// path of n frames the fitted slope's error falls as n^-1.5, a pair's does not fall at all).
//
// Frames come in time order. Each frame's bubbles are linked to the previous frame's by
// pairBubbles' rule (mutual nearest centroids within reach, areas alike); a bubble that is not
// linked ends its path, and one that is new starts one. A gap (breakPaths) ends every path. A
// finished path of at least TrackOptions::minFrames frames gives one BubbleTrack: the least-squares
// slope of centroid height on time, the path's mean D_b and mean height.
#include "analysis/BedMetrics.hpp"

#include <vector>

namespace ligfoam::analysis {

class BubblePaths {
public:
    explicit BubblePaths(const TrackOptions& options);
    void add(double time, const std::vector<Bubble>& bubbles);
    void breakPaths();
    // Ends the open paths; the tracks of every finished path so far, in the order they ended.
    const std::vector<BubbleTrack>& finish();
    std::size_t pathCount() const { return finished_; }   // paths ended, long enough or not

private:
    struct Point {
        double time, height, diameter;
    };
    void end(const std::vector<Point>& path);

    TrackOptions options_;
    double previousTime_ = 0.0;
    std::vector<Bubble> previous_;
    std::vector<std::vector<Point>> open_;   // open_[k]: the path of previous_[k]
    std::vector<BubbleTrack> tracks_;
    std::size_t finished_ = 0;
};

}  // namespace ligfoam::analysis
