#pragma once
// Per-bin regression of (dV_y/dn)_wall on V_wall and the fit h_w Z = A ln alpha_s + B
// (docs/physics.md §3), as maths without I/O.
#include <cstddef>
#include <vector>

namespace ligfoam::analysis {

// Mergeable sufficient statistics of (x, y) pairs plus the mean alpha_s of the points
// (Chan et al.'s pairwise update: stable for large counts and for merging per-frame sums).
struct RegressionSums {
    double n = 0.0;
    double meanX = 0.0, meanY = 0.0, meanAlpha = 0.0;
    double sxx = 0.0, syy = 0.0, sxy = 0.0;   // centred sums of squares and products

    void add(double x, double y, double alpha);
    void merge(const RegressionSums& other);
};

// perFrameBins[f][k] merged over frames [first, end): one RegressionSums per bin.
std::vector<RegressionSums> binSumsOfFrames(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                                            std::size_t first, std::size_t end);

// Ordinary least squares with intercept, y = slope x + intercept.
struct LineFit {
    long points = 0;
    double slope = 0.0;
    double intercept = 0.0;
    double slopeStandardError = 0.0;   // sqrt(residual variance / Sxx), residual variance over n - 2
    double rSquared = 0.0;
    bool valid = false;                // n >= 3 and Sxx > 0
};
LineFit ordinaryLeastSquares(const RegressionSums& sums);

// alpha_s bins [low + k width, low + (k + 1) width), k = 0 .. count - 1.
struct AlphaBins {
    double low = 0.05;
    double width = 0.05;
    int count = 12;

    static AlphaBins fromRange(double low, double high, double width);
    int index(double alpha) const;   // -1 outside
    double lower(int k) const { return low + k * width; }
    double upper(int k) const { return low + (k + 1) * width; }
};

// One bin's normalised slip coefficient h_w Z and its standard error.
struct BinPoint {
    double meanAlpha;
    double normalizedSlip;   // h_w Z [-]
    double standardError;
};

// Weighted (1/SE^2) least squares of h_w Z = A ln alpha + B. Standard errors from the bin errors
// taken as known: cov = (X^T W X)^-1; chiSquared / degreesOfFreedom says how well they hold.
struct LogLawFit {
    double A = 0.0, B = 0.0;
    double standardErrorA = 0.0, standardErrorB = 0.0, covarianceAB = 0.0;
    double chiSquared = 0.0;
    int degreesOfFreedom = 0;
    int bins = 0;
};
// Needs >= 3 points with positive errors (the caller selects the bins and reports the rest).
LogLawFit fitLogLaw(const std::vector<BinPoint>& points);

// Per-bin fits and the log-law fit from per-bin sums: bins with fewer than minPoints points or
// a degenerate regression are left out. Returns false (fit untouched) with fewer than 3 bins.
struct BinnedFit {
    std::vector<LineFit> lines;   // one per bin
    std::vector<bool> used;       // bin enters the log-law fit
    LogLawFit fit;
    bool fitted = false;
};
BinnedFit fitBins(const std::vector<RegressionSums>& binSums, long minPoints, double bedThickness);

}  // namespace ligfoam::analysis
