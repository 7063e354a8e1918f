"""Opens an mpslosh output folder's fields.xmf with ParaView and prints what it read, as JSON.

Run with ParaView's Python:  pvpython scripts/paraview_read.py OUTPUT_DIR
Prints {"reader", "times", "last_time", "leaves": [{"points", "cells", "bounds", "pressure_range",
"points_sum", "corners"}, ...]} for the last time step (points_sum: the sum of the points'
coordinates; corners: the points themselves where a leaf has at most 8, the tank outline), the leaves in the order of the grids in the file (fluid, wall, tank:
Xdmf3ReaderS reads a spatial collection as unnamed pieces). Used by
scripts/check_output.py paraview to check the XDMF with a real reader.
"""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import UpdatePipeline, Xdmf3ReaderS
from vtkmodules.util.numpy_support import vtk_to_numpy


def leaves(data, found):
    """The datasets of a composite dataset, depth first, in order."""
    if data is None:
        return found
    if data.IsA("vtkMultiBlockDataSet"):
        for i in range(data.GetNumberOfBlocks()):
            leaves(data.GetBlock(i), found)
    elif data.IsA("vtkMultiPieceDataSet"):
        for i in range(data.GetNumberOfPieces()):
            leaves(data.GetPiece(i), found)
    else:
        pressure = data.GetPointData().GetArray("pressure")
        points = vtk_to_numpy(data.GetPoints().GetData()) if data.GetNumberOfPoints() else None
        found.append({"points": data.GetNumberOfPoints(), "cells": data.GetNumberOfCells(),
                      "bounds": list(data.GetBounds()),
                      "pressure_range": list(pressure.GetRange()) if pressure else None,
                      "points_sum": points.sum(axis=0).tolist() if points is not None else None,
                      "corners": points.tolist() if points is not None and len(points) <= 8 else None})
    return found


def main():
    path = os.path.abspath(os.path.join(sys.argv[1], "fields.xmf"))  # the Xdmf3 readers need a path
    reader = Xdmf3ReaderS(FileName=path)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    UpdatePipeline(time=times[-1], proxy=reader)
    print(json.dumps({"reader": "Xdmf3ReaderS", "times": len(times), "last_time": times[-1],
                      "leaves": leaves(servermanager.Fetch(reader), [])}))


main()
