"""U_mf of a case that asks for it to be computed: the superficial velocity at which the case's
drag law, in a uniform fixed bed at the packed bed's solids fraction, carries the bed's buoyant
weight. The coupled run's own laws compute it (ligfoam-umf, coupling/MinimumFluidization.hpp),
so the launcher restates no drag formula.
"""
import subprocess

from .paths import UMF


def minimum_fluidization_velocity(phi, diameter, particle_density, gas_density, gas_viscosity, law="Beetstra"):
    """U_mf [m/s] to 1e-9 relative; RuntimeError with ligfoam-umf's message if it cannot."""
    cmd = [UMF, "--law", law, "--solids-fraction", repr(phi), "--diameter", repr(diameter),
           "--particle-density", repr(particle_density), "--gas-density", repr(gas_density),
           "--gas-viscosity", repr(gas_viscosity)]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True)
    except FileNotFoundError:
        raise RuntimeError(f"{UMF} is not built (cmake --build build --target ligfoam-umf)") from None
    if r.returncode != 0:
        raise RuntimeError(r.stderr.strip() or f"{' '.join(cmd)} exited {r.returncode}")
    return float(r.stdout)
