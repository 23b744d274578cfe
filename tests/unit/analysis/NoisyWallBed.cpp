#include "NoisyWallBed.hpp"

#include <cmath>
#include <random>

namespace ligfoam::analysis::testing {

namespace {

constexpr double pi = 3.14159265358979323846;

struct Geometry {
    int nx, ny;
    double dx, dy, delta, radius;
};

Geometry geometryOf(const NoisyWallBedSpec& s) {
    const double cell = 0.01 / 3.0;   // the calibration's default cell
    Geometry g{};
    g.nx = static_cast<int>(std::lround(s.bed.width / cell));
    g.ny = static_cast<int>(std::lround(s.bed.height / cell));
    g.dx = s.bed.width / g.nx;
    g.dy = s.bed.height / g.ny;
    g.delta = s.bed.thickness / 6.0;
    g.radius = 0.5 * s.particleDiameter;
    return g;
}

// Spheres in the wall slab: Binomial(k, 1/2) conditioned on 1 .. k - 1.
int wallSlabSpheres(int k, std::mt19937_64& rng) {
    std::binomial_distribution<int> split(k, 0.5);
    for (;;) {
        const int n = split(rng);
        if (n >= 1 && n <= k - 1) return n;
    }
}

}  // namespace

double noisyBedSolidsFraction(const NoisyWallBedSpec& spec, int spheres) {
    const Geometry g = geometryOf(spec);
    return spheres * pi * std::pow(spec.particleDiameter, 3) / 6.0 / (g.dx * g.dy * 2.0 * g.delta);
}

double noisyBedNoise(const NoisyWallBedSpec& spec, double alpha) {
    return spec.sigmaDense + (spec.sigmaDilute - spec.sigmaDense) * (1.0 - alpha / 0.65);
}

double noisyBedTrueSlip(const NoisyWallBedSpec& spec, double alpha) { return spec.A * std::log(alpha) + spec.B; }

NoisyFrame makeNoisyFrame(const NoisyWallBedSpec& spec, int frameIndex) {
    const Geometry g = geometryOf(spec);
    const double r = g.radius, z = spec.bed.thickness;
    std::mt19937_64 rng(spec.seed * 7919ULL + 104729ULL * static_cast<std::uint64_t>(frameIndex));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<std::size_t> pickK(0, spec.spheresPerWallCell.size() - 1);
    std::normal_distribution<double> gauss(0.0, 1.0);
    NoisyFrame f;
    const auto place = [&](int ix, int iy, double zc, double vy) {
        f.position.insert(f.position.end(), {ix * g.dx + r + (g.dx - 2 * r) * unit(rng),
                                             iy * g.dy + r + (g.dy - 2 * r) * unit(rng), zc});
        f.velocity.insert(f.velocity.end(), {0.0, vy, 0.0});
        f.diameter.push_back(spec.particleDiameter);
    };
    for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
            for (int wall = 0; wall < 2; ++wall) {
                const int k = spec.spheresPerWallCell[pickK(rng)];
                const double alpha = noisyBedSolidsFraction(spec, k);
                const double h = noisyBedTrueSlip(spec, alpha) / z;
                const double sigma = noisyBedNoise(spec, alpha);
                const double vw = spec.wallVelocityMean + spec.wallVelocitySpread * gauss(rng);
                const int inWallSlab = wallSlabSpheres(k, rng);
                for (int p = 0; p < k; ++p) {
                    const double d = p < inWallSlab ? r + (g.delta - r) * unit(rng)
                                                    : g.delta + (g.delta - r) * unit(rng);
                    place(ix, iy, wall == 0 ? d : z - d, vw * (1.0 + h * d) + sigma * gauss(rng));
                }
            }
            for (int p = 0; p < 4; ++p) place(ix, iy, 2 * g.delta + r + (2 * g.delta - 2 * r) * unit(rng), 0.0);
        }
    }
    return f;
}

double paperExpectedSlip(const NoisyWallBedSpec& spec, int spheres, bool noise, int draws) {
    const Geometry g = geometryOf(spec);
    const double r = g.radius, z = spec.bed.thickness;
    const double alpha = noisyBedSolidsFraction(spec, spheres);
    const double h = noisyBedTrueSlip(spec, alpha) / z;
    const double sigma2 = noise ? std::pow(noisyBedNoise(spec, alpha), 2) : 0.0;
    std::mt19937_64 rng(0x5eedULL + static_cast<std::uint64_t>(spheres));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // the pair's signal is V_w a and V_w b; its noise (q_xx, q_xy) comes from the slab means
    double ea = 0.0, eb = 0.0, eab = 0.0, eaa = 0.0, qxx = 0.0, qxy = 0.0;
    for (int i = 0; i < draws; ++i) {
        const int n1 = wallSlabSpheres(spheres, rng), n2 = spheres - n1;
        double d1 = 0.0, d2 = 0.0;
        for (int p = 0; p < n1; ++p) d1 += (r + (g.delta - r) * unit(rng)) / n1;
        for (int p = 0; p < n2; ++p) d2 += (g.delta + (g.delta - r) * unit(rng)) / n2;
        const double a = 1.0 + h * (1.5 * d1 - 0.5 * d2), b = h * (d2 - d1) / g.delta;
        ea += a / draws;
        eb += b / draws;
        eab += a * b / draws;
        eaa += a * a / draws;
        qxx += sigma2 * (2.25 / n1 + 0.25 / n2) / draws;
        qxy += -sigma2 * (1.5 / n1 + 0.5 / n2) / g.delta / draws;
    }
    const double mean = spec.wallVelocityMean, m2 = spec.wallVelocitySpread * spec.wallVelocitySpread + mean * mean;
    const double covariance = m2 * eab - mean * mean * ea * eb + qxy;
    const double variance = m2 * eaa - mean * mean * ea * ea + qxx;
    return covariance / variance * z;
}

}  // namespace ligfoam::analysis::testing
