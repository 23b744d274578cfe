#include "coupling/SphereBoxVolume.hpp"

#include "coupling/UnitBallPrimitives.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

// Derivation of the closed forms (unit ball, a, b, c >= 0, a^2 + b^2 + c^2 < 1).
//
// At height z the ball is a disc of radius rho, rho^2 = 1 - z^2. Its part with x >= a, y >= b
// (Green's theorem along y = b, the arc, x = a) has the area
//   A(z) = 1/2 [ rho^2 (pi/2 - g_a - g_b) - a s_a - b s_b + 2 a b ],
//   s_a = sqrt(k_a^2 - z^2), k_a^2 = 1 - a^2,  g_a = atan2(a, s_a)     (and the same for b),
// and corner(a, b, c) = int_c^zm A(z) dz with zm = sqrt(1 - a^2 - b^2), where s_a = b, s_b = a.
// The primitives, with P(z) = z - z^3/3:
//   int s_a dz                 = H_a(z) = 1/2 [ z s_a + k_a^2 asin(z/k_a) ]
//   int (1 - z^2) g_a dz       = G_a(z) = P g_a - a/3 [ (k_a^2/2 - 2) asin(z/k_a) - z s_a/2 ]
//                                         - 2/3 atan2(a z, s_a)
// (by parts: g_a' = a z / ((1 - z^2) s_a), and z^2 (3 - z^2)/(3 (1 - z^2)) =
//  (z^2 - 2 + 2/(1 - z^2))/3, with int dz/((1 - z^2) s_a) = atan2(a z, s_a)/a). So
//   corner = [ pi/4 P - G_a/2 - G_b/2 - a H_a/2 - b H_b/2 + a b z ]_c^zm.
// wedge(b, c) = 2 corner(0, b, c) (G_0 = 0, the x >= 0 half doubled). asin(z/k) is evaluated as
// atan2(z, s), which stays accurate where s -> 0.

namespace ligfoam::coupling {

namespace {

using unit_ball_primitives::pi;
using unit_ball_primitives::stdAtan2;
using unit_ball_primitives::unitBallVolume;

double clampUnit(double t) { return std::clamp(t, -1.0, 1.0); }

double cornerPositive(double a, double b, double c) {
    return unit_ball_primitives::cornerPositive(a, b, c, stdAtan2);
}

double wedgePositive(double b, double c) { return unit_ball_primitives::wedgePositive(b, c, stdAtan2); }

// One axis of a box in unit-ball coordinates: up to two inclusion-exclusion terms.
struct AxisTerms {
    int count = 0;
    double value[2]{};
    double sign[2]{};
    bool open[2]{};   // the constraint is void (upper face beyond the ball)
};

// Volume of { x <= u, y <= v, z <= w } with open (void) constraints dropped.
double orthantUnit(const double u[3], const bool open[3]) {
    double cut[3];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        if (!open[i]) {
            cut[n++] = -u[i];   // { x <= u } = { -x >= -u }, and the ball is symmetric
        }
    }
    switch (n) {
        case 0: return unitBallVolume;
        case 1: return unit_ball::capVolume(cut[0]);
        case 2: return unit_ball::wedgeVolume(cut[0], cut[1]);
        default: return unit_ball::cornerVolume(cut[0], cut[1], cut[2]);
    }
}

// The box contains the sphere with a margin far above rounding: every axis then has its lower
// term dropped (lo <= -1) and its upper one open (hi >= 1), so sphereBoxVolume's sum is the single
// term unitBallVolume and the result is exactly wholeSphere(radius) below. A shortcut for the
// common case (a particle inside one cell, or the domain), not a different formula.
bool containsSphereWithMargin(const Point3& centre, double radius, const Point3& lower, const Point3& upper) {
    const double reach = radius * (1.0 + 1e-9);
    for (int i = 0; i < 3; ++i) {
        if (!(lower[i] <= centre[i] - reach) || !(upper[i] >= centre[i] + reach)) {
            return false;
        }
    }
    return true;
}

double wholeSphere(double radius) { return std::max(0.0, unitBallVolume) * (radius * radius * radius); }

}  // namespace

namespace unit_ball {

double capVolume(double c) {
    c = clampUnit(c);
    const double t = 1.0 - c;
    return pi / 3.0 * t * t * (2.0 + c);
}

double wedgeVolume(double b, double c) {
    b = clampUnit(b);
    c = clampUnit(c);
    if (b < 0.0) {
        return capVolume(c) - wedgeVolume(-b, c);
    }
    if (c < 0.0) {
        return capVolume(b) - wedgeVolume(b, -c);
    }
    return wedgePositive(b, c);
}

double cornerVolume(double a, double b, double c) {
    a = clampUnit(a);
    b = clampUnit(b);
    c = clampUnit(c);
    if (a < 0.0) {
        return wedgeVolume(b, c) - cornerVolume(-a, b, c);
    }
    if (b < 0.0) {
        return wedgeVolume(a, c) - cornerVolume(a, -b, c);
    }
    if (c < 0.0) {
        return wedgeVolume(a, b) - cornerVolume(a, b, -c);
    }
    return cornerPositive(a, b, c);
}

}  // namespace unit_ball

double sphereOrthantVolume(const Point3& centre, double radius, const Point3& corner) {
    assert(radius > 0.0 && "sphere radius must be positive");
    double u[3];
    bool open[3];
    for (int i = 0; i < 3; ++i) {
        u[i] = (corner[i] - centre[i]) / radius;
        if (!(u[i] > -1.0)) {
            return 0.0;
        }
        open[i] = u[i] >= 1.0;
    }
    return orthantUnit(u, open) * radius * radius * radius;
}

double sphereBoxVolume(const Point3& centre, double radius, const AxisAlignedBox& box) {
    assert(radius > 0.0 && "sphere radius must be positive");
    if (containsSphereWithMargin(centre, radius, box.lower, box.upper)) {
        return wholeSphere(radius);
    }
    AxisTerms axes[3];
    double farthest2 = 0.0;   // squared distance of the farthest box corner from the centre
    for (int i = 0; i < 3; ++i) {
        const double lo = (box.lower[i] - centre[i]) / radius;
        const double hi = (box.upper[i] - centre[i]) / radius;
        if (!(hi > -1.0) || !(lo < 1.0) || !(hi > lo)) {
            return 0.0;
        }
        const double far = std::max(std::abs(lo), std::abs(hi));
        farthest2 += far * far;
        AxisTerms& t = axes[i];
        t.value[t.count] = hi;
        t.sign[t.count] = 1.0;
        t.open[t.count] = hi >= 1.0;
        ++t.count;
        if (lo > -1.0) {   // a lower face at or below -1 contributes F = 0
            t.value[t.count] = lo;
            t.sign[t.count] = -1.0;
            t.open[t.count] = false;
            ++t.count;
        }
    }
    const double r3 = radius * radius * radius;
    if (farthest2 <= 1.0) {   // the box lies inside the ball
        return (box.upper[0] - box.lower[0]) * (box.upper[1] - box.lower[1])
               * (box.upper[2] - box.lower[2]);
    }
    double sum = 0.0;
    for (int i = 0; i < axes[0].count; ++i) {
        for (int j = 0; j < axes[1].count; ++j) {
            for (int k = 0; k < axes[2].count; ++k) {
                const double u[3] = {axes[0].value[i], axes[1].value[j], axes[2].value[k]};
                const bool open[3] = {axes[0].open[i], axes[1].open[j], axes[2].open[k]};
                sum += axes[0].sign[i] * axes[1].sign[j] * axes[2].sign[k] * orthantUnit(u, open);
            }
        }
    }
    return std::max(0.0, sum) * r3;
}

bool sphereSplitVolumes(const Point3& centre, double radius, const double* const planes[3], const int boxes[3],
                        double* volumes) {
    assert(radius > 0.0 && "sphere radius must be positive");
    // Per axis: the distance d of the one cut plane from the centre in radii (1: no cut), and the
    // side of each box: 0 = the centre's side of the cut, 1 = the far side, -1 = no part of the
    // sphere (beyond a domain wall, or a box the sphere does not reach).
    double d[3];
    int side[3][2];
    for (int a = 0; a < 3; ++a) {
        const int n = boxes[a];
        if (n < 1 || n > 2) return false;
        const double lo = (planes[a][0] - centre[a]) / radius;
        const double hi = (planes[a][n] - centre[a]) / radius;
        if (!(hi > lo)) return false;
        const bool cutLo = lo > -1.0, cutHi = hi < 1.0;
        if (n == 2) {
            const double mid = (planes[a][1] - centre[a]) / radius;
            if (cutLo || cutHi || !(mid > lo) || !(mid < hi)) return false;   // two cuts (or a degenerate box)
            d[a] = std::min(std::abs(mid), 1.0);
            // mid >= 0: the centre lies in the lower box (on the plane, either box is "near": d = 0)
            side[a][0] = mid >= 0.0 ? 0 : 1;
            side[a][1] = mid >= 0.0 ? 1 : 0;
        } else if (cutLo && cutHi) {
            return false;
        } else if (cutLo) {   // a wall below the centre (lo <= 0) or above it
            if (!(lo < 1.0)) return false;
            d[a] = std::abs(lo);
            side[a][0] = lo <= 0.0 ? 0 : 1;
        } else if (cutHi) {
            if (!(hi > -1.0)) return false;
            d[a] = std::abs(hi);
            side[a][0] = hi >= 0.0 ? 0 : 1;
        } else {
            d[a] = 1.0;
            side[a][0] = 0;
        }
    }
    // The pieces beyond the cuts (piece[fx + 2 fy + 4 fz], f = 1 on the far side of that axis'
    // cut), each cut at offset d >= 0 (a distance 1 gives 0).
    double piece[8];
    unit_ball_primitives::splitPieces(d, piece, stdAtan2);
    const double r3 = radius * radius * radius;
    for (int k = 0; k < boxes[2]; ++k) {
        for (int j = 0; j < boxes[1]; ++j) {
            for (int i = 0; i < boxes[0]; ++i) {
                const int sx = side[0][i], sy = side[1][j], sz = side[2][k];
                volumes[i + boxes[0] * (j + boxes[1] * k)] =
                    (sx < 0 || sy < 0 || sz < 0) ? 0.0 : std::max(0.0, piece[sx + 2 * sy + 4 * sz]) * r3;
            }
        }
    }
    return true;
}

void sphereBlockVolumes(const Point3& centre, double radius, const double* const planes[3], const int boxes[3],
                        double* volumes) {
    assert(radius > 0.0 && "sphere radius must be positive");
    const int nx = boxes[0], ny = boxes[1], nz = boxes[2];
    assert(nx >= 1 && ny >= 1 && nz >= 1 && "a block needs at least one box per axis");
    if (nx > sphereBlockMaxBoxes || ny > sphereBlockMaxBoxes || nz > sphereBlockMaxBoxes) {
        for (int k = 0; k < nz; ++k) {
            for (int j = 0; j < ny; ++j) {
                for (int i = 0; i < nx; ++i) {
                    const AxisAlignedBox box{{planes[0][i], planes[1][j], planes[2][k]},
                                             {planes[0][i + 1], planes[1][j + 1], planes[2][k + 1]}};
                    volumes[i + nx * (j + ny * k)] = sphereBoxVolume(centre, radius, box);
                }
            }
        }
        return;
    }
    if (nx == 1 && ny == 1 && nz == 1
        && containsSphereWithMargin(centre, radius, {planes[0][0], planes[1][0], planes[2][0]},
                                    {planes[0][1], planes[1][1], planes[2][1]})) {
        volumes[0] = wholeSphere(radius);
        return;
    }
    constexpr int maxPlanes = sphereBlockMaxBoxes + 1;
    // The plane offsets in units of the radius: the same expression as sphereBoxVolume's lo and hi,
    // so each box sees exactly the values it would see alone.
    double t[3][maxPlanes];
    for (int a = 0; a < 3; ++a) {
        for (int p = 0; p <= boxes[a]; ++p) {
            t[a][p] = (planes[a][p] - centre[a]) / radius;
        }
    }
    // F at grid point (p, q, s), evaluated on first use (NaN: not yet).
    const int px = nx + 1, py = ny + 1;
    double F[maxPlanes * maxPlanes * maxPlanes];
    std::fill(F, F + px * py * (nz + 1), std::numeric_limits<double>::quiet_NaN());
    auto orthant = [&](int p, int q, int s) {
        double& f = F[p + px * (q + py * s)];
        if (std::isnan(f)) {
            const double u[3] = {t[0][p], t[1][q], t[2][s]};
            const bool open[3] = {u[0] >= 1.0, u[1] >= 1.0, u[2] >= 1.0};
            f = orthantUnit(u, open);
        }
        return f;
    };
    const double r3 = radius * radius * radius;
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                double& out = volumes[i + nx * (j + ny * k)];
                out = 0.0;
                // One axis of the box as in sphereBoxVolume: the upper face (+), and the lower
                // face (-) unless it lies at or below -1 (F = 0 there).
                const int first[3] = {i, j, k};
                int plane[3][2];
                double sign[3][2];
                int count[3];
                double farthest2 = 0.0;
                bool empty = false;
                for (int a = 0; a < 3; ++a) {
                    const double lo = t[a][first[a]];
                    const double hi = t[a][first[a] + 1];
                    if (!(hi > -1.0) || !(lo < 1.0) || !(hi > lo)) {
                        empty = true;
                        break;
                    }
                    const double far = std::max(std::abs(lo), std::abs(hi));
                    farthest2 += far * far;
                    plane[a][0] = first[a] + 1;
                    sign[a][0] = 1.0;
                    count[a] = 1;
                    if (lo > -1.0) {
                        plane[a][1] = first[a];
                        sign[a][1] = -1.0;
                        count[a] = 2;
                    }
                }
                if (empty) {
                    continue;
                }
                if (farthest2 <= 1.0) {   // the box lies inside the ball
                    out = (planes[0][i + 1] - planes[0][i]) * (planes[1][j + 1] - planes[1][j])
                          * (planes[2][k + 1] - planes[2][k]);
                    continue;
                }
                double sum = 0.0;
                for (int a0 = 0; a0 < count[0]; ++a0) {
                    for (int a1 = 0; a1 < count[1]; ++a1) {
                        for (int a2 = 0; a2 < count[2]; ++a2) {
                            sum += sign[0][a0] * sign[1][a1] * sign[2][a2]
                                   * orthant(plane[0][a0], plane[1][a1], plane[2][a2]);
                        }
                    }
                }
                out = std::max(0.0, sum) * r3;
            }
        }
    }
}

}  // namespace ligfoam::coupling
