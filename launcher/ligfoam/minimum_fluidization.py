"""U_mf of a case that asks for it to be computed: the superficial velocity at which the case's
drag law, in a uniform fixed bed at the packed bed's solids fraction, carries the bed's buoyant
weight.

The drag laws are the coupled solver's (coupling/DragLaw.hpp): per volume the bed's drag is K u,
u = U / eps the interstitial velocity, which the gas holds with eps dp/dy, so U_mf solves
K(U / eps) U / eps^2 = phi (rho_s - rho_g) g. Beetstra: K = n 3 pi mu d eps F(phi, Re) with
Re = rho_g U d / mu (docs/physics.md §2); Gidaspow: Ergun below eps = 0.8, Wen & Yu above;
Di Felice: K = n beta_p with its voidage function.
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


def gidaspow_exchange(phi, slip, diameter, gas_density, gas_viscosity):
    """Gidaspow's K [kg/(m^3 s)] at the interstitial slip."""
    eps = 1.0 - phi
    if eps < 0.8:
        return 150.0 * phi * phi * gas_viscosity / (eps * diameter**2) + 1.75 * phi * gas_density * slip / diameter
    res = eps * gas_density * diameter * slip / gas_viscosity
    cd_res = 24.0 * (1.0 + 0.15 * res**0.687) if res < 1000.0 else 0.44 * res
    return 0.75 * cd_res * phi * gas_viscosity / diameter**2 * eps**-2.65


def di_felice_exchange(phi, slip, diameter, gas_density, gas_viscosity):
    """Di Felice's n beta_p [kg/(m^3 s)] at the interstitial slip (coupling/DragLaw.hpp)."""
    eps = 1.0 - phi
    re = eps * gas_density * diameter * slip / gas_viscosity
    chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(re)) ** 2) if re > 0 else 3.7
    beta = math.pi / 8.0 * gas_viscosity * diameter * eps ** (1.0 - chi) * (0.63 * math.sqrt(re) + 4.8) ** 2
    return phi / (math.pi / 6.0 * diameter**3) * beta


def bed_drag_gradient(phi, superficial, diameter, gas_density, gas_viscosity, law="Beetstra"):
    """-dp/dy [Pa/m] the gas needs to push `superficial` [m/s] through a uniform fixed bed."""
    eps = 1.0 - phi
    if law in ("Gidaspow", "DiFelice"):
        exchange = gidaspow_exchange if law == "Gidaspow" else di_felice_exchange
        return exchange(phi, superficial / eps, diameter, gas_density, gas_viscosity) * superficial / eps**2
    reynolds = gas_density * superficial * diameter / gas_viscosity
    per_particle = 3.0 * math.pi * gas_viscosity * diameter * superficial * beetstra_dimensionless_drag(phi, reynolds)
    return phi / (math.pi / 6.0 * diameter**3) * per_particle / eps


def minimum_fluidization_velocity(phi, diameter, particle_density, gas_density, gas_viscosity, law="Beetstra"):
    """U_mf [m/s] by bisection (the gradient grows monotonically with U), to 1e-9 relative."""
    weight = phi * (particle_density - gas_density) * GRAVITY

    def short_of_the_weight(u):
        return bed_drag_gradient(phi, u, diameter, gas_density, gas_viscosity, law) < weight

    lo, hi = 0.0, 1.0
    while short_of_the_weight(hi):
        hi *= 2.0
    while hi - lo > 1e-9 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if short_of_the_weight(mid) else (lo, mid)
    return 0.5 * (lo + hi)
