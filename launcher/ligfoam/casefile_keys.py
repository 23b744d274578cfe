"""Every key of a case file: its table, unit, range, meaning and (for the calibration's and the
comparison's options) the tool flag it is passed as (launcher/ligfoam/casefile.py reads files
with them; docs/case-files.md lists them)."""
import collections

from .program_lists import contact_model_names, drag_law_names

# (table, key): (unit, low, high, low included, meaning[, int]): every key a stage reads from the
# case file. All are required (directly or through `base`) except those in OPTIONAL, whose
# meaning says what holds without them; case1.toml writes out the paper's bed.
KEYS = {
    ("bed", "width"): ("m", 0.0, 5.0, False, "bed width W (x)"),
    ("bed", "height"): ("m", 0.0, 10.0, False, "bed (box) height H (y, gravity along -y)"),
    ("bed", "thickness"): ("m", 0.0, 1.0, False, "bed thickness Z (z), between the front and rear walls"),
    ("particles", "diameter"): ("m", 0.0, 0.1, False, "sphere diameter d_p (or diameters)"),
    ("particles", "diameters"): ("m", 0.0, 0.1, False, "the diameters of a discrete size distribution, "
                                 "2 to 8 classes (instead of diameter; with mass_fractions)"),
    ("particles", "mass_fractions"): ("-", 0.0, 1.0, True, "each class's share of the solids mass, "
                                      "summing to 1 (with diameters)"),
    ("particles", "density"): ("kg/m^3", 0.0, 25000.0, False, "solids density rho_s"),
    ("particles", "count"): ("-", 1, 10**8, True, "number of spheres", int),
    ("particles", "static_bed_height"): ("m", 0.0, 10.0, False, "static bed height (instead of count)"),
    ("particles", "static_solids_fraction"): ("-", 0.3, 0.74, True, "alpha_s of the static bed of "
                                              "static_bed_height (the count follows from both)"),
    ("contact", "model"): ("word", 0, 0, False, "contact law (without it hooke/stiffness, the paper's)"),
    ("contact", "youngs_modulus"): ("Pa", 0.0, 1e12, False, "Young's modulus, particles and walls (hertz)"),
    ("contact", "poisson_ratio"): ("-", 0.0, 0.4999, True, "Poisson's ratio, particles and walls (hertz)"),
    ("contact", "max_impact_velocity"): ("m/s", 0.0, 100.0, False, "fastest impact the DEM step resolves (hertz)"),
    ("contact", "normal_stiffness"): ("N/m", 0.0, 1e9, False, "linear spring k_n, every contact"),
    ("contact", "tangential_stiffness"): ("N/m", 0.0, 1e9, False, "linear spring k_t, every contact"),
    ("contact", "restitution"): ("-", 0.0, 1.0, False, "coefficient of restitution, particle-particle"),
    ("contact", "friction_angle"): ("deg", 0.0, 90.0, False, "friction angle, particle-particle; "
                                    "the coefficient is tan(angle)"),
    ("contact", "wall_restitution"): ("-", 0.0, 1.0, False, "restitution, particle-wall (default: restitution)"),
    ("contact", "wall_friction_angle"): ("deg", 0.0, 90.0, True, "friction angle, particle-wall "
                                         "(default: friction_angle)"),
    ("gas", "density"): ("kg/m^3", 0.0, 2000.0, False, "gas density rho_g"),
    ("gas", "viscosity"): ("Pa s", 0.0, 1.0, False, "gas dynamic viscosity mu_g"),
    ("fluidization", "U_over_Umf"): ("-", 0.0, 20.0, False, "superficial velocity as a multiple of U_mf"),
    ("fluidization", "superficial_velocity"): ("m/s", 0.0, 20.0, False, "superficial gas velocity at the inlet"),
    ("fluidization", "U_mf"): ("m/s", 0.0, 20.0, False, "minimum fluidization velocity; \"computed\": "
                               "from the case's drag law at the packed bed's alpha_s"),
    ("drag", "law"): ("word", 0, 0, False, "the coupled run's drag law (the TFM reruns: OpenFOAM's of that name, Beetstra at d_32 for "
                                     "BeetstraPolydisperse; none for DiFelice)"),
    ("mesh", "cell_size"): ("m", 0.0, 1.0, False, "cubic CFD and TFM cell; W, H and Z whole multiples of it"),
    ("cfd", "time_step"): ("s", 0.0, 0.1, False, "CFD step of the coupled run, a whole number of DEM steps"),
    ("dem", "time_step"): ("s", 0.0, 1e-3, False, "DEM time step"),
    ("dem", "steps_per_damping_ratio"): ("-", 0.0, 1e4, True, "DEM steps per contact per unit damping ratio "
                                         "the step must give (default 450)"),
    ("snapshots", "rate"): ("Hz", 0.0, 10000.0, False, "particle snapshots (coupled) and field frames (TFM)"),
    ("tfm", "specularity"): ("-", 0.0, 1.0, True, "Johnson & Jackson specularity (side walls; front and "
                             "rear walls of the JJ rerun)"),
    ("tfm", "alpha_max"): ("-", 0.3, 0.74, False, "kinetic theory's packing limit alphaMax"),
    ("tfm", "alpha_min_friction"): ("-", 0.0, 0.74, False, "alpha_s where the frictional stress starts"),
    ("tfm", "initial_solids_fraction"): ("-", 0.0, 0.74, False, "alpha_s of the TFM's initial bed (its "
                                         "height holds the DEM's solids volume)"),
    ("tfm", "restitution"): ("-", 0.0, 1.0, True, "the kinetic theory's particle-particle restitution; \"effective\": "
                             "[contact]'s e with its friction folded in, e - 1.5 mu exp(-3 mu) (Chialvo & Sundaresan "
                             "2013); default [contact] restitution; the walls keep [contact]'s"),
    ("tfm", "frame_rate"): ("Hz", 0.0, 10000.0, False, "the TFM reruns' field frames (default: [snapshots] rate); "
                            "bubble tracking wants >= 100 Hz"),
    ("tfm", "theta_slip_production"): ("word", 0, 0, False, "v1912's production of Theta by the mean slip (Koch's "
                                       "J2): 'on' as v1912, 'off' as MFIX's model (docs/tfm.md)"),
}
OPTIONAL = {("particles", "diameter"), ("particles", "diameters"), ("particles", "mass_fractions"),
            ("particles", "count"), ("particles", "static_bed_height"), ("particles", "static_solids_fraction"),
            ("contact", "wall_restitution"), ("contact", "wall_friction_angle"),
            ("fluidization", "U_over_Umf"), ("fluidization", "superficial_velocity"), ("drag", "law"),
            ("contact", "model"), ("contact", "youngs_modulus"), ("contact", "poisson_ratio"),
            ("contact", "max_impact_velocity"), ("dem", "steps_per_damping_ratio"), ("calibration", "batch_frames"),
            ("tfm", "restitution"), ("tfm", "theta_slip_production"), ("tfm", "frame_rate")}
# Keys that take a list of numbers (each in the key's range), and how many
LISTS = {("particles", "diameters"): (2, 8), ("particles", "mass_fractions"): (2, 8)}
# Keys that take a word: U_mf also "computed" (minimum_fluidization.py); [drag] law and [contact]
# model only words, the lists of the programs that own them (program_lists.py, through words()).
WORDS = {("fluidization", "U_mf"): ("computed",),
         ("calibration", "estimator"): ("noise-corrected", "paper"),
         ("tfm", "theta_slip_production"): ("on", "off"), ("tfm", "restitution"): ("effective",)}
QUERIED_WORDS = {("drag", "law"): drag_law_names, ("contact", "model"): contact_model_names}


def words(table, key):
    """The words [table] key takes (none for a key that takes only numbers)."""
    queried = QUERIED_WORDS.get((table, key))
    return queried() if queried else WORDS.get((table, key), ())


# What the Hertz law needs in [contact], and what only the linear law does
HERTZ_KEYS = ("youngs_modulus", "poisson_ratio", "max_impact_velocity")
LINEAR_KEYS = (("contact", "normal_stiffness"), ("contact", "tangential_stiffness"))
# Of each pair, a file gives one; the one it gives replaces the other of its base.
EITHER = [(("fluidization", "U_over_Umf"), ("fluidization", "superficial_velocity")),
          (("particles", "count"), ("particles", "static_bed_height")),
          (("particles", "diameter"), ("particles", "diameters"))]
# Options of the calibration (ligfoam-calibrate) and the comparison (ligfoam-compare): optional,
# each passed as its flag; a key left out keeps the tool's default (docs/calibration.md).
TOOL_KEYS = {
    ("calibration", "cell_size"): ("m", 0.0, 0.1, False, "x-y cell; n = round(W / cell_size) (default: [mesh])",
                                   "--cell-size"),
    ("calibration", "slabs"): ("-", 2, 100, True, "virtual slabs across the thickness", "--slabs", int),
    ("calibration", "distributor_exclusion"): ("m", 0.0, 1.0, True, "cells below this height left out",
                                               "--distributor-exclusion"),
    ("calibration", "surface_exclusion"): ("m", 0.0, 1.0, True, "cells this far below the surface left out",
                                           "--surface-exclusion"),
    ("calibration", "surface_alpha"): ("-", 0.0, 1.0, False, "alpha_s that defines the bed surface", "--surface-alpha"),
    ("calibration", "min_particles"): ("-", 1, 10**6, True, "particle centres needed in each wall slab",
                                       "--min-particles", int),
    ("calibration", "bin_low"): ("-", 0.0, 1.0, True, "lowest alpha_s bin edge", "--bin-low"),
    ("calibration", "bin_high"): ("-", 0.0, 1.0, False, "highest alpha_s bin edge", "--bin-high"),
    ("calibration", "bin_width"): ("-", 0.0, 1.0, False, "alpha_s bin width", "--bin-width"),
    ("calibration", "min_bin_points"): ("-", 3, 10**9, True, "bins with fewer wall faces stay out of the fit",
                                        "--min-bin-points", int),
    ("calibration", "estimator"): ("word", 0, 0, False, "per-bin h_w estimator: the particles' velocity noise taken "
                                   "off, or the paper's (docs/calibration.md)", "--estimator"),
    ("calibration", "block_frames"): ("-", 1, 10**6, True, "bootstrap block [frames]", "--block-frames", int),
    ("calibration", "bootstrap"): ("-", 0, 10**6, True, "bootstrap resamples (0: off)", "--bootstrap", int),
    ("calibration", "batch_frames"): ("-", 0, 10**6, True, "batch-means batch [frames] (0: off)", "--batch-frames",
                                      int),
    ("calibration", "confidence"): ("-", 0.0, 1.0, False, "confidence level of the bootstrap and batch means",
                                    "--confidence"),
    ("calibration", "specularity"): ("-", 0.0, 1.0, True, "Johnson & Jackson specularity of the comparison curve",
                                     "--specularity"),
    ("compare", "profile_height"): ("m", 0.0, 10.0, False, "height of the velocity profile and convection cells",
                                    "--profile-height"),
    ("compare", "bubble_threshold"): ("-", 0.0, 1.0, False, "alpha_s below which a cell is bubble",
                                      "--bubble-threshold"),
    ("compare", "min_bubble_cells"): ("-", 1, 10**6, True, "smallest bubble counted [cells]", "--min-bubble-cells",
                                      int),
    ("compare", "batch_length"): ("s", 0.0, 1000.0, False, "time batches of the comparison's intervals, longer "
                                  "than the bed's correlation time", "--batch-length"),
    ("compare", "confidence"): ("-", 0.0, 0.999, False, "confidence level of the comparison's intervals",
                                "--confidence"),
}
# Each entry by name: its unit, range (low excluded unless low_included), meaning, the tool's flag
# (TOOL_KEYS only) and whether it takes an integer.
Key = collections.namedtuple("Key", "unit low high low_included meaning flag kind")
TOOL_KEYS = {k: Key(*v[:6], v[6] if len(v) > 6 else float) for k, v in TOOL_KEYS.items()}
KEYS = {**{k: Key(*v[:5], None, v[5] if len(v) > 5 else float) for k, v in KEYS.items()}, **TOOL_KEYS}
INTEGER = {k for k, v in KEYS.items() if v.kind is int}
TABLES = sorted({t for t, _ in KEYS})


def holds(key, x):
    """Whether the range of `key` (a Key) holds the number x."""
    return (key.low <= x if key.low_included else key.low < x) and x <= key.high


def interval(key):
    """The range of `key` as the messages write it: (low, high] or [low, high]."""
    return f"{'[' if key.low_included else '('}{key.low:g}, {key.high:g}]"
