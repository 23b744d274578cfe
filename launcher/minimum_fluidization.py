"""U_mf of a case that does not give it: the superficial velocity at which the Beetstra drag of a
uniform fixed bed at the packed bed's solids fraction carries the bed's buoyant weight.

The drag law is the coupled solver's (docs/physics.md §2): on each particle
F_d = 3 pi mu d eps U F(phi, Re), Re = rho_g U d / mu with U the superficial velocity, so the
bed's drag per volume is n F_d / eps (n particles per volume; the 1/eps is the gas's share of the
pressure gradient, the rest being buoyancy) and U_mf solves n F_d(U) / eps = phi (rho_s - rho_g) g.
"""
import math

GRAVITY = 9.81  # m/s^2, the DEM's and the solver's


def beetstra_dimensionless_drag(phi, reynolds):
    eps = 1.0 - phi
    viscous = 10.0 * phi / eps**2 + eps**2 * (1.0 + 1.5 * math.sqrt(phi))
    if reynolds <= 0:
        return viscous
    inertial = (0.413 * reynolds / (24.0 * eps**2) * (1.0 / eps + 3.0 * eps * phi + 8.4 * reynolds**-0.343)
                / (1.0 + 10.0**(3.0 * phi) * reynolds**(-(1.0 + 4.0 * phi) / 2.0)))
    return viscous + inertial


def bed_drag_gradient(phi, superficial, diameter, gas_density, gas_viscosity):
    """-dp/dy [Pa/m] the gas needs to push `superficial` [m/s] through a uniform fixed bed."""
    reynolds = gas_density * superficial * diameter / gas_viscosity
    per_particle = 3.0 * math.pi * gas_viscosity * diameter * superficial * beetstra_dimensionless_drag(phi, reynolds)
    return phi / (math.pi / 6.0 * diameter**3) * per_particle / (1.0 - phi)


def minimum_fluidization_velocity(phi, diameter, particle_density, gas_density, gas_viscosity):
    """U_mf [m/s] by bisection (the gradient grows monotonically with U), to 1e-9 relative."""
    weight = phi * (particle_density - gas_density) * GRAVITY
    lo, hi = 0.0, 1.0
    while bed_drag_gradient(phi, hi, diameter, gas_density, gas_viscosity) < weight:
        hi *= 2.0
    while hi - lo > 1e-9 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if bed_drag_gradient(phi, mid, diameter, gas_density, gas_viscosity) < weight else (lo, mid)
    return 0.5 * (lo + hi)
