"""Independent references for the coupled-solver validation (numpy only, no ligfoam code).

Beetstra, van der Hoef & Kuipers (2007) monodisperse drag exactly as docs/physics.md §2, the
1D fixed-bed pressure drop of a particle set on a column of full-section layers, the
single-particle settling curve and the minimum fluidization velocity.
"""
import math

import numpy as np

RHO_G = 1.2
MU_G = 1.8e-5
G = 9.81


def _float_if_scalar(x):
    return float(x) if np.ndim(x) == 0 else x


def beetstra_F(phi, re):
    phi = np.asarray(phi, dtype=float)
    re = np.asarray(re, dtype=float)
    eps = 1.0 - phi
    f = 10.0 * phi / eps**2 + eps**2 * (1.0 + 1.5 * np.sqrt(phi))
    with np.errstate(divide="ignore", invalid="ignore"):
        inertial = 0.413 * re / (24.0 * eps**2) * (1.0 / eps + 3.0 * eps * phi + 8.4 * re**-0.343) \
            / (1.0 + 10.0**(3.0 * phi) * re**(-(1.0 + 4.0 * phi) / 2.0))
    return f + np.where(re > 0, inertial, 0.0)


def beta(phi, slip, d, rho=RHO_G, mu=MU_G):
    """Drag coefficient [kg/s] of one particle: F_d = beta (u - v)."""
    eps = 1.0 - np.asarray(phi, dtype=float)
    re = eps * rho * np.abs(slip) * d / mu
    return 3.0 * math.pi * mu * d * eps * beetstra_F(phi, re)


def beta_polydisperse(phi, slip, d, d32, rho=RHO_G, mu=MU_G):
    """Drag coefficient [kg/s] of a sphere of diameter d among solids of Sauter mean d32:
    Yin & Sundaresan's (2009) size factor on Beetstra's F at Re on d32 (Holloway, Yin &
    Sundaresan 2010), F_i = 1/eps + (F - 1/eps)(a y + (1 - a) y^2), y = d / d32,
    a = 1 - 2.66 phi + 9.096 phi^2 - 11.338 phi^3; beta = 3 pi mu d eps F_i."""
    phi = np.asarray(phi, dtype=float)
    eps = 1.0 - phi
    re = eps * rho * np.abs(slip) * d32 / mu
    a = 1.0 - 2.66 * phi + 9.096 * phi**2 - 11.338 * phi**3
    y = d / d32
    f = 1.0 / eps + (beetstra_F(phi, re) - 1.0 / eps) * (a * y + (1.0 - a) * y * y)
    return 3.0 * math.pi * mu * d * eps * f


def mixture_profile_pressure_drop(alpha_by_class, diameters, U, H, polydisperse=True, rho=RHO_G, mu=MU_G):
    """Dynamic pressure drop [Pa] of a fixed bed of several sizes whose layers (H / n thick) hold
    the classes' solids fractions alpha_by_class[k][layer], each layer a uniform mixture at
    superficial U: -dp/dy = sum_k n_k beta_k U / eps^2 (1D steady state, u = U / eps), n_k =
    alpha_k / V_k, with the polydisperse Beetstra law at the layer's d_32 or (polydisperse False)
    the monodisperse law at each class's own diameter."""
    alpha_by_class = np.asarray(alpha_by_class, dtype=float)
    d = np.asarray(diameters, dtype=float)[:, None]
    phi = alpha_by_class.sum(axis=0)
    keep = phi > 0.0
    a_k, phi = alpha_by_class[:, keep], phi[keep]
    eps = 1.0 - phi
    d32 = phi / (a_k / d).sum(axis=0)
    slip = U / eps
    b = beta_polydisperse(phi, slip, d, d32, rho, mu) if polydisperse else beta(phi, slip, d, rho, mu)
    gradient = (a_k / (math.pi / 6.0 * d**3) * b).sum(axis=0) * U / eps**2
    return float(gradient.sum() * H / alpha_by_class.shape[1])


def volume_below(y_plane, y_centre, r):
    """Volume of a sphere below the plane y = y_plane (closed-form cap)."""
    c = np.clip(y_plane - (y_centre - r), 0.0, 2.0 * r)
    return math.pi * c * c * (3.0 * r - c) / 3.0


def layer_weights(y, d, H, ny):
    """w[i, c]: share of sphere i in layer c of a column of full-section layers (spheres inside
    the section in x and z, as the DEM walls keep them)."""
    r = 0.5 * d
    planes = np.linspace(0.0, H, ny + 1)
    below = volume_below(planes[None, :], y[:, None], r[:, None])
    vol = math.pi / 6.0 * d**3
    return np.diff(below, axis=1) / vol[:, None]


def fixed_bed_pressure_drop(y, d, U, W, H, Z, ny, max_solids=0.7, min_void=0.3):
    """Dynamic pressure drop [Pa] of frozen particles (centre heights y, diameters d) in a 1D
    column of ny layers at superficial velocity U, with the model of docs/physics.md §2:
    alpha_s per layer from the exact overlap, alpha_s and u at the particles with the same
    weights, beta_i from Beetstra, K_c = sum_i w_ic beta_i / V_c, and in 1D steady state
    eps dp/dy = -K u with u = U / eps (continuity): dp = sum_c K_c U / eps_c^2 dy."""
    w = layer_weights(y, d, H, ny)
    vp = math.pi / 6.0 * d**3
    dy = H / ny
    vc = W * Z * dy
    alpha = (w * vp[:, None]).sum(axis=0) / vc
    eps = np.maximum(1.0 - alpha, min_void)
    u_cell = U / eps
    phi_p = np.clip(w @ alpha, 0.0, max_solids)
    u_p = w @ u_cell
    b = beta(phi_p, u_p, d)
    K = (w * b[:, None]).sum(axis=0) / vc
    return float(np.sum(K * U / eps**2 * dy)), alpha


def layer_solids_fraction(y, d, W, H, Z, layers):
    """alpha_s of each of `layers` full-section layers: the exact sphere volume below each layer
    face (spherical caps), summed over the spheres, no weights, no clamp."""
    r = 0.5 * np.asarray(d, dtype=float)
    faces = np.linspace(0.0, H, layers + 1)
    below = volume_below(faces[:, None], np.asarray(y)[None, :], r[None, :]).sum(axis=1)
    return np.diff(below) / (W * Z * H / layers)


def gidaspow_exchange(alpha_s, slip, d, rho=RHO_G, mu=MU_G):
    """Gidaspow's (1994) two-fluid momentum exchange K [kg/(m^3 s)] at the interstitial slip:
    Ergun below eps = 0.8, Wen & Yu with C_D = 24/Re_s (1 + 0.15 Re_s^0.687) (0.44 above
    Re_s = 1000), Re_s = eps rho d |slip| / mu, at and above it. Arrays broadcast."""
    alpha_s, slip = np.asarray(alpha_s, dtype=float), np.asarray(slip, dtype=float)
    eps = 1.0 - alpha_s
    ergun = 150.0 * alpha_s**2 * mu / (eps * d * d) + 1.75 * alpha_s * rho * slip / d
    res = eps * rho * d * slip / mu
    with np.errstate(divide="ignore", invalid="ignore"):
        cd = np.where(res < 1000.0, 24.0 / res * (1.0 + 0.15 * res**0.687), 0.44)
    wen_yu = 0.75 * cd * alpha_s * eps * rho * slip / d * eps**-2.65
    return _float_if_scalar(np.where(eps < 0.8, ergun, wen_yu))


def di_felice_exchange(alpha_s, slip, d, rho=RHO_G, mu=MU_G):
    """Di Felice's (1994) n F_d / slip [kg/(m^3 s)] at the interstitial slip: F_d = C_D rho pi d^2/8
    (eps slip)^2 eps^-chi, C_D = (0.63 + 4.8/sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2),
    Re = eps rho d slip / mu. Arrays broadcast."""
    alpha_s, slip = np.asarray(alpha_s, dtype=float), np.asarray(slip, dtype=float)
    eps = 1.0 - alpha_s
    re = eps * rho * d * slip / mu
    cd = (0.63 + 4.8 / np.sqrt(re)) ** 2
    chi = 3.7 - 0.65 * np.exp(-((1.5 - np.log10(re)) ** 2) / 2.0)
    force = cd * rho * math.pi * d * d / 8.0 * (eps * slip) ** 2 * eps**-chi
    return _float_if_scalar(alpha_s / (math.pi / 6.0 * d**3) * force / slip)


def law_bed_gradient(alpha_s, U, d, law="Beetstra", rho=RHO_G, mu=MU_G):
    """-dp/dy [Pa/m] of a uniform fixed bed at superficial U under `law` (Beetstra, Gidaspow,
    DiFelice): in 1D steady state eps dp/dy = -K u with u = U / eps. Arrays broadcast."""
    if law == "Beetstra":
        return uniform_bed_gradient(alpha_s, U, d, rho, mu)
    eps = 1.0 - np.asarray(alpha_s, dtype=float)
    exchange = gidaspow_exchange if law == "Gidaspow" else di_felice_exchange
    return _float_if_scalar(exchange(alpha_s, np.asarray(U, dtype=float) / eps, d, rho, mu) * U / eps**2)


def profile_pressure_drop(alpha, U, d, H, law="Beetstra", rho=RHO_G, mu=MU_G):
    """Dynamic pressure drop [Pa] of a fixed bed whose layers (H / len(alpha) thick) hold the
    solids fractions `alpha`, each taken as a uniform bed at superficial U: the closed form of the
    law on the measured profile, without the exchange's particle-to-cell model. In 1D steady
    state eps dp/dy = -K u with u = U / eps, so -dp/dy = K(alpha_s, U / eps) U / eps^2 (Beetstra:
    K = n beta). Ergun, for comparison: -dp/dy = 150 mu U alpha^2 / (eps^3 d^2) + 1.75 rho U^2 alpha / (eps^3 d)."""
    dy = H / len(alpha)
    total = 0.0
    for a in alpha:
        if a <= 0.0:
            continue
        eps = 1.0 - a
        if law in ("Beetstra", "Gidaspow", "DiFelice"):
            total += law_bed_gradient(a, U, d, law, rho, mu) * dy
        else:
            total += (150.0 * mu * U * a * a / (eps**3 * d * d) + 1.75 * rho * U * U * a / (eps**3 * d)) * dy
    return total


def uniform_bed_gradient(alpha_s, U, d, rho=RHO_G, mu=MU_G):
    """-dp/dy [Pa/m] of a uniform fixed bed (docs/physics.md: 5526 Pa/m at 0.6, 0.3 m/s); alpha_s
    and U may be arrays (broadcast), a float for scalars."""
    alpha_s, U = np.asarray(alpha_s, dtype=float), np.asarray(U, dtype=float)
    eps = 1.0 - alpha_s
    n = alpha_s / (math.pi / 6.0 * d**3)
    re = rho * U * d / mu  # eps rho |u - v| d / mu with u = U / eps
    fd = 3.0 * math.pi * mu * d * U * beetstra_F(alpha_s, re)
    return _float_if_scalar(n * fd / eps)


def minimum_fluidization_velocity(alpha_s, d, rho_s, rho=RHO_G, mu=MU_G, g=G):
    """U at which the uniform-bed drag gradient carries the buoyant weight alpha_s (rho_s - rho) g."""
    target = alpha_s * (rho_s - rho) * g
    lo, hi = 1e-6, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if uniform_bed_gradient(alpha_s, mid, d, rho, mu) < target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def settling_curve(t_end, phi, d, rho_s, rho=RHO_G, mu=MU_G, g=G, dt=1e-5, drag_scale=1.0, gas=0.0):
    """Velocity v(t) (negative: down) of a sphere released at rest in gas moving up at the
    interstitial velocity `gas`, by RK4 of m dv/dt = -(m - V_p rho) g + s beta(phi, |u - v|) (u - v),
    with the drag scaled by s = `drag_scale` (1: the law; other values: what a wrong drag gives).
    Returns (t, v) arrays."""
    vp = math.pi / 6.0 * d**3
    m = vp * rho_s

    def acc(v):
        slip = gas - v
        return (-(m - vp * rho) * g + drag_scale * float(beta(phi, abs(slip), d, rho, mu)) * slip) / m

    n = int(round(t_end / dt))
    ts, vs = [0.0], [0.0]
    v = 0.0
    for i in range(n):
        k1 = acc(v)
        k2 = acc(v + 0.5 * dt * k1)
        k3 = acc(v + 0.5 * dt * k2)
        k4 = acc(v + dt * k3)
        v += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        ts.append((i + 1) * dt)
        vs.append(v)
    return np.array(ts), np.array(vs)


def terminal_velocity(phi, d, rho_s, rho=RHO_G, mu=MU_G, g=G, drag_scale=1.0):
    vp = math.pi / 6.0 * d**3
    weight = vp * (rho_s - rho) * g
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if drag_scale * float(beta(phi, mid, d, rho, mu)) * mid < weight:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
