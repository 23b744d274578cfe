"""The comparison in parts (ligfoam-compare --sums-only, docs/compare.md "Batches, intervals and
parts"): each source's frames are summed a time window at a time, as its run gets there, into
<reproduction>/compare-sums/<source>-<start>-<end>.json. The comparison is made from all of them
(ligfoam-compare --sums), and equals the one of the whole window bit for bit. The parts are small
and exported, so a machine change loses at most the part that is running.

A part covers [start, end): it ends EDGE_GAP before its end, whose frame is the next part's. Parts
meet at batch edges; a part that ends inside a batch (a run shorter than a batch, or stopped
inside one) is summed again, longer, when its run goes on. Windows are half-open the same way, so a window of 10 s at 50 Hz holds 500 frames, 10 full
batches of 1 s.
"""
import os
import shutil

from .comparison import compare_sums
from .console import say
from .walls import by_label

EDGE_GAP = 1e-3  # s: below a frame interval (1 kHz), above written times' round-off
BATCH = 1.0      # s: ligfoam-compare's --batch-length (its default); part edges are multiples of it
SOURCE_FLAG = {"DEM": "--dem", "TFM new BC": "--tfm-new", "TFM JJ": "--tfm-jj"}   # the others: --tfm LABEL=FILE


def source_args(label, snapshots):
    """ligfoam-compare's arguments of the source `label` read from `snapshots`."""
    return [SOURCE_FLAG[label], snapshots] if label in SOURCE_FLAG else ["--tfm", f"{label}={snapshots}"]


def file_stem(label):
    """A source's part files: dem-*, or its wall condition's stage (tfm-JJ-*)."""
    return "dem" if label == "DEM" else by_label(label).stage


def on_batch_edge(t):
    return abs(t / BATCH - round(t / BATCH)) < 1e-6


def part_edges(start, end, length):
    """start, the multiples of `length` (a multiple of BATCH) between start and end, and end: the
    middle edges are batch edges, so that parts of one run hold no batch in common."""
    edges, k = [start], int(start / length + 1e-9) + 1
    while k * length < end - 1e-9:
        edges.append(k * length)
        k += 1
    return edges + [end]


def windows(start, end, field_from, bubble_from):
    """The field and bubble windows of the part [start, end) as ligfoam-compare flags; a part
    before the bubble window has an empty one (the run's own window starts later)."""
    def window(lo):
        lo = max(lo, start)
        return (lo, end - EDGE_GAP) if lo < end else (-1.0, -1.0)   # empty: no frame is at t < 0
    f, b = window(field_from), window(bubble_from)
    return ["--field-window", repr(f[0]), repr(f[1]), "--bubble-window", repr(b[0]), repr(b[1])]


def sum_part(top, label, snapshots, start, end, field_from, bubble_from, flags, key):
    """Sums of `label`'s frames of [start, end) from `snapshots` into compare-sums/; its record,
    with `key` (what the part was made from: the run, the windows' starts, the flags)."""
    folder = os.path.join(top, "compare-sums")
    os.makedirs(folder, exist_ok=True)
    name = f"{file_stem(label)}-{start:g}-{end:g}.json"
    partial = os.path.join(folder, name + ".partial")
    shutil.rmtree(partial, ignore_errors=True)
    compare_sums([*source_args(label, snapshots), *windows(start, end, field_from, bubble_from), *flags], partial)
    os.replace(os.path.join(partial, "sums.json"), os.path.join(folder, name))
    shutil.rmtree(partial, ignore_errors=True)
    say(f"compare: {label} summed over t = {start:g} .. {end:g} s (compare-sums/{name})")
    return {"from": start, "to": end, "file": os.path.join("compare-sums", name), "key": key}


def bring_up_to(top, parts, label, snapshots, start, end, field_from, bubble_from, flags, made_from, length=None):
    """Parts of `label` from the last one's end (or `start`) to `end`, `length` each (one part when
    None). Parts of another run, windows or flags (`made_from`) are dropped: their sums would not
    merge with these. Returns the parts, old and new, in time order."""
    key = {"madeFrom": made_from, "windowsFrom": [field_from, bubble_from], "options": list(flags)}
    kept = [p for p in parts if p["key"] == key]
    for p in parts:
        if p not in kept:
            say(f"compare: {label}'s sums of t = {p['from']:g} .. {p['to']:g} s were made from another run, window "
                "or options: summed again")
    lo = max((p["to"] for p in kept), default=start)
    if lo >= end - 1e-9:
        return kept
    if kept and not on_batch_edge(lo):
        # the last part ends inside a batch, which the next would share: it is summed again with it
        lo = kept.pop()["from"]
    edges = part_edges(lo, end, length) if length else [lo, end]
    for a, b in zip(edges, edges[1:]):
        kept.append(sum_part(top, label, snapshots, a, b, field_from, bubble_from, flags, key))
    return kept
