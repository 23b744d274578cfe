#pragma once
// Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53(2):489-501, monodisperse drag.
// Exactly the form of docs/physics.md §2:
//
//   F(phi, Re) = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//              + 0.413 Re/(24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343)
//                                   / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2))
//   F_d = 3 pi mu_g d_p eps (u - v) F(phi, Re),   Re = eps rho_g |u - v| d_p / mu_g
//
// phi = alpha_s (solids volume fraction), eps = 1 - phi. F_d excludes the pressure-gradient
// (buoyancy) force, which the solver applies separately as -V_p grad(p).
#include <array>
#include <cstddef>

namespace ligfoam::coupling {

// Gas properties in SI units.
struct GasProperties {
    double density;          // rho_g [kg/m^3]
    double dynamicViscosity; // mu_g [Pa s]
};

// Dimensionless drag F = F_d / (3 pi mu d_p eps (u - v)); F -> 1 for phi -> 0, Re -> 0.
// Valid for 0 <= phi < 1 and Re >= 0 (Re = 0 is the Stokes limit, where the inertial term vanishes).
double beetstraDimensionlessDrag(double solidsFraction, double particleReynolds);

// Beetstra's F with the polydisperse correction (BeetstraPolydisperseDragLaw, DragLaw.hpp) for a
// particle of diameter ratio y = d_i / d_32, at Re_32 = eps rho |u - v| d_32 / mu:
// F_i = 1/eps + (F(phi, Re_32) - 1/eps) (a y + (1 - a) y^2), a = 1 - 2.66 phi + 9.096 phi^2 - 11.338 phi^3.
double beetstraPolydisperseDimensionlessDrag(double solidsFraction, double sauterReynolds, double diameterRatio);

// Particle Reynolds number on the superficial slip, Re = eps rho_g |u - v| d_p / mu_g.
double superficialSlipReynolds(double voidFraction, double slipSpeed, double particleDiameter,
                               const GasProperties& gas);

// Drag coefficient beta_p [kg/s] of one particle, such that F_d = beta_p (u - v):
// beta_p = 3 pi mu_g d_p eps F(phi, Re). This is the implicit coefficient the gas momentum
// equation splits; it is positive for any admissible input.
double beetstraParticleDragCoefficient(double solidsFraction, double slipSpeed,
                                       double particleDiameter, const GasProperties& gas);

// beta_p [kg/s] of n particles at once (the exchange's per-CFD-step path): the same formula
// with exp and log as branch-free polynomials (coupling/BeetstraDragLanes.hpp) so that the loop
// vectorises; within a few 1e-16 of beetstraParticleDragCoefficient (unit test), and bit for bit
// the same on every CPU. Every input is admissible as for the scalar function (phi in [0, 1),
// any slip); Re below 1e-300 takes the Re -> 0 limit.
void beetstraParticleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                      const double* particleDiameter, const GasProperties& gas, double* beta,
                                      std::size_t n);

// Drag force [N] on one particle from gas velocity u and particle velocity v [m/s].
std::array<double, 3> beetstraDragForce(double solidsFraction, const std::array<double, 3>& gasVelocity,
                                        const std::array<double, 3>& particleVelocity,
                                        double particleDiameter, const GasProperties& gas);

}  // namespace ligfoam::coupling
