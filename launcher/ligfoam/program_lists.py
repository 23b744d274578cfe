"""The lists that a C++ program owns, asked of the program instead of copied: the coupled run's
drag laws (the coupling core, ligfoam-umf --list-laws) and the DEM's contact laws
(dem-side's DemParameterTable, ligfoam-dem-check --list-contact-models)."""
import functools
import subprocess

from .paths import DEM_CHECK, UMF


@functools.lru_cache(maxsize=None)
def listed(program, flag, target):
    """The words `program flag` prints; RuntimeError naming the build target if it cannot."""
    try:
        r = subprocess.run([program, flag], capture_output=True, text=True)
    except FileNotFoundError:
        raise RuntimeError(f"{program} is not built (cmake --build build --target {target})") from None
    if r.returncode != 0 or not r.stdout.split():
        raise RuntimeError(f"{program} {flag} exited {r.returncode}: {r.stderr.strip()}")
    return tuple(r.stdout.split())


def drag_law_names():
    """The coupled run's drag laws, as the coupling core names them."""
    return listed(UMF, "--list-laws", "ligfoam-umf")


def contact_model_names():
    """The DEM's contact laws, as dem-side names them (the paper's first)."""
    return listed(DEM_CHECK, "--list-contact-models", "ligfoam-dem-check")
