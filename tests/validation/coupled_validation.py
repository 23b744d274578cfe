#!/usr/bin/env python3
"""Validation of ligfoamCoupledFoam against independent references (beetstra_reference.py).

    coupled_validation.py <check> --solver EXE --make-case PY --blockmesh EXE --work DIR [...]

Checks (each prints its figures and PASS/FAIL with the tolerance and its reason):
  pack         pack the small bed the other checks use (ligfoam-pack-bed, --pack-bed EXE)
  fixedBed     frozen packed bed, pressure drop vs Beetstra for the measured packing, 3 velocities
  fixedBedGidaspow, fixedBedDiFelice  the same bed with that drag law, vs its closed form on the profile
  settling     one sphere released at rest in still gas, v(t) vs the Beetstra ODE
  dragReaction the same sphere: the still gas column's pressure difference carries its drag
  terminal     one sphere at rest in gas rising at the Beetstra terminal velocity stays at rest
  hydrostatic  a neutrally buoyant sphere at rest in a still gas column stays at rest
  budget       sum of drag on particles + sum of gas sources = 0, every step of a fluidizing run
  umfUp        the up branch alone on the small bed: the fixed-bed holds and U_mf vs the bed's
               structure (umf_offset.py's network of Beetstra cells), 1 %, and vs the bulk alpha_s, 5 %
  umfUpGidaspow, umfUpDiFelice  the same with that drag law, vs its own closed form
  umfSweep     stepped velocity sweep up and down (--hold per speed): each branch as umfUp checks
               its one, against the structure it ran on (1 %) and the bulk alpha_s (5 %); the
               plateau against the weight (3 %) (slow)
  umfSweepGidaspow, umfSweepDiFelice  the same sweep with that drag law, vs its own closed form (slow)

--analyse-only checks the runs already in --work again (after a change to a check, say).
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import beetstra_reference as ref  # noqa: E402
import umf_offset as offset  # noqa: E402

D_P = 1.14e-3
RHO_S = 2500.0
# 2 %: the closed form on the layer profile is itself only as good as its layers: on the bed of
# `pack`, at U = 0.3 m/s, it gives 144.1 Pa on the 60 layers of the mesh, 145.0 on 120 and 145.9 on
# 240 (+1.2 %; 130.8 on 30, where the surface layer is half empty). Measured: 0.3-0.4 % below the
# 60-layer value at 0.1-0.5 m/s; Ergun on the same profile is 6-10 % lower, a drag 10 % off 10 %.
TOL_CLOSED = 0.02
# 1 %: the fixed-bed holds sit 0.2-0.4 % above the structure's network (and the 1D fixed bed
# 0.1-0.2 % above its closed form): the particle-level alpha_s and slip the code takes where the
# reference has cell values. A drag 3 % off moves U_mf by ~2.3 % (Re_p ~ 50).
TOL_UMF_STRUCTURE = 0.01
CELL = 0.01 / 3   # the sweep preset's cubic cell [m] (cases/coupled/make_case.py)
MIN_VOID_FRACTION = 0.3  # the solver's default (coupling/CouplingSettings.hpp), which the presets keep


def run(cmd, cwd, log):
    with open(log, "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited with {r.returncode}; see {log}:\n" + open(log).read()[-3000:])


def make_and_run(a, preset, name, *extra):
    case = os.path.join(a.work, name)
    if a.analyse_only:
        if not os.path.exists(os.path.join(case, "log.run")):
            sys.exit(f"FAIL: --analyse-only, but {case} has no run (log.run) to analyse")
        print(f"{name}: analysing the run in {case} (--analyse-only)")
        return case
    shutil.rmtree(case, ignore_errors=True)
    run([sys.executable, a.make_case, preset, case, *extra], a.work, os.path.join(a.work, name + ".make.log"))
    run([a.blockmesh], case, os.path.join(case, "log.blockMesh"))
    start = time.time()
    run([a.solver], case, os.path.join(case, "log.run"))
    print(f"{name}: ran in {time.time() - start:.1f} s wall")
    return case


def log_lines(case, prefix):
    return [l for l in open(os.path.join(case, "log.run")) if l.startswith(prefix)]


def particle_history(case):
    """(t, mean velocity, mean position) per step from the solver's 'particles' lines."""
    num = r"(\S+)"
    pat = re.compile(rf"particles t = {num} meanVelocity \({num} {num} {num}\) meanPosition \({num} {num} {num}\)")
    rows = [[float(g) for g in pat.match(l).groups()] for l in log_lines(case, "particles t =")]
    a = np.array(rows[1:])  # the first line is the constructor's, repeated by step 1
    return a[:, 0], a[:, 1:4], a[:, 4:7]


def verdict(ok, what):
    print(("PASS " if ok else "FAIL ") + what)
    return ok


def frame_at(case, frame):
    """Centres and diameters of the case's particles.h5 frame `frame` (negative from the end)."""
    import h5py
    with h5py.File(os.path.join(case, "particles.h5"), "r") as f:
        offsets, counts = f["frames/offset"][:], f["frames/count"][:]
        frame = frame % len(counts)
        rows = slice(int(offsets[frame]), int(offsets[frame] + counts[frame]))
        return f["particles/position"][rows], f["particles/diameter"][rows]


def check_pack(a):
    out = os.path.join(a.work, "packedBed")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(a.work, exist_ok=True)
    run([a.pack_bed, "-o", out, "--particles", str(a.particles), "--width", str(a.width),
         "--fill-height", "0.1"], a.work, os.path.join(a.work, "pack.log"))
    print(open(os.path.join(a.work, "pack.log")).read().splitlines()[-1])
    return True


def restart(a):
    r = os.path.join(a.work, "packedBed", "packedBed.restart")
    if not os.path.exists(r):
        sys.exit(f"FAIL: {r} missing (the pack check makes it)")
    return r


FIXED_BED_H, FIXED_BED_LAYERS = 0.2, 60   # the fixedBed preset's column


def frozen_bed(a, name, U, *extra):
    """Run the fixedBed preset at superficial U: the particles (centres x, diameters d), the
    dynamic pressure drop [Pa] of its last two steps, and the layers' exact solids fractions."""
    H = FIXED_BED_H
    case = make_and_run(a, "fixedBed", name, "--restart", restart(a), "--velocity", str(U),
                        "--width", str(a.width), "--snapshot-rate", "100", *extra)
    x, d = frame_at(case, 0)
    dps = [float(l.split()[2]) - float(l.split()[4]) - ref.RHO_G * ref.G * H
           for l in log_lines(case, "bedPressure")[-2:]]
    return x, d, dps, ref.layer_solids_fraction(x[:, 1], d, a.width, H, 0.01, FIXED_BED_LAYERS)


def check_fixed_bed(a):
    ok = True
    H, ny = FIXED_BED_H, FIXED_BED_LAYERS
    # U_mf of this packing, to show that the three velocities are below it
    for U in (0.1, 0.3, 0.5):
        x, d, dps, layers = frozen_bed(a, f"fixedBed.U{U}", U)
        predicted, alpha = ref.fixed_bed_pressure_drop(x[:, 1], d, U, a.width, H, 0.01, ny)
        measured = dps[-1]
        bulk = float(np.mean(alpha[2:int(0.7 * np.argmax(alpha < 0.3))]))
        umf = ref.minimum_fluidization_velocity(bulk, D_P, RHO_S)
        height = float(np.sum(alpha) * H / ny / bulk)
        uniform = ref.uniform_bed_gradient(bulk, U, D_P) * height
        rel = measured / predicted - 1.0
        # the closed form on the measured layer profile, apart from the exchange's model (and Ergun)
        closed = ref.profile_pressure_drop(layers, U, D_P, H)
        ergun = ref.profile_pressure_drop(layers, U, D_P, H, law="Ergun")
        rel_closed = measured / closed - 1.0
        print(f"fixedBed U = {U} m/s: Beetstra's closed form on the layer profile {closed:.4f} Pa "
              f"({100 * rel_closed:+.3f} %); Ergun on it {ergun:.4f} Pa, for comparison")
        print(f"fixedBed U = {U} m/s: measured dp {measured:.4f} Pa, Beetstra for the measured packing "
              f"{predicted:.4f} Pa ({100 * rel:+.3f} %); steady to {abs(dps[1] - dps[0]):.1e} Pa/step; "
              f"for information: bulk alpha_s {bulk:.4f}, bed height {height:.4f} m, uniform-bed Beetstra "
              f"{uniform:.2f} Pa, U_mf at the bulk packing {umf:.3f} m/s")
        ok &= verdict(U < umf, f"U = {U} m/s is below U_mf = {umf:.3f} m/s of this packing")
        # 2 %: the prediction is the 1D steady balance eps dp/dy = -K u of the same model (Beetstra
        # at alpha_s(x_i), exact layer overlaps); what it leaves out -- convection across the bed
        # surface (rho u^2 / 2 ~ 1 Pa), viscous stress, the discrete face interpolation -- is
        # below 1 % here.
        ok &= verdict(abs(rel) < 0.02, f"fixedBed U = {U}: |dp / dp_Beetstra - 1| = {abs(rel):.2e} < 0.02")
        # TOL_CLOSED: the closed form takes each 3.3 mm layer as a uniform bed, where the solver takes
        # beta of each particle at alpha_s interpolated from the cells it spans.
        ok &= verdict(abs(rel_closed) < TOL_CLOSED, f"fixedBed U = {U}: |dp / dp_closed form on the profile - 1| = "
                      f"{abs(rel_closed):.2e} < {TOL_CLOSED:g}")
    return ok


def check_fixed_bed_law(a, law):
    """The frozen bed of fixedBed with the coupled run's drag law set to `law`: its pressure drop
    against that law's closed form on the measured layer profile, at the same velocities."""
    ok = True
    H = FIXED_BED_H
    for U in (0.1, 0.3, 0.5):
        _, _, dps, layers = frozen_bed(a, f"fixedBed{law}.U{U}", U, "--drag-model", law)
        measured = dps[-1]
        closed = ref.profile_pressure_drop(layers, U, D_P, H, law=law)
        beetstra = ref.profile_pressure_drop(layers, U, D_P, H)
        rel = measured / closed - 1.0
        print(f"fixedBed{law} U = {U} m/s: measured dp {measured:.4f} Pa, {law}'s closed form on the layer "
              f"profile {closed:.4f} Pa ({100 * rel:+.3f} %); Beetstra's on it {beetstra:.4f} Pa")
        # TOL_CLOSED, as for Beetstra (the profile's own layer dependence)
        ok &= verdict(abs(rel) < TOL_CLOSED, f"fixedBed{law} U = {U}: |dp / dp_closed form - 1| = {abs(rel):.2e} "
                      f"< {TOL_CLOSED:g}")
    return ok


BIDISPERSE = ((1.14e-3, 0.5), (2.28e-3, 0.5))   # the classes of bidisperse_packing.py's bed
BIDISPERSE_SIZES = [dk for dk, _ in BIDISPERSE]


def bidisperse_flags():
    """make_case.py's --dem flags of those classes."""
    return [arg for k, (dk, wk) in enumerate(BIDISPERSE, start=1)
            for arg in ("--dem", f"sizeClass{k}Diameter={dk!r}", "--dem", f"sizeClass{k}MassFraction={wk!r}")]


def class_layers(x, d, width):
    """Each class's exact solids fractions in the column's layers, or None if some sphere is of
    neither size."""
    of_class = [np.isclose(d, dk) for dk in BIDISPERSE_SIZES]
    if sum(int(m.sum()) for m in of_class) != len(d):
        return None
    return [ref.layer_solids_fraction(x[m, 1], d[m], width, FIXED_BED_H, 0.01, FIXED_BED_LAYERS) for m in of_class]


def check_fixed_bed_polydisperse(a):
    """The bidisperse packed bed of bidisperse_packing.py (1.14 and 2.28 mm, half the mass each),
    frozen, with the polydisperse Beetstra law: its pressure drop against that law's closed form
    on the measured profiles of the two classes (each layer a uniform mixture at its d_32). The
    monodisperse law at each class's own diameter, on the same profiles, is printed beside it and
    must lie outside the band, so that the check can tell the two apart."""
    ok = True
    H = FIXED_BED_H
    for U in (0.3, 0.6):
        x, d, dps, _ = frozen_bed(a, f"fixedBedPolydisperse.U{U}", U, "--drag-model", "BeetstraPolydisperse",
                                  *bidisperse_flags())
        measured = dps[-1]
        layers = class_layers(x, d, a.width)
        if layers is None:
            return verdict(False, f"fixedBedPolydisperse: diameters other than {BIDISPERSE_SIZES} in the bed")
        closed = ref.mixture_profile_pressure_drop(layers, BIDISPERSE_SIZES, U, H)
        mono = ref.mixture_profile_pressure_drop(layers, BIDISPERSE_SIZES, U, H, polydisperse=False)
        rel = measured / closed - 1.0
        print(f"fixedBedPolydisperse U = {U} m/s: measured dp {measured:.4f} Pa, the polydisperse law's closed "
              f"form on the classes' layer profiles {closed:.4f} Pa ({100 * rel:+.3f} %); the monodisperse law at "
              f"each class's diameter on them {mono:.4f} Pa ({100 * (mono / closed - 1):+.2f} %)")
        # TOL_CLOSED, as for the monodisperse laws (each 3.3 mm layer taken as uniform)
        ok &= verdict(abs(rel) < TOL_CLOSED, f"fixedBedPolydisperse U = {U}: |dp / dp_closed form - 1| = "
                      f"{abs(rel):.2e} < {TOL_CLOSED:g}")
        ok &= verdict(abs(mono / closed - 1) > 2 * TOL_CLOSED,
                      f"fixedBedPolydisperse U = {U}: the monodisperse law differs by {abs(mono / closed - 1):.1%}, "
                      f"more than twice the band")
    return ok


def mixture_umf(layers, sizes, H, weight, polydisperse=True):
    """U_mf of the polydisperse law's (or the monodisperse law's) closed form on the classes'
    layer profiles: the superficial velocity whose pressure drop carries the buoyant weight."""
    return offset.bisect(lambda u: ref.mixture_profile_pressure_drop(layers, sizes, u, H, polydisperse), weight,
                         1e-3, 10.0)


def check_umf_up_polydisperse(a):
    """The up branch on the bidisperse column with the polydisperse Beetstra law, particles free:
    four fixed-bed holds at 0.3-0.85 of the law's U_mf and two fluidized ones, against the law's
    closed form on the classes' measured layer profiles (2 % on the holds, 5 % on U_mf, the
    issue's bands for a closed form at the measured packing). The speeds come from the packed
    bed's own profiles (packedBed.json), before anything runs."""
    sizes = BIDISPERSE_SIZES
    with open(os.path.join(a.work, "packedBed", "packedBed.json")) as f:
        packed = json.load(f)
    slab = packed["solidsFractionProfile"]["slabHeight"]
    profiles = [c["solidsFractionProfile"] for c in packed["sizeClasses"]]
    volume = sum(c["particles"] * math.pi / 6.0 * c["diameter_m"] ** 3 for c in packed["sizeClasses"])
    weight = volume * (RHO_S - ref.RHO_G) * ref.G / (a.width * 0.01)
    expected = mixture_umf(profiles, sizes, slab * len(profiles[0]), weight)
    speeds = [round(f * expected, 2) for f in (0.3, 0.5, 0.7, 0.85, 1.4, 1.6)]
    case, means, _ = sweep_holds(a, "umfUpPolydisperse", speeds, "BeetstraPolydisperse", *bidisperse_flags())
    x, d = frame_at(case, 0)
    layers = class_layers(x, d, a.width)
    if layers is None:
        return verdict(False, f"umfUpPolydisperse: diameters other than {BIDISPERSE_SIZES} in the bed")
    fixed = speeds[:4]
    closed = [ref.mixture_profile_pressure_drop(layers, sizes, u, FIXED_BED_H) for u in fixed]
    mono = [ref.mixture_profile_pressure_drop(layers, sizes, u, FIXED_BED_H, polydisperse=False) for u in fixed]
    umf = offset.sweep_crossing(list(zip(fixed, means[:4])), weight, u_max=max(fixed))
    umf_ref = mixture_umf(layers, sizes, FIXED_BED_H, weight)
    umf_mono = mixture_umf(layers, sizes, FIXED_BED_H, weight, polydisperse=False)
    print("umfUpPolydisperse: U [m/s] -> dp [Pa] (mean over the second half of each hold), the polydisperse law's "
          "closed form on the classes' profiles, the monodisperse law's at each class's diameter:")
    for i, (u, p) in enumerate(zip(speeds, means)):
        extra = f"  {closed[i]:9.2f} ({p / closed[i] - 1:+.2%})  {mono[i]:9.2f}" if i < 4 else ""
        print(f"    {u:.2f}  {p:9.2f}  ({p / weight:.3f} of the weight){extra}")
    plateau = float(np.mean(means[4:]))
    print(f"umfUpPolydisperse: weight per area {weight:.2f} Pa, plateau {plateau:.2f} Pa ({plateau / weight - 1:+.2%}); "
          f"U_mf {umf:.4f} m/s, the closed form's {umf_ref:.4f} ({umf / umf_ref - 1:+.2%}), the monodisperse "
          f"law's {umf_mono:.4f}; from the packed bed's profiles, before the run, {expected:.4f}")
    worst = max(abs(p / c - 1) for p, c in zip(means, closed))
    ok = verdict(worst < TOL_CLOSED, f"umfUpPolydisperse: fixed-bed holds |dp / dp_closed - 1| = {worst:.2%}, "
                                     f"limit {TOL_CLOSED:.0%}")
    return ok & verdict(abs(umf / umf_ref - 1) < 0.05, f"umfUpPolydisperse: |U_mf / U_mf,closed - 1| = "
                                                       f"{abs(umf / umf_ref - 1):.2%}, limit 5 %")


def check_settling(a):
    case = make_and_run(a, "settling", "settling")
    t, v, x = particle_history(case)
    phi = math.pi / 6.0 * D_P**3 / 0.02**3  # one sphere in one 20 mm cell
    T, V = ref.settling_curve(t[-1] + 1e-3, phi, D_P, RHO_S)
    expected = np.interp(t, T, V)
    sel = t >= 0.01
    rel = np.abs(v[sel, 1] / expected[sel] - 1.0)
    vt = ref.terminal_velocity(phi, D_P, RHO_S)
    print(f"settling: v({t[-1]:.3f} s) = {v[-1, 1]:.6f} m/s, Beetstra ODE {expected[-1]:.6f} m/s; max relative "
          f"deviation over t >= 0.01 s {rel.max():.2e}; terminal velocity of the ODE {vt:.4f} m/s at "
          f"alpha_s {phi:.2e} (docs/physics.md: 6.04 m/s at alpha_s -> 0); the 0.2 m box allows "
          f"{-v[-1, 1] / vt:.0%} of it (98 % would need ~6.5 m of fall), see the terminal check")
    # 2e-4: what differs from the ODE -- alpha_s(x_i) changing by 1e-4 as the sphere crosses cell
    # faces (drag changes by ~1e-4 of that), the gas the sphere displaces (eps u = phi v: 1e-4 of v
    # at phi = 7e-5), the DEM's velocity-Verlet with the drag coefficient held over a CFD step
    # (O(dt/tau) = 1e-4 / 0.6 per step, not cumulative) -- is each ~1e-5 to 1e-4 (measured 5e-6).
    # A drag off by 10 % moves v by far more: the same ODE with the drag scaled tells how much.
    tol = 2e-4
    wrong = {}
    for scale in (0.9, 1.1):
        Ts, Vs = ref.settling_curve(t[-1] + 1e-3, phi, D_P, RHO_S, drag_scale=scale)
        wrong[scale] = np.abs(np.interp(t[sel], Ts, Vs) / expected[sel] - 1.0).max()
    print(f"settling: a drag scaled by 0.9 or 1.1 would deviate by {wrong[0.9]:.2e}, {wrong[1.1]:.2e}")
    return verdict(rel.max() < tol and min(wrong.values()) > 5 * tol,
                   f"settling: max |v / v_ODE - 1| = {rel.max():.2e} < {tol:g}, and drags 10 % off would give "
                   f"{min(wrong.values()):.1e} (> 5 x the tolerance)")


def check_drag_reaction(a):
    """The gas feels the drag's reaction, with its sign and rho_g: the settling sphere of `settling`
    pushes the still gas of its closed column down with beta |v|, which the gas can only hold by a
    pressure rising downwards, so rho_g A (p_rgh(bottom cell) - p_rgh(top cell)) = beta |v|, the drag
    on the sphere from the independent Beetstra reference at the sphere's velocity. (The budget and
    gasSources checks sum the sources the solver builds; this one sees how UEqn uses them.)"""
    case = make_and_run(a, "settling", "dragReaction")
    t, v, x = particle_history(case)
    end = sorted((n for n in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", n) and float(n) > 0), key=float)[-1]
    p_rgh = written_scalar_field(os.path.join(case, end, "p_rgh"))
    side, cell = 0.02, 0.2 / len(p_rgh)
    phi = math.pi / 6.0 * D_P**3 / (side * side * cell)
    speed = -v[-1, 1]
    drag = float(ref.beta(phi, speed, D_P)) * speed
    reaction = ref.RHO_G * side * side * (p_rgh[0] - p_rgh[-1])
    inside = 1 <= int(x[-1, 1] / cell) <= len(p_rgh) - 2   # between the two cell centres compared
    rel = reaction / drag - 1.0
    print(f"dragReaction: t = {end} s, sphere at y = {x[-1, 1]:.4f} m falling at {speed:.5f} m/s: Beetstra drag "
          f"{drag:.6e} N; the gas column's pressure difference x area {reaction:.6e} N ({rel:+.2e})")
    # 2e-3: the drag the last gas step used was taken at the sphere's velocity one CFD step earlier
    # (a dt / v = 9.81 x 1e-4 / 1.6 ~ 6e-4 of it); eps = 1 - 1e-4 in the sphere's cell and the
    # sphere's own pressure force (V_p dp/dy, 1e-4 of the drag) are smaller still. A sign error in
    # UEqn's drag source gives -2, a rho_g factor 0.2 or more.
    return verdict(inside and abs(rel) < 2e-3,
                   f"dragReaction: |rho_g A dp_rgh / (beta |v|) - 1| = {abs(rel):.1e} < 2e-3 (sphere between the "
                   f"cell centres: {inside})")


def check_terminal_steady(a):
    """A sphere released at rest in gas rising just below its terminal slip: it relaxes to the
    small downward velocity u - v_t and stays there, at the full terminal slip (Re ~ 450, where
    `settling` only reaches 28 % of v_t in its 0.2 m box). The steady value moves by the change
    of v_t that a drag error makes."""
    phi = math.pi / 6.0 * D_P**3 / 0.02**3
    vt = ref.terminal_velocity(phi, D_P, RHO_S)
    drift = 0.02   # m/s: the sphere moves about 6 cm in the 3 s, well inside the box
    u = vt - drift  # interstitial gas velocity the sphere sees
    case = make_and_run(a, "terminal", "terminalSteady", "--velocity", f"{(1.0 - phi) * u:.9g}", "--end-time", "3")
    t, v, x = particle_history(case)
    T, V = ref.settling_curve(t[-1] + 1e-3, phi, D_P, RHO_S, gas=u)
    late = t >= 0.5
    dev = np.abs(v[late, 1] - np.interp(t[late], T, V)).max()
    wrong = {s: u - ref.terminal_velocity(phi, D_P, RHO_S, drag_scale=s) for s in (0.99, 1.01)}
    print(f"terminalSteady: gas u = {u:.5f} m/s, v_t = {vt:.5f} m/s; v({t[-1]:.2f} s) = {v[-1, 1]:+.6f} m/s, the ODE "
          f"{V[-1]:+.6f}, u - v_t = {-drift:+.6f}; max |v - v_ODE| over t >= 0.5 s {dev:.1e} m/s; a drag 1 % off "
          f"would settle at {wrong[0.99]:+.4f} or {wrong[1.01]:+.4f} m/s")
    # The ODE relaxes with tau = v_t / (1.6 g) = 0.38 s (F ~ slip^1.6 here): by 3 s it is within
    # 0.02 e^-7.9 = 7e-6 m/s of u - v_t, a steady state. The coupled run may differ from it by
    # what `settling` allows, 2e-4 of the slip (1.2e-3 m/s); a 1 % drag error moves it 0.03 m/s.
    tol = 2e-4 * vt
    steady = abs(V[-1] + drift) < 2e-5
    return verdict(dev < tol and steady and min(abs(w + drift) for w in wrong.values()) > 10 * tol,
                   f"terminalSteady: max |v - v_ODE| = {dev:.1e} < {tol:.1e} m/s, the ODE steady at u - v_t "
                   f"to {abs(V[-1] + drift):.0e} m/s")


def check_terminal(a):
    phi = math.pi / 6.0 * D_P**3 / 0.02**3
    vt = ref.terminal_velocity(phi, D_P, RHO_S)
    # The sphere sees the interstitial velocity U_s / eps of its cell: the slip is vt at U_s = eps vt.
    U = (1.0 - phi) * vt
    case = make_and_run(a, "terminal", "terminal", "--velocity", f"{U:.9g}")
    t, v, x = particle_history(case)
    # The drift a 2 % error in the terminal velocity would give after the same time: the ODE of a
    # sphere at rest in gas at U whose drag is scaled so its terminal velocity is 0.98 vt.
    vp = math.pi / 6.0 * D_P**3
    m = vp * RHO_S
    weight = vp * (RHO_S - ref.RHO_G) * ref.G
    scale = weight / (float(ref.beta(phi, 0.98 * vt, D_P)) * 0.98 * vt)
    w, dt = 0.0, 1e-5
    for _ in range(int(round(t[-1] / dt))):
        w += dt * (-weight + scale * float(ref.beta(phi, abs(U / (1 - phi) - w), D_P)) * (U / (1 - phi) - w)) / m
    drift = abs(v[-1, 1])
    print(f"terminal: gas U_s = {U:.5f} m/s (terminal velocity {vt:.5f} m/s at alpha_s {phi:.2e}); after "
          f"{t[-1]:.3f} s the sphere moves at {v[-1, 1]:+.3e} m/s and moved {x[-1, 1] - 0.1:+.3e} m; "
          f"a 2 % terminal-velocity error would give {w:+.3e} m/s")
    # The tolerance is the drift of a 2 % error in v_t (the brief), from the same ODE.
    return verdict(drift < abs(w), f"terminal: |v| = {drift:.3e} m/s < {abs(w):.3e} m/s (2 % of v_t)")


def check_hydrostatic(a):
    case = make_and_run(a, "hydrostatic", "hydrostatic")
    t, v, x = particle_history(case)
    speed = np.abs(v).max()
    moved = np.abs(x - np.array([0.01, 0.1, 0.01])).max()
    print(f"hydrostatic: over {t[-1]:.3f} s max |v| {speed:.3e} m/s, max displacement {moved:.3e} m "
          f"(without the pressure-gradient force it would fall at g t = {ref.G * t[-1]:.2f} m/s)")
    # 1e-9: rho_s = rho_g, so -V_p grad p = V_p rho_g g balances m g to round-off (1e-16 relative);
    # a pressure conversion off by 1e-6 relative would already give 1e-6 m/s.
    return verdict(speed < 1e-9 and moved < 1e-9, "hydrostatic: max |v| < 1e-9 m/s and displacement < 1e-9 m")


def check_budget(a):
    case = make_and_run(a, "budget", "budget", "--restart", restart(a), "--width", str(a.width))
    pat = re.compile(r"momentumBudget particles \((\S+) (\S+) (\S+)\) gas \((\S+) (\S+) (\S+)\) "
                     r"sumOfMagnitudes (\S+) relativeResidual (\S+)")
    rows = np.array([[float(g) for g in pat.match(l).groups()] for l in log_lines(case, "momentumBudget")])
    worst = rows[:, 7].max()
    t, v, x = particle_history(case)
    moving = np.abs(v).max()
    print(f"budget: {len(rows)} steps; particle drag y from {rows[0, 1]:.6e} to {rows[-1, 1]:.6e} N, gas "
          f"{rows[0, 4]:.6e} to {rows[-1, 4]:.6e} N; worst |sum| / sum |F_i| = {worst:.2e}; mean particle "
          f"speed up to {moving:.3e} m/s (the DEM advanced)")
    ok = verdict(len(rows) >= 50 and moving > 1e-4, "budget: a fluidizing run of >= 50 steps with moving particles")
    # 1e-12: both sums use the same weights, beta_i and v_i (sum_c w_ic = 1 per particle), so they
    # differ only by the round-off of ~1e4 terms (~1e-15 each, relative).
    ok &= verdict(worst < 1e-12, f"budget: max relative residual {worst:.2e} < 1e-12")
    return ok & check_voidfraction_field(case, a.width)


def written_scalar_field(path):
    """internalField of an ASCII volScalarField as a numpy array."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", text)
    if not m:
        sys.exit(f"FAIL: {path}: no nonuniform ASCII internalField")
    values = np.array(m.group(2).split(), dtype=float)
    if len(values) != int(m.group(1)):
        sys.exit(f"FAIL: {path}: {len(values)} values, the header says {m.group(1)}")
    return values


def check_voidfraction_field(case, width):
    """The solver's own written void fraction holds the particles' volume: sum (1 - eps_c) V_c =
    sum V_p, except in cells at the clamp eps = minVoidFraction, which can only hold less."""
    times = sorted((float(n), n) for n in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", n) and float(n) > 0)
    eps = written_scalar_field(os.path.join(case, times[-1][1], "voidfraction"))
    cell_volume = width * 0.2 * 0.01 / len(eps)    # the budget column: width x 0.2 x 0.01 m, one column of cells
    particles = json.load(open(os.path.join(os.path.dirname(case), "packedBed", "packedBed.json")))["particles"]
    solids = particles * math.pi / 6.0 * D_P**3
    held = float(np.sum(1.0 - eps) * cell_volume)
    clamped = int(np.sum(eps <= MIN_VOID_FRACTION + 1e-12))
    rel = held / solids - 1.0
    print(f"voidfraction: t = {times[-1][1]} s, {len(eps)} cells, eps from {eps.min():.4f} to {eps.max():.4f}, "
          f"{clamped} at the clamp {MIN_VOID_FRACTION}; sum (1 - eps) V_c = {held:.9e} m3, {particles} spheres "
          f"hold {solids:.9e} m3 (relative {rel:+.1e})")
    # 1e-8: the field is written with 10 significant digits (5e-11 relative per value, 60 values);
    # the exchange itself conserves the volume to round-off (sum_c w_ic = 1). The field lags the
    # particles by a step (it is the old-time level), which moves no volume: none leaves the column.
    if clamped:
        return verdict(rel < 1e-8, f"voidfraction: with {clamped} clamped cells the field holds no more than the "
                       f"particles ({rel:+.1e})")
    return verdict(abs(rel) < 1e-8, f"voidfraction: |sum (1 - eps) V_c / sum V_p - 1| = {abs(rel):.1e} < 1e-8")


def check_gas_sources(a):
    """The gas sources the solver writes, against the particles they come from, built here
    without the code's weights: in the one-cell-wide column a sphere's share of a layer of cells
    is the difference of two spherical caps. Per step n (fields written every step):
      Ksl^n = sum_i w_ic beta_i / (rho_g V_c) and dragSource^n = sum_i w_ic beta_i v_i / (rho_g V_c),
    with the particles of the snapshot at t_(n-1) and beta_i of the forces dump there; and the
    gas momentum source rho_g V_c (dragSource - Ksl U^(n-1)) summed over the cells against the
    particles' drag sum_i beta_i (u_i - v_i) of the dump (equal and opposite). The two staggerings
    of the coupling are measured: the gas equation takes Ksl U implicitly (U^n), and the particles
    integrate beta (u - v) over the DEM substeps while v moves (v^n against v^(n-1))."""
    import h5py
    steps = 20
    case = make_and_run(a, "budget", "gasSources", "--restart", restart(a), "--width", str(a.width),
                        "--end-time", f"{steps * 1e-4:g}", "--write-interval", "1e-4", "--snapshot-rate", "10000",
                        "--particle-forces", "forces.txt")
    r, ny, height, rho = D_P / 2, 60, 0.2, ref.RHO_G
    dy = height / ny
    vc = a.width * dy * 0.01
    edges = np.arange(ny + 1) * dy

    def layer_weights(yc):
        h = np.clip(edges[:, None] - yc[None, :], -r, r) + r          # cap heights below each edge
        w = np.diff(math.pi * h**2 * (3 * r - h) / 3, axis=0)          # (cells, spheres)
        return w / w.sum(axis=0)   # a sphere's sliver outside the box (its wall overlap) stays its own

    forces = {}
    for line in open(os.path.join(case, "forces.txt.0")):
        if not line.startswith("#"):
            t, pid, *vals = line.split()
            forces.setdefault(round(float(t), 9), {})[int(pid)] = [float(v) for v in vals]
    with h5py.File(os.path.join(case, "particles.h5"), "r") as f:
        offsets, counts = f["frames/offset"][:], f["frames/count"][:]
        frames = []
        for o, n in zip(offsets, counts):
            ids = f["particles/id"][o:o + n]
            order = np.argsort(ids)
            frames.append((ids[order], f["particles/position"][o:o + n][order], f["particles/velocity"][o:o + n][order]))
    names = sorted((n for n in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", n)), key=float)

    def vector_field(t, name):
        text = open(os.path.join(case, t, name)).read()
        m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*\d+\s*\((.*?)\n\)\s*;", text, re.S)
        if m is None:
            return np.zeros((ny, 3))
        return np.array([[float(v) for v in c.split()] for c in re.findall(r"\(([^)]*)\)", m.group(1))])

    worst_k = worst_s = worst_budget = worst_implicit = worst_substeps = overlap = 0.0
    for n in range(2, len(names)):   # step 1 starts from U = 0: its explicit budget is trivially 0
        ids, x, v = frames[n - 1]
        dump = forces[round(float(names[n - 1]), 9)]
        beta = np.array([dump[i][0] for i in ids])
        drag = np.array([dump[i][1:] for i in ids]).sum(axis=0)
        w = layer_weights(x[:, 1])
        walls = np.minimum.reduce([x[:, 0], a.width - x[:, 0], x[:, 2], 0.01 - x[:, 2], x[:, 1]])
        overlap = max(overlap, float(np.max(r - walls)))
        ksl = written_scalar_field(os.path.join(case, names[n], "Ksl"))
        source = vector_field(names[n], "dragSource")
        u_old, u_new = vector_field(names[n - 1], "U"), vector_field(names[n], "U")
        k_here = w @ beta / (rho * vc)
        s_here = w @ (beta[:, None] * v) / (rho * vc)
        worst_k = max(worst_k, np.abs(k_here - ksl).max() / np.abs(ksl).max())
        worst_s = max(worst_s, np.abs(s_here - source).max() / np.abs(source).max())
        gas = rho * vc * (source - ksl[:, None] * u_old).sum(axis=0)
        worst_budget = max(worst_budget, np.linalg.norm(drag + gas) / np.linalg.norm(drag))
        implicit = rho * vc * (ksl[:, None] * (u_new - u_old)).sum(axis=0)
        worst_implicit = max(worst_implicit, np.linalg.norm(implicit) / np.linalg.norm(drag))
        v_next = frames[n][2]
        substeps = 0.5 * (beta[:, None] * (v_next - v)).sum(axis=0)
        worst_substeps = max(worst_substeps, np.linalg.norm(substeps) / np.linalg.norm(drag))
    print(f"gasSources: {len(names) - 2} steps; Ksl against the caps' sum {worst_k:.1e}, dragSource {worst_s:.1e} "
          f"(of their largest values); gas source with U^(n-1) + particle drag: {worst_budget:.1e} of the drag; "
          f"staggering: the implicit U^n moves the gas source by {worst_implicit:.1e}, the particles' v over the DEM "
          f"substeps their drag impulse by {worst_substeps:.1e}")
    # The caps are the exact sphere-layer volumes but for the sliver a sphere pushes through a side
    # wall (its contact overlap delta): the code leaves it out and renormalises, the caps keep it in
    # the layer of the sphere's centre; it is at most 0.75 (delta / R)^2 of the sphere (twice that
    # for a corner). Plus the 10 written digits (5e-11 of each value).
    tol = 1e-8 + 1.5 * (max(overlap, 0.0) / r) ** 2
    ok = verdict(worst_k < tol and worst_s < tol,
                 f"gasSources: Ksl and dragSource equal the caps' sums to {max(worst_k, worst_s):.1e} < {tol:.1e} "
                 f"(largest wall overlap {overlap:.2e} m)")
    # The budget holds to the written digits: its two sides are the same products, summed here
    # from the written fields and the dump.
    ok &= verdict(worst_budget < 1e-8, f"gasSources: gas source + particle drag = {worst_budget:.1e} of the drag < 1e-8")
    # The staggerings are what the explicit exchange gives up: a step moves U and v by dt / tau of
    # their difference (tau = m_p / beta ~ 0.06 s for a particle, longer for the bed), ~2e-3 per
    # step; a sign or rho_g error in the sources would be of order 1.
    return ok & verdict(worst_implicit < 1e-2 and worst_substeps < 1e-2,
                        f"gasSources: the staggerings {worst_implicit:.1e} and {worst_substeps:.1e} < 1e-2 of the drag")


def law_umf(alpha_s, law):
    """U_mf of `law` at alpha_s from the reference's own drag (beetstra_reference.py, written apart
    from the code): the uniform bed's drag gradient carries the buoyant weight."""
    target = alpha_s * (RHO_S - ref.RHO_G) * ref.G
    lo, hi = 1e-6, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ref.law_bed_gradient(alpha_s, mid, D_P, law) < target else (lo, mid)
    return 0.5 * (lo + hi)


def sweep_holds(a, name, speeds, law="Beetstra", *extra):
    """Run the sweep preset through `speeds` (a.hold each) on the packed bed: the case and the
    bed's dynamic pressure drop [Pa] per hold (the mean over its second half, and its standard
    deviation there)."""
    hold = a.hold
    case = make_and_run(a, "sweep", name, "--restart", restart(a), "--width", str(a.width),
                        "--sweep", ",".join(map(str, speeds)), "--hold", str(hold), "--binary",
                        "--snapshot-rate", str(1.0 / hold), *(["--drag-model", law] if law != "Beetstra" else []),
                        *extra)
    dp = np.array([float(l.split()[2]) - float(l.split()[4]) - ref.RHO_G * ref.G * 0.2
                   for l in log_lines(case, "bedPressure")])
    tp = np.arange(1, len(dp) + 1) * 1e-4
    halves = [dp[(tp > (i + 0.5) * hold) & (tp <= (i + 1) * hold)] for i in range(len(speeds))]
    return case, [float(h.mean()) for h in halves], [float(h.std()) for h in halves]


def bulk_packing(y, d, width):
    """Bulk alpha_s of a bed (centre heights y, diameters d): the exact layer fractions over the
    full section, without the two layers at each end of the bed."""
    w = ref.layer_weights(y, d, 0.2, 60)
    alpha = (w * (math.pi / 6.0 * d**3)[:, None]).sum(axis=0) / (width * 0.01 * 0.2 / 60)
    filled = alpha[alpha > 0.5]
    return float(np.mean(filled[2:-2]))


def sweep_branch(a, name, branch, points, x, d, weight, law):
    """One branch of the sweep against the structure it was run on (x, d: the branch's fixed bed):
    its fixed-bed holds (U <= 0.55 m/s) and their U_mf crossed with the weight, vs the structure's
    network (TOL_UMF_STRUCTURE) and vs the law at the bulk alpha_s (5 %)."""
    fixed = [(u, p) for u, p in points if u <= 0.55]
    curves, (umf_net, umf_low, umf_high), cells = offset.structure_umf(x, d, a.width, 0.2, 0.01, CELL,
                                                                        [u for u, _ in fixed], law)
    umf = offset.sweep_crossing(fixed, weight)
    bulk = bulk_packing(x[:, 1], d, a.width)
    umf_bulk = law_umf(bulk, law)
    print(f"{name}: {branch} branch, fixed bed U [m/s] -> dp [Pa], the structure's network [its bounds] "
          f"({cells.shape[0]} x {cells.shape[1]} cells):")
    for (u, p), c in zip(fixed, curves):
        print(f"    {u:.2f}  {p:9.2f}  {c[0]:9.2f} ({p / c[0] - 1:+.2%}) [{c[1]:.2f}, {c[2]:.2f}]")
    worst = max(abs(p / c[0] - 1) for (_, p), c in zip(fixed, curves))
    print(f"{name}: {branch} branch U_mf {umf:.4f} m/s; the structure's {umf_net:.4f} ({umf / umf_net - 1:+.2%}; "
          f"bounds {umf_low:.4f} .. {umf_high:.4f}); {law} at the bulk alpha_s {bulk:.4f}: {umf_bulk:.4f} "
          f"({umf / umf_bulk - 1:+.2%})")
    ok = verdict(all(c[1] <= c[0] <= c[2] for c in curves), f"{name}: {branch} branch, the network lies within its bounds")
    ok &= verdict(worst < TOL_UMF_STRUCTURE, f"{name}: {branch} branch fixed-bed holds |dp / dp_structure - 1| = "
                                             f"{worst:.2%}, limit {TOL_UMF_STRUCTURE:.0%}")
    ok &= verdict(abs(umf / umf_net - 1) < TOL_UMF_STRUCTURE,
                  f"{name}: {branch} branch |U_mf / U_mf,structure - 1| = {abs(umf / umf_net - 1):.2%}, "
                  f"limit {TOL_UMF_STRUCTURE:.0%}")
    ok &= verdict(abs(umf / umf_bulk - 1) < 0.05, f"{name}: {branch} branch |U_mf / U_mf,{law}(bulk) - 1| = "
                                                  f"{abs(umf / umf_bulk - 1):.2%}, limit 5 %")
    summary = {"fixed": fixed, "structure": [c[0] for c in curves], "umf": umf, "umfStructure": umf_net,
               "bulkSolidsFraction": bulk, "umfBulk": umf_bulk}
    return ok, summary


def check_umf_sweep(a, law="Beetstra"):
    """Up and down around U_mf (~0.65-0.7 m/s), a.hold per speed: four fixed-bed holds
    (U <= 0.55 m/s) each way, fluidized ones between. Each branch is checked as umfUp checks its one:
    its fixed-bed holds and their U_mf against the network of the structure they ran on (the
    packed bed going up; the bed as it re-settled from fluidization, its last frame, going down),
    and against the law at that structure's bulk alpha_s. U_mf is crossed with the buoyant
    weight, as the law's U_mf is defined; the plateau is checked apart, against the weight."""
    up = [0.15, 0.3, 0.45, 0.55, 0.65, 0.75, 0.9, 1.05]
    speeds = up + up[-2::-1]
    name = "umfSweep" + ("" if law == "Beetstra" else law)
    # Frictionless walls: with wall friction a slugging bed's rising plugs hang on the walls and
    # its pressure drop exceeds the weight by what they carry (Gidaspow, 0.4 s holds: +3-8 % at
    # 0.75-1.05 m/s, +4.2 +- 0.6 % at 0.9 m/s down), which nothing here predicts; without it the
    # walls carry no weight, so a fluidized hold's mean is the weight up to its fluctuations.
    case, means, spreads = sweep_holds(a, name, speeds, law, "--dem", "wallFrictionCoefficient=0")
    x0, d0 = frame_at(case, 0)
    weight = offset.buoyant_weight(d0, a.width, 0.01)
    print(f"{name}: U [m/s] -> dp [Pa] (mean over the second half of each hold, its standard deviation):")
    for u, p, s in zip(speeds, means, spreads):
        print(f"    {u:.2f}  {p:9.2f}  ({p / weight:.3f} of the weight, sd {s / weight:.3f})")
    ok_up, s_up = sweep_branch(a, name, "up", list(zip(speeds[:len(up)], means[:len(up)])), x0, d0, weight, law)
    down = list(zip(speeds[len(up) - 1:], means[len(up) - 1:]))
    ok_down, s_down = sweep_branch(a, name, "down", down, *frame_at(case, -1), weight, law)
    plateau = float(np.mean([p for u, p in down if u >= 0.75]))
    print(f"{name}: bed weight per area {weight:.2f} Pa, plateau {plateau:.2f} Pa ({plateau / weight - 1:+.2%}; "
          f"the down branch's holds at U >= 0.75 m/s)")
    with open(os.path.join(a.work, name + ".json"), "w") as f:
        json.dump({"law": law, "hold": a.hold, "speeds": speeds, "dp": means, "dpStandardDeviation": spreads,
                   "weight": weight, "plateau": plateau, "up": s_up, "down": s_down}, f, indent=1)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(speeds[:len(up)], means[:len(up)], "o-", label="up")
        ax.plot(speeds[len(up) - 1:], means[len(up) - 1:], "s--", label="down")
        for s, style, branch in ((s_up, "r:", "up"), (s_down, "r-", "down")):
            ax.plot([u for u, _ in s["fixed"]], s["structure"], style, lw=0.8,
                    label=f"structure's network, {branch} (U_mf {s['umfStructure']:.3f} m/s)")
        ax.axhline(weight, color="k", lw=0.8, label="bed weight / area")
        ax.set_xlabel("superficial velocity U [m/s]")
        ax.set_ylabel("bed pressure drop [Pa]")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(a.work, name + ".png"), dpi=120)
        print(f"{name}: figure {os.path.join(a.work, name + '.png')}")
    except ImportError:
        pass
    # 3 % on the plateau: the slugs' fluctuations (a standard deviation of 5-9 % of the weight,
    # correlation times of 0.02-0.05 s: a standard error of 2-4 % over a 0.2 s half-hold, hence
    # holds of 0.4 s; docs/coupled-solver.md).
    return ok_up & ok_down & verdict(abs(plateau / weight - 1) < 0.03, f"{name}: |plateau / weight - 1| = "
                                                                       f"{abs(plateau / weight - 1):.2%}, limit 3 %")


def check_umf_up(a, law="Beetstra"):
    """The up branch alone on the small column (CI's U_mf check, 3.5 min): four fixed-bed holds and
    two fluidized ones, with `law`, checked as each branch of the sweep is (sweep_branch). Its
    reference prices the bed's structure in (umf_offset.structure_umf: every CFD cell its own
    alpha_s from the particles, the law's closed form in each, the gas's redistribution between
    the cells solved), so the band is tighter than the 5 % against the bulk alpha_s, which stays
    checked beside it."""
    speeds = [0.15, 0.3, 0.45, 0.55, 0.9, 1.05]
    name = "umfUp" + ("" if law == "Beetstra" else law)
    case, means, _ = sweep_holds(a, name, speeds, law)
    x, d = frame_at(case, 0)
    weight = offset.buoyant_weight(d, a.width, 0.01)
    plateau = float(np.mean([p for u, p in zip(speeds, means) if u >= 0.9]))
    print(f"{name}: {law} drag; U [m/s] -> dp [Pa] (mean over the second half of each hold):")
    for u, p in zip(speeds, means):
        print(f"    {u:.2f}  {p:9.2f}  ({p / weight:.3f} of the weight)")
    # The plateau is reported, not checked: the 1 cm column slugs at 0.9-1.05 m/s, and the slugs'
    # wall friction and acceleration put it 4-7 % above the weight (umfSweep checks it on 2 cm).
    # U_mf is crossed with the weight, not the plateau: the fluidized holds are 0.1 s of a slugging
    # column (std 3-6 % of the weight, correlation time 0.02 s: a standard error of 2-3 %).
    print(f"{name}: bed weight per area {weight:.2f} Pa, plateau {plateau:.2f} Pa ({plateau / weight - 1:+.2%})")
    ok, _ = sweep_branch(a, name, "up", list(zip(speeds, means)), x, d, weight, law)
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("check", choices=["pack", "fixedBed", "fixedBedGidaspow", "fixedBedDiFelice", "fixedBedPolydisperse", "settling", "dragReaction", "terminal", "terminalSteady", "hydrostatic", "budget",
                                          "gasSources", "umfUp", "umfUpGidaspow", "umfUpDiFelice", "umfUpPolydisperse", "umfSweep", "umfSweepGidaspow", "umfSweepDiFelice"])
    ap.add_argument("--solver")
    ap.add_argument("--make-case")
    ap.add_argument("--blockmesh")
    ap.add_argument("--pack-bed")
    ap.add_argument("--work", required=True)
    ap.add_argument("--particles", type=int, default=2320)
    ap.add_argument("--width", type=float, default=0.01)
    ap.add_argument("--hold", type=float, default=0.2)
    ap.add_argument("--analyse-only", action="store_true",
                    help="check the runs already in --work (the same options) instead of running them again")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    checks = {"pack": check_pack, "fixedBed": check_fixed_bed, "settling": check_settling,
              "dragReaction": check_drag_reaction, "fixedBedGidaspow": lambda a: check_fixed_bed_law(a, "Gidaspow"),
              "fixedBedDiFelice": lambda a: check_fixed_bed_law(a, "DiFelice"),
              "fixedBedPolydisperse": check_fixed_bed_polydisperse,
              "terminal": check_terminal, "terminalSteady": check_terminal_steady, "hydrostatic": check_hydrostatic, "budget": check_budget, "gasSources": check_gas_sources,
              "umfUp": check_umf_up, "umfUpGidaspow": lambda a: check_umf_up(a, "Gidaspow"),
              "umfUpDiFelice": lambda a: check_umf_up(a, "DiFelice"), "umfUpPolydisperse": check_umf_up_polydisperse, "umfSweep": check_umf_sweep, "umfSweepGidaspow": lambda a: check_umf_sweep(a, "Gidaspow"),
              "umfSweepDiFelice": lambda a: check_umf_sweep(a, "DiFelice")}
    ok = checks[a.check](a)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
