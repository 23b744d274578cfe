#pragma once
// The drag laws of the coupled run, one class each behind one interface, chosen at run time by
// name (couplingProperties dragModel; a case file's [drag] law). Every law gives the particle's
// drag coefficient beta_p [kg/s] such that F_d = beta_p (u - v), u the interstitial gas velocity
// at the particle and v its velocity; F_d excludes the pressure-gradient force, which the solver
// applies separately as -V_p grad(p) (docs/physics.md §2), and the gas takes -F_d back.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/BeetstraDrag.hpp"

namespace ligfoam::coupling {

class DragLaw {
public:
    virtual ~DragLaw() = default;
    virtual std::string_view name() const = 0;
    // beta_p of n particles: solids fraction phi in [0, 1), slip speed |u - v| >= 0 [m/s], diameter [m].
    // A law with a size correction takes each particle as among spheres of its own size here.
    virtual void particleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                          const double* particleDiameter, const GasProperties& gas, double* beta,
                                          std::size_t n) const = 0;
    // Whether beta_p depends on the Sauter mean diameter d_32 of the solids around the particle
    // (then the exchange computes it from the cells' alpha_s / d_32, accumulateSolidsPerDiameter).
    virtual bool usesLocalSauterDiameter() const { return false; }
    // The same with d_32 at each particle [m]; laws of one diameter ignore it.
    virtual void particleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                          const double* particleDiameter, const double* /*localSauterDiameter*/,
                                          const GasProperties& gas, double* beta, std::size_t n) const {
        particleDragCoefficients(solidsFraction, slipSpeed, particleDiameter, gas, beta, n);
    }
};

// Beetstra, van der Hoef & Kuipers (2007), monodisperse: coupling/BeetstraDrag.hpp (the paper's).
class BeetstraDragLaw final : public DragLaw {
public:
    std::string_view name() const override { return "Beetstra"; }
    using DragLaw::particleDragCoefficients;
    void particleDragCoefficients(const double* solidsFraction, const double* slipSpeed, const double* particleDiameter,
                                  const GasProperties& gas, double* beta, std::size_t n) const override;
};

// Gidaspow (1994), Multiphase flow and fluidization, Academic Press: Ergun below eps = 0.8, Wen &
// Yu at and above it, in the two-fluid momentum exchange K [kg/(m^3 s)] of OpenFOAM's
// GidaspowErgunWenYu (twoPhaseEulerFoam), per particle beta_p = K V_p / phi:
//   eps < 0.8:  K = 150 phi^2 mu / (eps d^2) + 1.75 phi rho |u - v| / d
//   eps >= 0.8: K = 3/4 C_D phi eps rho |u - v| / d eps^-2.65,
//               C_D = 24 / Re_s (1 + 0.15 Re_s^0.687) for Re_s < 1000, else 0.44,
//               Re_s = eps rho d |u - v| / mu.
// K jumps at the switch, the law's known discontinuity (docs/physics.md §2).
class GidaspowDragLaw final : public DragLaw {
public:
    std::string_view name() const override { return "Gidaspow"; }
    using DragLaw::particleDragCoefficients;
    void particleDragCoefficients(const double* solidsFraction, const double* slipSpeed, const double* particleDiameter,
                                  const GasProperties& gas, double* beta, std::size_t n) const override;
};

// Di Felice (1994), Int. J. Multiphase Flow 20:153: the drag of an isolated sphere at the
// superficial slip times the voidage function eps^-chi,
//   F_d = C_D rho pi d^2 / 8 eps^2 |u - v| (u - v) eps^-chi,   C_D = (0.63 + 4.8 / sqrt(Re))^2,
//   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),              Re = eps rho d |u - v| / mu,
// so beta_p = pi/8 mu d eps^(1 - chi) (0.63 sqrt(Re) + 4.8)^2 (finite at Re = 0). This is the
// drag without the pressure-gradient force: at homogeneous fluidization it carries eps times
// the buoyant weight, which gives Richardson & Zaki's U = U_t eps^n with n = chi + 1 = 4.7 in
// the viscous limit (R-Z 4.65) and n = (chi + 1) / 2 = 2.3 in the inertial one (R-Z 2.39).
class DiFeliceDragLaw final : public DragLaw {
public:
    std::string_view name() const override { return "DiFelice"; }
    using DragLaw::particleDragCoefficients;
    void particleDragCoefficients(const double* solidsFraction, const double* slipSpeed, const double* particleDiameter,
                                  const GasProperties& gas, double* beta, std::size_t n) const override;
};

// Beetstra's F with the polydisperse correction of Yin & Sundaresan (2009), AIChE J. 55:1352,
// as Holloway, Yin & Sundaresan (2010), AIChE J. 56:1995, apply it at finite Re:
//   F_i = 1/eps + (F(phi, Re_32) - 1/eps) (a y_i + (1 - a) y_i^2),   y_i = d_i / d_32,
//   a = 1 - 2.66 phi + 9.096 phi^2 - 11.338 phi^3,   Re_32 = eps rho |u - v| d_32 / mu,
//   beta_p = 3 pi mu d_i eps F_i,
// d_32 the local Sauter mean (alpha_s over the cells' alpha_s / d_32 at the particle). At
// y_i = 1 it is the monodisperse law (to round-off), and F_i -> 1 for phi -> 0 at any size.
class BeetstraPolydisperseDragLaw final : public DragLaw {
public:
    std::string_view name() const override { return "BeetstraPolydisperse"; }
    bool usesLocalSauterDiameter() const override { return true; }
    // Without d_32: each particle among its own size, the monodisperse law.
    void particleDragCoefficients(const double* solidsFraction, const double* slipSpeed, const double* particleDiameter,
                                  const GasProperties& gas, double* beta, std::size_t n) const override;
    void particleDragCoefficients(const double* solidsFraction, const double* slipSpeed, const double* particleDiameter,
                                  const double* localSauterDiameter, const GasProperties& gas, double* beta,
                                  std::size_t n) const override;
};

// The law of that name, or nullptr; the names, for messages.
std::shared_ptr<const DragLaw> makeDragLaw(std::string_view name);
const std::vector<std::string>& dragLawNames();

}  // namespace ligfoam::coupling
