"""pvbatch test of vtkBioimpedanceSolver on ParaView's distribution of the data: the solver gets
one piece of the mesh per rank (XMLUnstructuredGridReader's pieces), gathers the whole mesh and
solves it across the ranks; every piece's output carries its points' and cells' fields.

Usage:
    pvbatch test_mpi_bioimpedance.py PLUGIN.so DIR write            # one rank: the mesh, the reference
    mpirun -np 2 pvbatch test_mpi_bioimpedance.py PLUGIN.so DIR compare
`write` makes DIR/bar.vtu (a bar of muscle, electrodes marked on its end cells) and
DIR/bar_pieces.vtu (the same in four pieces) and solves the first on one rank (DIR/reference.json: Z and the potential at every point); `compare` solves the pieces on every
rank of the job (as read, and redistributed by ParaView with ghost cells), and the one-piece
file, which leaves the other ranks' pieces empty, and checks Z and the fetched fields against the reference within 1e-8, and that
the data were distributed (ParaView's ProcessIdScalars on the output). Prints "measured: N ranks" and
exits non-zero on any mismatch.
"""
import json
import os
import sys

from paraview import servermanager
from paraview import simple


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.stdout.flush()
        sys.exit(1)


plugin, folder, mode = sys.argv[1], sys.argv[2], sys.argv[3]
simple.LoadPlugin(plugin, remote=False, ns=globals())
mesh_path = os.path.join(folder, "bar.vtu")  # one piece
pieces_path = os.path.join(folder, "bar_pieces.vtu")  # four
FREQUENCIES = [1e4, 5e4]


def make_bar():
    """A 0.3 x 0.04 x 0.04 m bar (mm) of 30 x 4 x 4 cubes, 5 tets each (vtkDataSetTriangleFilter),
    material 1 (Muscle); the tets of the first and last cube layers along x are electrodes 0 and 1."""
    from paraview.vtk.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkIntArray, vtkStringArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    import numpy

    image = vtkImageData()
    image.SetDimensions(31, 5, 5)
    image.SetSpacing(10.0, 10.0, 10.0)
    tets = vtkDataSetTriangleFilter()
    tets.SetInputData(image)
    tets.TetrahedraOnlyOn()
    tets.Update()
    grid = tets.GetOutput()
    centres = numpy.array([numpy.mean([grid.GetPoint(grid.GetCell(c).GetPointId(k)) for k in range(4)], axis=0)
                           for c in range(grid.GetNumberOfCells())])
    material = numpy.ones(grid.GetNumberOfCells(), dtype=numpy.int32)
    electrode = numpy.full(grid.GetNumberOfCells(), -1, dtype=numpy.int32)
    electrode[centres[:, 0] < 10.0] = 0
    electrode[centres[:, 0] > 290.0] = 1
    for name, values in (("Material", material), ("ElectrodeId", electrode)):
        array = numpy_support.numpy_to_vtk(values, deep=1, array_type=vtkIntArray().GetDataType())
        array.SetName(name)
        grid.GetCellData().AddArray(array)
    names = vtkStringArray()
    names.SetName("TissueNames")
    for n in ("Background", "Muscle"):
        names.InsertNextValue(n)
    grid.GetFieldData().AddArray(names)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputData(grid)
    writer.SetFileName(mesh_path)
    check(writer.Write() == 1, "could not write " + mesh_path)
    # The same in four pieces (each with its own copy of the points it shares with the others),
    # so that the reader gives each rank its pieces.
    from vtkmodules.vtkFiltersParallel import vtkExtractUnstructuredGridPiece
    pieces = vtkExtractUnstructuredGridPiece()
    pieces.SetInputData(grid)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputConnection(pieces.GetOutputPort())
    writer.SetNumberOfPieces(4)
    writer.SetFileName(pieces_path)
    check(writer.Write() == 1, "could not write " + pieces_path)


def solve(path, redistribute=False):
    """The reader's pieces of `path`, or (redistribute) ParaView's RedistributeDataSet of them
    with a layer of ghost cells."""
    source = simple.XMLUnstructuredGridReader(FileName=[path])
    if redistribute:
        source = simple.RedistributeDataSet(Input=source)
        source.GenerateGlobalCellIds = 1
        source = simple.GhostCellsGenerator(Input=source)
    solver = BioimpedanceSolver(Input=source)  # noqa: F821 (defined by LoadPlugin)
    solver.Frequencies = FREQUENCIES
    solver.FieldFrequencyIndex = 1
    ids = simple.ProcessIdScalars(Input=solver)
    ids.UpdatePipeline()
    table = servermanager.Fetch(solver, idx=1)
    # Every rank's piece, as ParaView's parallel writer saves them (Fetch brings rank 0's only).
    saved = os.path.join(folder, "solved_%s.pvtu" % ("redistributed" if redistribute else "pieces"))
    simple.SaveData(saved, proxy=ids)
    from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader
    read = vtkXMLPUnstructuredGridReader()
    read.SetFileName(saved)
    read.Update()
    z = [[table.GetColumnByName("R").GetValue(k), table.GetColumnByName("X").GetValue(k)]
         for k in range(table.GetNumberOfRows())]
    grid = read.GetOutput()
    potential = grid.GetPointData().GetArray("Potential")
    check(potential is not None, "the solver's output has no Potential")
    fields = {}
    for p in range(grid.GetNumberOfPoints()):
        fields["%.6f %.6f %.6f" % grid.GetPoint(p)] = list(potential.GetTuple2(p))
    ranks = grid.GetPointData().GetArray("ProcessId") or grid.GetCellData().GetArray("ProcessId")
    check(ranks is not None, "ParaView's ProcessIds gave no ProcessId array")
    used = sorted(set(int(ranks.GetValue(i)) for i in range(ranks.GetNumberOfTuples())))
    return z, fields, used, grid.GetNumberOfCells()


if mode == "write":
    make_bar()
    z, fields, used, cells = solve(mesh_path)
    with open(os.path.join(folder, "reference.json"), "w") as f:
        json.dump({"Z": z, "Potential": fields, "Cells": cells}, f)
    print("wrote the bar (%d tets) and its one-rank reference: Z(50 kHz) = %.3f %+.3fj ohm" % (cells, z[1][0], z[1][1]))
    sys.exit(0)

with open(os.path.join(folder, "reference.json")) as f:
    reference = json.load(f)
size = servermanager.ActiveConnection.GetNumberOfDataPartitions()
for path, redistribute in ((pieces_path, False), (pieces_path, True), (mesh_path, False)):
    how = ("RedistributeDataSet with ghost cells" if redistribute else
           "the reader's pieces" if path == pieces_path else "one piece (the other ranks' empty)")
    z, fields, used, cells = solve(path, redistribute)
    expected = [0] if path == mesh_path else list(range(size))
    check(used == expected, "%s: the data were not on ranks %s: pieces on %s" % (how, expected, used))
    check(cells >= reference["Cells"], "%s: the fetched pieces hold %d tets, the mesh %d" % (how, cells, reference["Cells"]))
    worst = max(abs(complex(*a) - complex(*b)) / abs(complex(*b)) for a, b in zip(z, reference["Z"]))
    check(len(z) == len(FREQUENCIES) and worst < 1e-8, "%s: Z differs from one rank's: %s against %s"
          % (how, z, reference["Z"]))
    scale = max(abs(complex(*u)) for u in reference["Potential"].values())
    field = 0.0
    for key, u in fields.items():
        check(key in reference["Potential"], "%s: point %s is not the mesh's" % (how, key))
        field = max(field, abs(complex(*u) - complex(*reference["Potential"][key])) / scale)
    check(field < 1e-8, "%s: the potential differs from one rank's by %.3g of its largest" % (how, field))
    print("measured: %d ranks, %s (on ranks %s, %d tets fetched), largest |Z - Z one rank| / |Z| %.3g, "
          "potential %.3g of its largest" % (size, how, used, cells, worst, field))
