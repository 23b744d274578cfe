#include "analysis/NoiseCorrectedSlip.hpp"

#include <algorithm>
#include <cmath>

namespace ligfoam::analysis {

namespace {

void addScaled(NoiseMoments& m, double xx, double xy, double yy, double scale) {
    m.xx += scale * xx;
    m.xy += scale * xy;
    m.yy += scale * yy;
}

// sum + sign * other, field by field
void combine(NoiseMoments& m, const NoiseMoments& o, double sign) { addScaled(m, o.xx, o.xy, o.yy, sign); }

// One slab's share of the noise of a pair whose x and y take coefficients cx and cy of its mean:
// known (from its own variance) when it holds two or more particles, else per pooled variance.
void addSlabNoise(const WallSlabStats& s, double cx, double cy, NoiseMoments& known, NoiseMoments& perPooled) {
    const double xx = cx * cx, xy = cx * cy, yy = cy * cy;
    if (s.count >= 2) {
        addScaled(known, xx, xy, yy, s.velocityVariance / s.count);
    } else {
        addScaled(perPooled, xx, xy, yy, 1.0);
    }
}

std::size_t countClass(int count) { return static_cast<std::size_t>(std::clamp(count, 1, 5) - 1); }

// Known noise plus the pooled variances times their coefficients; false if a coefficient is set
// but its slab has no pooled variance.
bool totalNoise(const NoiseMoments& known, const NoiseMoments& perWall, const NoiseMoments& perInner, double wallVar,
                double innerVar, NoiseMoments& total) {
    const bool needWall = perWall.xx != 0.0 || perWall.yy != 0.0;
    const bool needInner = perInner.xx != 0.0 || perInner.yy != 0.0;
    if ((needWall && wallVar < 0.0) || (needInner && innerVar < 0.0)) return false;
    total = known;
    if (needWall) combine(total, NoiseMoments{perWall.xx * wallVar, perWall.xy * wallVar, perWall.yy * wallVar}, 1.0);
    if (needInner) {
        combine(total, NoiseMoments{perInner.xx * innerVar, perInner.xy * innerVar, perInner.yy * innerVar}, 1.0);
    }
    return true;
}

}  // namespace

void NoiseCorrectedSums::add(const WallSlabStats& a, const WallSlabStats& b, double solidsFraction,
                             double slabThickness) {
    const double u = b.meanVelocity - a.meanVelocity;
    const double w = a.meanVelocity * b.meanDistance - b.meanVelocity * a.meanDistance;
    const double d = b.meanDistance - a.meanDistance;
    n += 1.0;
    alpha += solidsFraction;
    ww += w * w;
    wd += w * d;
    dd += d * d;
    uw += u * w;
    ud += u * d;
    uu += u * u;
    // e_w = e_a d_b - e_b d_a, e_u = e_b - e_a
    addSlabNoise(a, b.meanDistance, -1.0, known, perPooledWall);
    addSlabNoise(b, -a.meanDistance, 1.0, known, perPooledInner);
    // the paper's e_x = 1.5 e_a - 0.5 e_b, e_y = (e_b - e_a) / Delta
    addSlabNoise(a, 1.5, -1.0 / slabThickness, paperKnown, paperPerPooledWall);
    addSlabNoise(b, -0.5, 1.0 / slabThickness, paperKnown, paperPerPooledInner);
    if (a.count >= 2) {
        wallSquares += (a.count - 1) * a.velocityVariance;
        wallDof += a.count - 1;
    }
    if (b.count >= 2) {
        innerSquares += (b.count - 1) * b.velocityVariance;
        innerDof += b.count - 1;
    }
    wallCounts[countClass(a.count)] += 1.0;
    innerCounts[countClass(b.count)] += 1.0;
}

namespace {

void combineSums(NoiseCorrectedSums& s, const NoiseCorrectedSums& o, double sign) {
    s.n += sign * o.n;
    s.alpha += sign * o.alpha;
    s.ww += sign * o.ww;
    s.wd += sign * o.wd;
    s.dd += sign * o.dd;
    s.uw += sign * o.uw;
    s.ud += sign * o.ud;
    s.uu += sign * o.uu;
    combine(s.known, o.known, sign);
    combine(s.perPooledWall, o.perPooledWall, sign);
    combine(s.perPooledInner, o.perPooledInner, sign);
    combine(s.paperKnown, o.paperKnown, sign);
    combine(s.paperPerPooledWall, o.paperPerPooledWall, sign);
    combine(s.paperPerPooledInner, o.paperPerPooledInner, sign);
    s.wallSquares += sign * o.wallSquares;
    s.wallDof += sign * o.wallDof;
    s.innerSquares += sign * o.innerSquares;
    s.innerDof += sign * o.innerDof;
    for (std::size_t i = 0; i < slabCountClasses; ++i) {
        s.wallCounts[i] += sign * o.wallCounts[i];
        s.innerCounts[i] += sign * o.innerCounts[i];
    }
}

}  // namespace

NoiseCorrectedSums& NoiseCorrectedSums::operator+=(const NoiseCorrectedSums& o) {
    combineSums(*this, o, 1.0);
    return *this;
}

NoiseCorrectedSums& NoiseCorrectedSums::operator-=(const NoiseCorrectedSums& o) {
    combineSums(*this, o, -1.0);
    return *this;
}

std::vector<NoiseCorrectedSums> binSumsOfFrames(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                                                std::size_t first, std::size_t end) {
    std::vector<NoiseCorrectedSums> sums(perFrameBins.empty() ? 0 : perFrameBins.front().size());
    for (std::size_t f = first; f < end; ++f) {
        for (std::size_t k = 0; k < sums.size(); ++k) sums[k] += perFrameBins[f][k];
    }
    return sums;
}

CorrectedLine noiseCorrectedLine(const NoiseCorrectedSums& s) {
    CorrectedLine line;
    line.points = static_cast<long>(s.n + 0.5);
    if (s.n < 3.0 || !(s.dd > 0.0)) {
        line.note = "fewer than 3 wall faces";
        return line;
    }
    NoiseMoments noise;
    if (!totalNoise(s.known, s.perPooledWall, s.perPooledInner, s.pooledWallVariance(), s.pooledInnerVariance(),
                    noise)) {
        line.note = "single-particle slab cells but no cell of two to measure their noise";
        return line;
    }
    // moment-corrected normal equations of u = h w + c D
    const double m00 = s.ww - noise.xx, m01 = s.wd, m11 = s.dd;
    const double r0 = s.uw - noise.xy, r1 = s.ud;
    const double det = m00 * m11 - m01 * m01;
    const double rawDet = s.ww * s.dd - s.wd * s.wd;
    if (!(m00 > 0.0 && det > 0.0 && rawDet > 0.0)) {
        line.note = "the particle noise takes up all of V_wall's spread";
        return line;
    }
    line.slope = (r0 * m11 - m01 * r1) / det;
    line.intercept = (m00 * r1 - m01 * r0) / det;
    line.signalShare = det / rawDet;
    line.valid = true;
    return line;
}

std::vector<double> jackknifeSlopeErrors(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                                         const std::vector<NoiseCorrectedSums>& total) {
    const std::size_t frames = perFrameBins.size();
    std::vector<double> errors(total.size(), -1.0);
    if (frames < 2) return errors;
    for (std::size_t k = 0; k < total.size(); ++k) {
        const CorrectedLine full = noiseCorrectedLine(total[k]);
        if (!full.valid) continue;
        std::vector<double> slopes;
        slopes.reserve(frames);
        bool valid = true;
        for (std::size_t f = 0; f < frames && valid; ++f) {
            if (perFrameBins[f][k].n == 0.0) {
                slopes.push_back(full.slope);
                continue;
            }
            NoiseCorrectedSums rest = total[k];
            rest -= perFrameBins[f][k];
            const CorrectedLine line = noiseCorrectedLine(rest);
            valid = line.valid;
            slopes.push_back(line.slope);
        }
        if (!valid) continue;
        double mean = 0.0;
        for (double h : slopes) mean += h / static_cast<double>(frames);
        double squares = 0.0;
        for (double h : slopes) squares += (h - mean) * (h - mean);
        errors[k] = std::sqrt(squares * static_cast<double>(frames - 1) / static_cast<double>(frames));
    }
    return errors;
}

bool paperNoiseBias(const NoiseCorrectedSums& s, double paperSxx, double paperSxy, double& bias) {
    NoiseMoments noise;
    if (s.n < 3.0 || !(paperSxx > 0.0) ||
        !totalNoise(s.paperKnown, s.paperPerPooledWall, s.paperPerPooledInner, s.pooledWallVariance(),
                    s.pooledInnerVariance(), noise)) {
        return false;
    }
    // centring about the bin's means takes 1/n of each point's noise with it
    const double f = 1.0 - 1.0 / s.n;
    const double denominator = paperSxx - f * noise.xx;
    if (!(denominator > 0.0)) return false;
    bias = paperSxy / paperSxx - (paperSxy - f * noise.xy) / denominator;
    return true;
}

}  // namespace ligfoam::analysis
