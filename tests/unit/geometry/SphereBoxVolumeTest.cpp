// Exact sphere-box intersection volume: closed forms, an independent quadrature, Monte Carlo,
// and the partition of unity over tilings (the property the void fraction relies on).
#include "coupling/SphereBoxVolume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace {

using ligfoam::coupling::AxisAlignedBox;
using ligfoam::coupling::Point3;
using ligfoam::coupling::sphereBoxVolume;
using ligfoam::coupling::sphereOrthantVolume;
using ligfoam::coupling::sphereVolume;

constexpr double pi = 3.14159265358979323846;
constexpr double inf = std::numeric_limits<double>::infinity();
// 1e-13 relative: closed forms in double precision; the kernel differences O(R^3) terms, so a
// few ulps of 4/3 pi R^3 are the floor.
constexpr double closedFormTol = 1e-13;

const Point3 centre{0.3e-3, -0.2e-3, 1.1e-3};
const double radius = 0.57e-3;   // the bed's 1.14 mm glass spheres

AxisAlignedBox around(const Point3& lo, const Point3& hi) {
    return AxisAlignedBox{{centre[0] + lo[0], centre[1] + lo[1], centre[2] + lo[2]},
                          {centre[0] + hi[0], centre[1] + hi[1], centre[2] + hi[2]}};
}

// Zone of a ball between the planes z0 < z1 (offsets from the centre, |z| <= R).
double zoneVolume(double r, double z0, double z1) {
    return pi * (r * r * (z1 - z0) - (z1 * z1 * z1 - z0 * z0 * z0) / 3.0);
}

TEST(SphereBoxVolume, sphereInsideBoxIsWholeSphere) {
    const double v = sphereBoxVolume(centre, radius, around({-1e-3, -2e-3, -0.6e-3}, {0.58e-3, 1e-3, 5e-3}));
    EXPECT_NEAR(v, 4.0 / 3.0 * pi * std::pow(radius, 3), closedFormTol * sphereVolume(radius));
}

TEST(SphereBoxVolume, disjointAndEmptyBoxesAreZero) {
    EXPECT_EQ(sphereBoxVolume(centre, radius, around({0.58e-3, -1e-3, -1e-3}, {1e-3, 1e-3, 1e-3})), 0.0);
    EXPECT_EQ(sphereBoxVolume(centre, radius, around({0.1e-3, -1e-3, -1e-3}, {0.1e-3, 1e-3, 1e-3})), 0.0);
    EXPECT_EQ(sphereBoxVolume(centre, radius, around({0.2e-3, -1e-3, -1e-3}, {0.1e-3, 1e-3, 1e-3})), 0.0);
}

TEST(SphereBoxVolume, oneFaceCutsACap) {
    for (double offset : {-0.5e-3, -0.2e-3, 0.0, 0.13e-3, 0.4e-3, 0.56e-3}) {
        const double h = radius - offset;   // cap height beyond the plane z = offset
        const double exact = pi * h * h * (3.0 * radius - h) / 3.0;
        const double v = sphereBoxVolume(centre, radius, around({-1e-3, -1e-3, offset}, {1e-3, 1e-3, 1e-3}));
        EXPECT_NEAR(v, exact, closedFormTol * sphereVolume(radius)) << "offset " << offset;
    }
}

TEST(SphereBoxVolume, twoParallelFacesCutAZone) {
    const double v = sphereBoxVolume(centre, radius, around({-1e-3, -1e-3, -0.31e-3}, {1e-3, 1e-3, 0.22e-3}));
    EXPECT_NEAR(v, zoneVolume(radius, -0.31e-3, 0.22e-3), closedFormTol * sphereVolume(radius));
}

TEST(SphereBoxVolume, twoFacesThroughTheCentreCutAQuarterAndThreeAnEighth) {
    const double whole = sphereVolume(radius);
    EXPECT_NEAR(sphereBoxVolume(centre, radius, around({0, 0, -1e-3}, {1e-3, 1e-3, 1e-3})), whole / 4,
                closedFormTol * whole);
    EXPECT_NEAR(sphereBoxVolume(centre, radius, around({-1e-3, 0, 0}, {0, 1e-3, 1e-3})), whole / 8,
                closedFormTol * whole);
}

// Edge cut off-centre: { x >= a, y >= b } of a ball, by the 2D area integrated in z.
// Independent of the kernel: area of a disc (radius rho) with x >= a, y >= b from Green's
// theorem, integrated over z with Simpson's rule after z = zm - (zm - c)(1 - t)^2, which removes
// the square-root behaviour at the top end.
double discQuadrantArea(double rho, double a, double b) {
    if (a * a + b * b >= rho * rho) {
        return 0.0;
    }
    const double xb = std::sqrt(rho * rho - b * b);
    const double ya = std::sqrt(rho * rho - a * a);
    const double phi1 = std::atan2(ya, a);
    const double phi2 = std::atan2(b, xb);
    return 0.5 * (rho * rho * (phi1 - phi2) - b * xb - a * ya + 2.0 * a * b);
}

double quadratureCorner(double a, double b, double c) {   // unit ball, a, b, c >= 0
    const double zm = std::sqrt(std::max(0.0, 1.0 - a * a - b * b));
    if (c >= zm) {
        return 0.0;
    }
    const int n = 20000;   // even; the error at n/2 is below 1e-12 (checked by halving)
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        const double z = zm - (zm - c) * (1.0 - t) * (1.0 - t);
        const double dzdt = 2.0 * (zm - c) * (1.0 - t);
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * discQuadrantArea(std::sqrt(std::max(0.0, 1.0 - z * z)), a, b) * dzdt;
    }
    return sum / (3.0 * n);
}

TEST(SphereBoxVolume, edgeAndCornerAgreeWithIndependentQuadrature) {
    // 1e-10 relative to the sphere: Simpson with 20000 panels on a smooth integrand.
    const double tol = 1e-10 * 4.0 / 3.0 * pi;
    const double cases[][3] = {{0.2, 0.3, 0.1}, {0.5, 0.1, 0.3}, {0.6, 0.6, 0.1}, {0.1, 0.1, 0.9}, {0.0, 0.7, 0.2}};
    for (const auto& abc : cases) {
        const double a = abc[0], b = abc[1], c = abc[2];
        EXPECT_NEAR(ligfoam::coupling::unit_ball::cornerVolume(a, b, c), quadratureCorner(a, b, c), tol)
            << a << " " << b << " " << c;
        // The same corner through the public box API, in metres.
        const double v = sphereBoxVolume(centre, radius,
                                         around({a * radius, b * radius, c * radius}, {1e-3, 1e-3, 1e-3}));
        EXPECT_NEAR(v / std::pow(radius, 3), quadratureCorner(a, b, c), tol);
        // The edge: { y >= b, z >= c }, x free, equals twice the corner with a = 0.
        const double edge = sphereBoxVolume(centre, radius, around({-1e-3, b * radius, c * radius}, {1e-3, 1e-3, 1e-3}));
        EXPECT_NEAR(edge / std::pow(radius, 3), 2.0 * quadratureCorner(0.0, b, c), 2 * tol);
    }
}

TEST(SphereBoxVolume, orthantMatchesBoxWithInfiniteFaces) {
    const Point3 corner{centre[0] + 0.1e-3, centre[1] - 0.3e-3, centre[2] + 0.2e-3};
    const double viaBox = sphereBoxVolume(centre, radius, AxisAlignedBox{{-inf, -inf, -inf}, corner});
    EXPECT_NEAR(sphereOrthantVolume(centre, radius, corner), viaBox, closedFormTol * sphereVolume(radius));
    EXPECT_EQ(sphereOrthantVolume(centre, radius, {-inf, 0.0, 0.0}), 0.0);
    EXPECT_NEAR(sphereOrthantVolume(centre, radius, {inf, inf, inf}), sphereVolume(radius),
                closedFormTol * sphereVolume(radius));
}

TEST(SphereBoxVolume, agreesWithMonteCarloOnRandomBoxes) {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> u(-1.3, 1.3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const int samples = 400000;
    for (int trial = 0; trial < 12; ++trial) {
        Point3 lo{}, hi{};
        for (int i = 0; i < 3; ++i) {
            const double p = u(rng), q = u(rng);
            lo[i] = centre[i] + radius * std::min(p, q);
            hi[i] = centre[i] + radius * std::max(p, q);
        }
        const AxisAlignedBox box{lo, hi};
        int inside = 0;
        for (int s = 0; s < samples; ++s) {   // uniform in the sphere's bounding cube
            const double x = unit(rng), y = unit(rng), z = unit(rng);
            const double px = centre[0] + radius * x, py = centre[1] + radius * y, pz = centre[2] + radius * z;
            if (x * x + y * y + z * z <= 1.0 && px >= lo[0] && px <= hi[0] && py >= lo[1] && py <= hi[1]
                && pz >= lo[2] && pz <= hi[2]) {
                ++inside;
            }
        }
        const double cube = 8.0 * std::pow(radius, 3);
        const double p = static_cast<double>(inside) / samples;
        // Binomial standard error of the estimate; 5 sigma (two-sided false alarm 6e-7 per box),
        // plus 1/samples of the cube for boxes the estimate sees as empty.
        const double tol = 5.0 * cube * std::sqrt(p * (1.0 - p) / samples) + cube / samples;
        EXPECT_NEAR(sphereBoxVolume(centre, radius, box), p * cube, tol) << "trial " << trial;
    }
}

// Sum of the volumes over a tiling by boxes (spacing hx, hy, hz, grid origin shifted).
double tiledSum(const Point3& c, double r, const Point3& spacing, const Point3& origin) {
    double sum = 0.0;
    int lo[3], hi[3];
    for (int i = 0; i < 3; ++i) {
        lo[i] = static_cast<int>(std::floor((c[i] - r - origin[i]) / spacing[i])) - 1;
        hi[i] = static_cast<int>(std::floor((c[i] + r - origin[i]) / spacing[i])) + 1;
    }
    for (int i = lo[0]; i <= hi[0]; ++i) {
        for (int j = lo[1]; j <= hi[1]; ++j) {
            for (int k = lo[2]; k <= hi[2]; ++k) {
                const AxisAlignedBox box{{origin[0] + i * spacing[0], origin[1] + j * spacing[1], origin[2] + k * spacing[2]},
                                         {origin[0] + (i + 1) * spacing[0], origin[1] + (j + 1) * spacing[1],
                                          origin[2] + (k + 1) * spacing[2]}};
                sum += sphereBoxVolume(c, r, box);
            }
        }
    }
    return sum;
}

TEST(SphereBoxVolume, volumesOverATilingSumToTheSphereVolume) {
    // 1e-12 relative: the void-fraction requirement sum_c alpha_c V_c = sum_p V_p; shared corner
    // values telescope, so only summation round-off remains.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Point3 spacings[] = {{3.333e-3, 3.333e-3, 1.667e-3},   // the calibration slab cells
                               {0.4e-3, 0.7e-3, 0.3e-3},         // several cuts per axis
                               {0.57e-3, 0.57e-3, 0.57e-3}};     // faces through centres
    for (const Point3& h : spacings) {
        for (int trial = 0; trial < 200; ++trial) {
            const Point3 c{u(rng) * 1e-2, u(rng) * 1e-2, u(rng) * 1e-2};
            const double r = (0.2 + u(rng)) * 1e-3;
            const Point3 origin = trial % 5 == 0 ? Point3{0, 0, 0} : Point3{u(rng) * h[0], u(rng) * h[1], u(rng) * h[2]};
            EXPECT_NEAR(tiledSum(c, r, h, origin) / sphereVolume(r), 1.0, 1e-12) << "trial " << trial;
        }
    }
}


// The block kernel against sphereBoxVolume of each box alone. Under the project's flags (no FMA
// contraction) the two are bit for bit equal (same terms, same order); the tolerance, 1e-15 of the
// sphere volume, only leaves room for a compiler that contracts the two paths differently.
void expectBlockMatchesBoxes(const Point3& c, double r, const std::vector<double> planes[3], const char* what,
                             int trial) {
    const double* p[3] = {planes[0].data(), planes[1].data(), planes[2].data()};
    const int n[3] = {static_cast<int>(planes[0].size()) - 1, static_cast<int>(planes[1].size()) - 1,
                      static_cast<int>(planes[2].size()) - 1};
    std::vector<double> volumes(static_cast<std::size_t>(n[0] * n[1] * n[2]), -1.0);
    ligfoam::coupling::sphereBlockVolumes(c, r, p, n, volumes.data());
    for (int k = 0; k < n[2]; ++k) {
        for (int j = 0; j < n[1]; ++j) {
            for (int i = 0; i < n[0]; ++i) {
                const AxisAlignedBox box{{p[0][i], p[1][j], p[2][k]}, {p[0][i + 1], p[1][j + 1], p[2][k + 1]}};
                ASSERT_NEAR(volumes[static_cast<std::size_t>(i + n[0] * (j + n[1] * k))], sphereBoxVolume(c, r, box),
                            1e-15 * sphereVolume(r))
                    << what << " trial " << trial << " box " << i << ' ' << j << ' ' << k;
            }
        }
    }
}

// A sphere of the bed (radius bedRadius) in a 2 x 2 x 2 block of 3.333 mm cells around one grid
// vertex: its centre on or near 0, 1, 2 or 3 of the vertex's planes (face, edge, corner), exactly
// on them, and blocks cut by a wall (the block ends where the domain does, inside the sphere).
// wallsOnlyWhereCut: a wall only on an axis whose vertex plane the sphere reaches (else a wall
// above the vertex may leave the sphere entirely outside the block).
constexpr double bedCell = 3.333e-3, bedRadius = 0.57e-3;
struct BedBlock {
    Point3 centre{};
    std::vector<double> planes[3];
};
BedBlock bedBlock(int trial, std::mt19937_64& rng, bool wallsOnlyWhereCut) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double h = bedCell, r = bedRadius;
    const int cut = trial % 4;                  // planes within reach of the centre
    const bool exact = trial % 8 >= 4;          // centre exactly on them
    BedBlock b;
    for (int a = 0; a < 3; ++a) {
        const double vertex = 0.01 + h;         // a grid plane
        const double off = a < cut ? (exact ? 0.0 : (2 * u(rng) - 1) * 0.99 * r) : (0.2 + 0.6 * u(rng)) * h;
        b.centre[a] = vertex + off;
        b.planes[a] = {vertex - h, vertex, vertex + h};
        const bool wallAllowed = !wallsOnlyWhereCut || a < cut;
        if (wallAllowed && trial % 16 == 15 && a == 0) b.planes[a] = {vertex, vertex + h};   // a wall at the vertex
        if (wallAllowed && trial % 32 == 31 && a == 1) b.planes[a] = {vertex - h, vertex};   // a wall above it
    }
    return b;
}

TEST(SphereBoxVolume, blockKernelMatchesBoxByBoxOnFacesEdgesCornersAndWalls) {
    std::mt19937_64 rng(17);
    for (int trial = 0; trial < 4000; ++trial) {
        const BedBlock b = bedBlock(trial, rng, false);
        expectBlockMatchesBoxes(b.centre, bedRadius, b.planes, "bed block", trial);
    }
}

// The split kernel (at most one cut per axis) against sphereBoxVolume of each box alone: other
// sums of the same closed forms, so equal to a few 1e-16 of the sphere volume (not bit for bit).
TEST(SphereBoxVolume, splitKernelMatchesBoxByBoxForSpheresNarrowerThanCells) {
    std::mt19937_64 rng(29);
    const double r = bedRadius;
    for (int trial = 0; trial < 4000; ++trial) {
        BedBlock b = bedBlock(trial, rng, true);
        Point3& c = b.centre;
        std::vector<double>* planes = b.planes;
        if (trial % 64 == 63) c[0] = planes[0][0] - 0.5 * r;   // centre outside, beyond a wall
        const double* p[3] = {planes[0].data(), planes[1].data(), planes[2].data()};
        const int n[3] = {static_cast<int>(planes[0].size()) - 1, static_cast<int>(planes[1].size()) - 1,
                          static_cast<int>(planes[2].size()) - 1};
        double volumes[8];
        ASSERT_TRUE(ligfoam::coupling::sphereSplitVolumes(c, r, p, n, volumes)) << "trial " << trial;
        for (int k = 0; k < n[2]; ++k) {
            for (int j = 0; j < n[1]; ++j) {
                for (int i = 0; i < n[0]; ++i) {
                    const AxisAlignedBox box{{p[0][i], p[1][j], p[2][k]}, {p[0][i + 1], p[1][j + 1], p[2][k + 1]}};
                    ASSERT_NEAR(volumes[i + n[0] * (j + n[1] * k)], sphereBoxVolume(c, r, box), 1e-15 * sphereVolume(r))
                        << "trial " << trial << " box " << i << ' ' << j << ' ' << k;
                }
            }
        }
    }
    // Two planes of one axis inside the sphere (cells narrower than it, or a wall and a face):
    // not the split kernel's case, the caller falls back to sphereBlockVolumes.
    const Point3 c{0.01, 0.01, 0.01};
    double volumes[8];
    const std::vector<double> narrow{0.0098, 0.0099, 0.0102}, wide{0.0, 0.005, 0.02};
    const double* p[3] = {narrow.data(), wide.data(), wide.data()};
    const int n[3] = {2, 2, 2};
    EXPECT_FALSE(ligfoam::coupling::sphereSplitVolumes(c, r, p, n, volumes));
    const std::vector<double> wallAndFace{0.0097, 0.0101};
    const double* q[3] = {wallAndFace.data(), wide.data(), wide.data()};
    const int m[3] = {1, 2, 2};
    EXPECT_FALSE(ligfoam::coupling::sphereSplitVolumes(c, r, q, m, volumes));
}

TEST(SphereBoxVolume, blockKernelMatchesBoxByBoxForSmallAndLargeBlocks) {
    // Several planes per axis cut the sphere (cells smaller than the sphere), boxes entirely inside
    // the ball, boxes beyond it, and blocks wider than sphereBlockMaxBoxes (box-by-box fallback).
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 600; ++trial) {
        const double r = (0.2 + u(rng)) * 1e-3;
        const Point3 c{u(rng) * 1e-2, u(rng) * 1e-2, u(rng) * 1e-2};
        std::vector<double> planes[3];
        for (int a = 0; a < 3; ++a) {
            const int boxes = 1 + static_cast<int>(u(rng) * (trial % 3 == 0 ? 6 : 4));
            const double h = (0.15 + 2 * u(rng)) * r;
            double x = c[a] - r * (0.2 + 1.2 * u(rng));
            for (int b = 0; b <= boxes; ++b, x += h) planes[a].push_back(x);
        }
        expectBlockMatchesBoxes(c, r, planes, "random block", trial);
    }
}

}  // namespace
