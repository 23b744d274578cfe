// DEM binning onto the 3.333 mm grid against closed-form sphere volumes, and the TFM thickness
// average.
#include "analysis/PlaneFields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ligfoam::analysis;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double R = 0.57e-3;   // d_p = 1.14 mm

double sphereV(double r) { return 4.0 / 3.0 * pi * r * r * r; }
// volume of the cap beyond a plane at distance h from the centre (closed form)
double capV(double r, double h) { return pi * (r - h) * (r - h) * (2.0 * r + h) / 3.0; }

SlabGrid bedGrid() { return SlabGrid::fromBed(BedSize{0.15, 0.2, 0.01}, 0.01 / 3.0, 1); }

struct Particles {
    std::vector<double> x, v, d;
    void add(double px, double py, double pz, double vx, double vy) {
        x.insert(x.end(), {px, py, pz});
        v.insert(v.end(), {vx, vy, 0.0});
        d.push_back(2.0 * R);
    }
    ParticleFrameView view() const { return ParticleFrameView{x.data(), v.data(), d.data(), d.size()}; }
};

}  // namespace

TEST(ColumnBinner, KnownArrangementAgainstClosedFormVolumes) {
    const SlabGrid g = bedGrid();
    const ColumnBinner binner(g);
    const PlaneGrid& p = binner.plane();
    ASSERT_EQ(p.nx, 45);
    ASSERT_EQ(p.ny, 60);
    const double cellV = p.dx * p.dy * 0.01;
    const double h = 0.2e-3;
    Particles s;
    s.add(p.centreX(5), p.centreY(7), 0.005, 0.0, 0.3);         // A: inside cell (5, 7)
    s.add(11 * p.dx - h, p.centreY(20), 0.002, 0.1, -0.2);      // B: cut by x = 11 dx
    s.add(p.centreX(10), p.centreY(20), 0.007, 0.0, 0.5);       // C: inside cell (10, 20)
    s.add(30 * p.dx, 40 * p.dy, 0.004, 0.0, 1.0);               // D: on a cell corner: 1/4 each
    PlaneFrame f;
    binner.bin(s.view(), 1.5, f);
    EXPECT_EQ(f.time, 1.5);
    // 1e-12 relative: the exact sphere-box volume agrees with the closed forms to round-off
    const double tol = 1e-12;
    EXPECT_NEAR(f.solidsFraction[p.cell(5, 7)], sphereV(R) / cellV, tol);
    EXPECT_NEAR(f.velocityY[p.cell(5, 7)], 0.3, 1e-14);
    const double inB = sphereV(R) - capV(R, h);   // B's volume in cell 10 (the rest is a cap in 11)
    EXPECT_NEAR(f.solidsFraction[p.cell(11, 20)] * cellV / capV(R, h), 1.0, tol);
    EXPECT_NEAR(f.solidsFraction[p.cell(10, 20)] * cellV / (inB + sphereV(R)), 1.0, tol);
    // volume-weighted velocity of cell (10, 20): B's share at -0.2 m/s, C's whole volume at 0.5
    EXPECT_NEAR(f.velocityY[p.cell(10, 20)], (inB * -0.2 + sphereV(R) * 0.5) / (inB + sphereV(R)), 1e-12);
    EXPECT_NEAR(f.velocityX[p.cell(10, 20)], inB * 0.1 / (inB + sphereV(R)), 1e-12);
    EXPECT_NEAR(f.velocityY[p.cell(11, 20)], -0.2, 1e-14);
    for (int ix : {29, 30}) {
        for (int iy : {39, 40}) EXPECT_NEAR(f.solidsFraction[p.cell(ix, iy)] * cellV / (0.25 * sphereV(R)), 1.0, tol);
    }
    EXPECT_EQ(f.solidsFraction[p.cell(0, 0)], 0.0);
}

TEST(ColumnBinner, VolumeConservedIncludingSpheresCutByTheWalls) {
    const SlabGrid g = bedGrid();
    const ColumnBinner binner(g);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0.0, 0.15), uy(0.0, 0.2), uz(R, 0.01 - R);
    Particles s;
    for (int i = 0; i < 2000; ++i) s.add(ux(rng), uy(rng), uz(rng), 0.0, 0.0);
    s.add(0.2 * R, 0.1, 0.005, 0.0, 0.0);   // overlapping the side wall x = 0: the outer cells reach past it
    PlaneFrame f;
    binner.bin(s.view(), 0.0, f);
    double sum = 0.0;
    for (double a : f.solidsFraction) sum += a * g.dx * g.dy * 0.01;
    // 1e-12 relative: the cells tile all of space, so the volumes telescope to the spheres'
    EXPECT_NEAR(sum / (2001 * sphereV(R)), 1.0, 1e-12);
}

TEST(ThicknessAverage, MeanAlphaAndAlphaWeightedVelocity) {
    const PlaneGrid g{2, 1, 0.01, 0.01};
    // nz = 3 layers; cell 0: alpha 0.6, 0.3, 0.0 with V_y 1, 4, 100; cell 1: all empty
    const std::vector<double> alpha{0.6, 0.0, 0.3, 0.0, 0.0, 0.0};
    const std::vector<double> u{0.5, 1.0, 0.0, 9.0, 9.0, 9.0, 0.5, 4.0, 0.0, 9.0, 9.0, 9.0, 7.0, 100.0, 0.0, 9.0, 9.0, 9.0};
    PlaneFrame f;
    thicknessAverage(g, 3, alpha, u, 2.0, f);
    EXPECT_NEAR(f.solidsFraction[0], 0.3, 1e-15);
    EXPECT_NEAR(f.velocityY[0], (0.6 * 1.0 + 0.3 * 4.0) / 0.9, 1e-14);
    EXPECT_NEAR(f.velocityX[0], 0.5, 1e-14);
    EXPECT_EQ(f.solidsFraction[1], 0.0);
    EXPECT_EQ(f.velocityY[1], 0.0);
}
