"""The stages in a row on one bed (`ligfoam pipeline`), and the demo: the pipeline on a reduced bed."""
import os
import time

from . import casefile
from .calibration import calibrate, tool_flags
from .cases import bed_or_fail, with_velocity
from .comparison import compare
from .console import fresh_dir, say
from .coupled import coupled_run
from .packed_bed import default_restart, pack_bed, require_packed_bed
from .paths import RUN
from .tfm import tfm_runs


# The demo: case 1 on a bed 1/5 as wide (same thickness, particles and packing), 0.5 s.
DEMO = {"case": "case1", "width": 0.03, "endTime": 0.5, "calibrateFrom": 0.2, "np": 2}


def pipeline(name, bed, top, end_time, restart, calibrate_from, np_=1, case_arg=None):
    """The stages in a row for `bed` (a case narrowed to its width, its U_mf known); `case_arg` (a
    name or a case file) gives the calibration's and the comparison's options of its case file."""
    os.makedirs(top, exist_ok=True)
    t0 = time.time()
    own = casefile.tool_options(case_arg or name)
    snapshots = coupled_run(name, bed, fresh_dir(os.path.join(top, "coupled")), end_time, restart, np_)
    wall_bc = calibrate(snapshots, fresh_dir(os.path.join(top, "calibration")),
                        tool_flags(bed, "calibration", own["calibration"]), calibrate_from)
    fields = tfm_runs(bed, [(fresh_dir(os.path.join(top, "tfm-newBC")), wall_bc),
                            (fresh_dir(os.path.join(top, "tfm-JJ")), "jj")], end_time)
    window = (calibrate_from, end_time) if calibrate_from and end_time else None
    report = compare(snapshots, fields[0], fields[1], fresh_dir(os.path.join(top, "compare")), window,
                     tool_flags(bed, "compare", own["compare"]))
    say(f"pipeline of {name} done in {time.time() - t0:.0f} s: {report}")
    return report


def demo(out=None):
    """The pipeline on the demo's bed (DEMO) in a new folder `out` (default <run dir>/demo-<date>-<time>),
    packing its bed the first time."""
    top = fresh_dir(out or os.path.join(RUN, time.strftime("demo-%Y%m%d-%H%M%S")))
    t0 = time.time()
    os.makedirs(top)
    bed = bed_or_fail(DEMO["case"], DEMO["width"])
    restart = default_restart(DEMO["case"], DEMO["width"])
    if os.path.isfile(restart):
        require_packed_bed(bed, DEMO["case"], DEMO["width"], restart, user="demo")
        say(f"reusing the demo's packed bed {restart}")
    else:
        pack_bed(os.path.dirname(restart), 2, bed, casefile.resolve(DEMO["case"]))
    report = pipeline(DEMO["case"], with_velocity(bed, restart), top, DEMO["endTime"], restart,
                      DEMO["calibrateFrom"], DEMO["np"])
    say(f"demo done in {time.time() - t0:.0f} s; open {report} (figures beside it)")
