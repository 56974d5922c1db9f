#!/usr/bin/python3
"""Reads a case's VTK/<case>.vtu.series back with VTK's XML reader and checks
that every listed time has the point count and the fields of its particle
files, with the same values."""
import json
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

sys.path.insert(0, os.path.join(os.environ["MSPH_PROJECT_DIR"], "etc", "postProcessing"))
import msphRun  # noqa: E402


def read_field(path):
    """A field file as an (n, components) array."""
    values = msphRun.read_field(path)
    return values.reshape(len(values), -1).astype(float)


def main(case):
    series_files = [f for f in os.listdir(os.path.join(case, "VTK")) if f.endswith(".vtu.series")]
    assert len(series_files) == 1, f"expected one .vtu.series, found {series_files}"
    series = json.load(open(os.path.join(case, "VTK", series_files[0])))
    times = sorted(d for d in os.listdir(case) if os.path.isdir(os.path.join(case, d, "particles")))
    assert len(series["files"]) == len(times), f"{len(series['files'])} VTU files for {len(times)} times"
    for entry in series["files"]:
        name = next(t for t in times if abs(float(t) - entry["time"]) < 1e-9)
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(case, "VTK", entry["name"]))
        reader.Update()
        grid = reader.GetOutput()
        pdir = os.path.join(case, name, "particles")
        x = read_field(os.path.join(pdir, "positions"))
        assert grid.GetNumberOfPoints() == len(x), f"{name}: {grid.GetNumberOfPoints()} points, {len(x)} particles"
        pts = vtk_to_numpy(grid.GetPoints().GetData())
        assert np.allclose(pts[:, : x.shape[1]], x, rtol=0, atol=1e-12), f"{name}: positions differ"
        fields = sorted(f for f in os.listdir(pdir) if f != "positions")
        point_data = grid.GetPointData()
        names = sorted(point_data.GetArrayName(i) for i in range(point_data.GetNumberOfArrays()))
        assert names == fields, f"{name}: VTU arrays {names}, particle files {fields}"
        for f in fields:
            ref = read_field(os.path.join(pdir, f))
            got = vtk_to_numpy(point_data.GetArray(f)).reshape(len(x), -1)
            assert np.allclose(got[:, : ref.shape[1]], ref, rtol=1e-15, atol=0), f"{name}: field {f} differs"
    print(f"VTK series: {len(series['files'])} times, {grid.GetNumberOfPoints()} points, fields {names}: match")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
