"""particles.xdmf in ParaView (run with pvbatch): its "XDMF Reader" (the XDMF 2 one, which the
sidecar is written for) must give, at the first and the last frame, every particle with the
positions and velocities that particles.h5 holds for that frame. The Xdmf3 readers are tried
too and their result printed: ParaView 5.11's give no points for the sidecar's HyperSlab data
items (docs/snapshot-schema.md names the reader to use).

usage: pvbatch --force-offscreen-rendering paraview_readers.py <particles.xdmf>
"""
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline, XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT
from vtk.numpy_interface import dataset_adapter as dsa

path = sys.argv[1]
with h5py.File(path.replace(".xdmf", ".h5"), "r") as f:
    times = f["frames/time"][:]
    offsets, counts = f["frames/offset"][:], f["frames/count"][:]
    position, velocity = f["particles/position"][:], f["particles/velocity"][:]

failures, informational = [], []
for name, make in (("XDMF Reader", XDMFReader), ("Xdmf3 Reader (S)", Xdmf3ReaderS), ("Xdmf3 Reader (T)", Xdmf3ReaderT)):
    problems = failures if name == "XDMF Reader" else informational
    try:
        reader = make(FileNames=[path])
    except AttributeError:   # the legacy reader names it FileName
        reader = make(FileName=path)
    steps = list(reader.TimestepValues) if reader.TimestepValues else []
    if len(steps) != len(times) or not np.allclose(steps, times, rtol=0, atol=1e-12):
        problems.append(f"{name}: {len(steps)} time steps, the file has {len(times)}")
        continue
    for k in (0, len(times) - 1):
        UpdatePipeline(time=times[k], proxy=reader)
        data = dsa.WrapDataObject(servermanager.Fetch(reader))
        if hasattr(data, "GetNumberOfBlocks") and not hasattr(data, "Points"):
            data = dsa.WrapDataObject(data.VTKObject.GetBlock(0))
        points = np.asarray(data.Points)
        rows = slice(int(offsets[k]), int(offsets[k] + counts[k]))
        if points.shape != (counts[k], 3):
            problems.append(f"{name} at t = {times[k]}: {points.size // 3} points, the file has {counts[k]}")
            break
        if not np.array_equal(points, position[rows]):
            problems.append(f"{name} at t = {times[k]}: positions differ from the file's frame")
            continue
        v = np.asarray(data.PointData["velocity"])
        if not np.array_equal(v, velocity[rows]):
            problems.append(f"{name} at t = {times[k]}: velocities differ")
    mine = [p for p in problems if p.startswith(name)]
    print(f"{name}: " + ("; ".join(mine) if mine else f"{len(steps)} frames, the first and the last as particles.h5"))

if failures:
    print("FAIL: " + "; ".join(failures))
    sys.exit(1)
print(f"OK: {path} opens in ParaView's XDMF Reader, {len(times)} frames of up to {counts.max()} particles"
      + (f" (Xdmf3, for information: {len(informational)} problems)" if informational else ""))
