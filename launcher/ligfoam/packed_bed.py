"""The packed bed every run of a bed starts from: packing it (ligfoam-pack-bed), where it is kept,
and whether one on disk is the bed a case needs (packedBed.json)."""
import json
import os
import shutil
import subprocess

from . import casefile
from .cases import BED_KEYS, case_label, case_or_fail, dem_values
from .console import fail, mpi_env, say
from .paths import FULL_BED_WIDTH, PACK_BED, RUN


def pack_bed(out, np_, bed, packed_for, extra=(), packing_seed=None):
    """Pack `bed` (a case, narrowed to its width) into <out>.partial and rename it to <out> once
    complete: a failed or interrupted packing never leaves something that looks like a packed bed
    (its .partial folder, with the logs, is replaced by the next attempt). packedBed.json records
    `packed_for`, the case file it was packed for. `packing_seed` (a prime > 10000) fills the box
    with another random draw: another packing of the same bed."""
    partial = out + ".partial"
    if os.path.exists(partial):
        say(f"removing {partial}, left by an earlier packing that did not finish")
        shutil.rmtree(partial)
    cmd = ["mpirun", "-np", str(np_), PACK_BED, "-o", partial, "--particles", str(bed["particleCount"]),
           "--contact-model", bed["contactModel"], *dem_values(bed, *BED_KEYS),
           *(["--dem", f"packingSeed={packing_seed}"] if packing_seed else []), *extra]
    W, H, Z = bed["box"]
    say(f"packing {bed['particleCount']} spheres of {bed['particleDiameter'] * 1e3:g} mm into a {W:g} x {H:g} x {Z:g} m "
        f"bed ({np_} ranks)")
    rc = subprocess.call(cmd, env=mpi_env())
    if rc != 0:
        fail(f"packing the bed failed (exit {rc}); logs in {partial}")
    report = os.path.join(partial, "packedBed.json")
    with open(report) as f:
        packed = json.load(f)
    packed["packedFor"] = packed_for
    with open(report, "w") as f:
        json.dump(packed, f, indent=2)
        f.write("\n")
    os.rename(partial, out)
    return os.path.join(out, "packedBed.restart")


def packed_bed_record(bed):
    """What packedBed.json records of a bed (ligfoam-pack-bed's keys)."""
    record = {"particles": bed["particleCount"], "particleDiameter_m": bed["particleDiameter"],
              "particleDensity_kg_per_m3": bed["particleDensity"], "box_m": list(bed["box"]),
              "contactModel": bed["contactModel"]}
    if bed.get("sizeClasses"):
        record["sizeClasses"] = [list(c) for c in bed["sizeClasses"]]
    if bed["contactModel"] == "hertz":
        record.update(youngsModulus_Pa=bed["youngsModulus"], poissonRatio=bed["poissonRatio"])
    else:
        record.update(normalStiffness_N_per_m=bed["normalStiffness"], tangentialStiffness_N_per_m=bed["tangentialStiffness"])
    return record


def same_values(have, want):
    if isinstance(want, str) or isinstance(have, str):
        return have == want
    if have is None or want is None:
        return have is want
    have, want = (x if isinstance(x, list) else [x] for x in (have, want))
    return len(have) == len(want) and all(same_values(a, b) if isinstance(b, list) or isinstance(a, list)
                                          else abs(a - b) <= 1e-9 * max(1.0, abs(b)) for a, b in zip(have, want))


def packed_bed_problems(restart, bed):
    """What differs between the packed bed at `restart` (its packedBed.json) and `bed`: the
    particle count, and, where the packing recorded them, the particle diameter and density, the
    box and the stiffnesses. Each names both values."""
    report = os.path.join(os.path.dirname(restart), "packedBed.json")
    if not os.path.isfile(report):
        return [f"{restart}: no packedBed.json beside it (ligfoam pack-bed writes one): what bed is it?"]
    with open(report) as f:
        packed = json.load(f)
    problems = []
    if "sizeClasses" in packed:   # as the record has them: [diameter, mass fraction] per class
        packed["sizeClasses"] = [[c["diameter_m"], c["massFraction"]] for c in packed["sizeClasses"]]
    record = packed_bed_record(bed)
    if "sizeClasses" in packed and "sizeClasses" not in record:
        problems.append(f"{report}: sizeClasses = {packed['sizeClasses']}, but this case's bed is monodisperse "
                        f"({bed['particleDiameter']:g} m)")
    for key, want in record.items():
        if key == "sizeClasses" and key not in packed:
            problems.append(f"{report}: a monodisperse packing (of {packed.get('particleDiameter_m')} m), but this "
                            f"case's bed has the size classes {want}")
            continue
        if key not in packed and key != "particles":
            continue  # packed before the bed's provenance was recorded: the count still is
        if not same_values(packed.get(key), want):
            problems.append(f"{report}: {key} = {packed.get(key)}, but this case's bed needs {want}")
    return problems


def default_restart(case_arg, width=None, packing_seed=None):
    """run/packedBed for the paper's bed (cases/case1.toml; packedBed-w<W> at another width), else
    run/packedBed-<case>[-w<W>]: every case on the paper's bed shares one packing. Another packing
    of the bed (`packing_seed`) adds -seed<N>."""
    case = case_or_fail(case_arg)
    bed = casefile.narrowed(case, width)
    paper = casefile.narrowed(case_or_fail("case1"), bed["box"][0])
    W = bed["box"][0]
    if packed_bed_record(bed) == packed_bed_record(paper):
        name = "packedBed" if W == FULL_BED_WIDTH else f"packedBed-w{W:g}"
    else:   # at the case's own width, no suffix
        name = f"packedBed-{case_label(case_arg)}" + ("" if W == case["box"][0] else f"-w{W:g}")
    return os.path.join(RUN, name + (f"-seed{packing_seed}" if packing_seed else ""), "packedBed.restart")


def missing_packed_bed(restart, case_arg, width, packing_seed=None):
    """The message for a packed bed that is not there (None when it is), with the command that makes it."""
    if os.path.isfile(restart):
        return None
    make = "ligfoam pack-bed" + ("" if case_arg == "case1" else f" {case_arg}") + (f" --width {width:g}" if width else "") \
        + (f" --packing-seed {packing_seed}" if packing_seed else "")
    if os.path.dirname(restart) != os.path.dirname(default_restart(case_arg, width, packing_seed)):
        make += f" --output {os.path.dirname(restart)}"
    return f"no packed bed {restart}: make it with {make}"


def require_packed_bed(bed, case_arg, width, restart=None, user="run", why=None, packing_seed=None):
    """The packed bed (`restart`, by default the case's, of `packing_seed` if given) a `user` of
    `bed` starts from, or a failure that says what is wrong: missing (with the command that makes
    it; `why` says what needs it) or not this bed (every value that differs)."""
    restart = restart or default_restart(case_arg, width, packing_seed)
    missing = missing_packed_bed(restart, case_arg, width, packing_seed)
    if missing:
        fail(missing + (f" ({why})" if why else ""))
    problems = packed_bed_problems(restart, bed)
    if problems:
        fail(f"the packed bed is not this {user}'s:\n" + "\n".join(problems))
    return restart
