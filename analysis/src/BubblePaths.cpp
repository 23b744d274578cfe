#include "analysis/BubblePaths.hpp"

namespace ligfoam::analysis {

BubblePaths::BubblePaths(const TrackOptions& options) : options_(options) {}

void BubblePaths::add(double time, const std::vector<Bubble>& bubbles) {
    std::vector<std::vector<Point>> next(bubbles.size());
    std::vector<bool> continued(open_.size(), false);
    if (!previous_.empty()) {
        for (const auto& [i, j] : pairBubbles(previous_, bubbles, time - previousTime_, options_)) {
            next[j] = std::move(open_[i]);
            continued[i] = true;
        }
    }
    for (std::size_t i = 0; i < open_.size(); ++i) {
        if (!continued[i]) end(open_[i]);
    }
    for (std::size_t j = 0; j < bubbles.size(); ++j) {
        next[j].push_back(Point{time, bubbles[j].centroidY, bubbles[j].diameter});
    }
    open_ = std::move(next);
    previous_ = bubbles;
    previousTime_ = time;
}

void BubblePaths::breakPaths() {
    for (const auto& path : open_) end(path);
    open_.clear();
    previous_.clear();
}

const std::vector<BubbleTrack>& BubblePaths::finish() {
    breakPaths();
    return tracks_;
}

void BubblePaths::end(const std::vector<Point>& path) {
    if (path.empty()) return;
    ++finished_;
    if (static_cast<int>(path.size()) < options_.minFrames || path.size() < 2) return;
    const double n = static_cast<double>(path.size());
    double t = 0.0, y = 0.0, d = 0.0;
    for (const Point& p : path) {
        t += p.time;
        y += p.height;
        d += p.diameter;
    }
    t /= n;
    y /= n;
    double sty = 0.0, stt = 0.0;
    for (const Point& p : path) {
        sty += (p.time - t) * (p.height - y);
        stt += (p.time - t) * (p.time - t);
    }
    if (!(stt > 0.0)) return;
    tracks_.push_back(BubbleTrack{d / n, y, sty / stt});
}

}  // namespace ligfoam::analysis
