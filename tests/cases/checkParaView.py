"""Run by ParaView's pvbatch: opens a case's VTK/<case>.vtu.series with
ParaView's own reader and checks what a user sees there against the particle
files: the times, the point count, the arrays and each array's range.

Usage: pvbatch checkParaView.py CASE
"""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline

sys.path.insert(0, os.path.join(os.environ["MSPH_PROJECT_DIR"], "etc", "postProcessing"))
import msphRun  # noqa: E402


def main(case):
    series_path = next(os.path.join(case, "VTK", f) for f in os.listdir(os.path.join(case, "VTK"))
                       if f.endswith(".vtu.series"))
    listed = json.load(open(series_path))["files"]
    reader = OpenDataFile(series_path)
    if reader is None:
        sys.exit(f"ParaView found no reader for {series_path}")
    times = list(reader.TimestepValues)
    expected = [f["time"] for f in listed]
    if len(times) != len(expected) or any(abs(a - b) > 1e-9 for a, b in zip(times, expected)):
        sys.exit(f"ParaView's times {times} are not the series' {expected}")
    dirs = {float(d): d for d in os.listdir(case) if os.path.isdir(os.path.join(case, d, "particles"))}
    for t in times:
        UpdatePipeline(time=t, proxy=reader)
        data = servermanager.Fetch(reader)
        name = dirs[min(dirs, key=lambda d: abs(d - t))]
        pdir = os.path.join(case, name, "particles")
        n = len(msphRun.read_field(os.path.join(pdir, "rho")))
        if data.GetNumberOfPoints() != n:
            sys.exit(f"t = {t}: ParaView shows {data.GetNumberOfPoints()} points, {name}/particles holds {n}")
        point_data = data.GetPointData()
        arrays = sorted(point_data.GetArrayName(i) for i in range(point_data.GetNumberOfArrays()))
        fields = sorted(f for f in os.listdir(pdir) if f != "positions")
        if arrays != fields:
            sys.exit(f"t = {t}: ParaView's arrays {arrays}, the particle files {fields}")
        for f in fields:
            values = msphRun.read_field(os.path.join(pdir, f)).reshape(n, -1)
            array = point_data.GetArray(f)
            for c in range(values.shape[1]):
                lo, hi = array.GetRange(c)
                if abs(lo - values[:, c].min()) > 1e-9 * max(1, abs(lo)) or \
                        abs(hi - values[:, c].max()) > 1e-9 * max(1, abs(hi)):
                    sys.exit(f"t = {t}: {f}[{c}] ranges over [{lo}, {hi}] in ParaView, "
                             f"[{values[:, c].min()}, {values[:, c].max()}] in {name}/particles/{f}")
    print(f"ParaView {servermanager.vtkSMProxyManager.GetVersionMajor()}."
          f"{servermanager.vtkSMProxyManager.GetVersionMinor()} reads {os.path.basename(series_path)}: "
          f"{len(times)} times, {data.GetNumberOfPoints()} points, arrays {arrays}, ranges match")


main(sys.argv[1])
