#pragma once
// U_mf of a drag law: the superficial velocity U at which the law, in a uniform fixed bed of
// solids fraction phi, carries the bed's buoyant weight. Per volume the particles' drag is
// n beta_p u (n = phi / V_p, u = U / eps the interstitial velocity), which the gas holds with
// eps dp/dy, so U_mf solves
//     n beta_p(phi, U / eps, d) U / eps^2 = phi (rho_s - rho_g) g.
// The left side grows monotonically with U for every law here; bisection to 1e-9 relative.
#include "coupling/DragLaw.hpp"

namespace ligfoam::coupling {

// -dp/dy [Pa/m] that pushes `superficialVelocity` [m/s] through the uniform bed.
double bedDragGradient(const DragLaw& law, double solidsFraction, double superficialVelocity, double diameter,
                       const GasProperties& gas);

// U_mf [m/s]; throws std::invalid_argument, naming the value, for phi outside (0, 1), d <= 0 or
// rho_s <= rho_g.
double minimumFluidizationVelocity(const DragLaw& law, double solidsFraction, double diameter,
                                   double particleDensity, const GasProperties& gas, double gravity = 9.81);

}  // namespace ligfoam::coupling
