"""Test inputs shared by the hemodynamics tests: a straight vessel as a one-edge graph."""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def straight_vessel(length_mm, radius_mm, points=11):
    """One polyline along x with `points` points and cell data MeanRadius [mm]."""
    data, p, lines = vtkPolyData(), vtkPoints(), vtkCellArray()
    lines.InsertNextCell(points)
    for i in range(points):
        lines.InsertCellPoint(p.InsertNextPoint(length_mm * i / (points - 1), 0, 0))
    r = vtkDoubleArray()
    r.SetName("MeanRadius")
    r.InsertNextValue(radius_mm)
    data.SetPoints(p)
    data.SetLines(lines)
    data.GetCellData().AddArray(r)
    return data
