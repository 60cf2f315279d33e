"""Speed and memory of vtkBioimpedanceSolver on the reference body at the paper's size.

    # 1. the mesh: reference body at SPACING mm, cells CELL mm, facet distance FACET mm, 1.5 mm of
    #    skin, four 10 mm electrodes (right hand, right foot, right wrist, right ankle)
    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/bioimpedance_body.py \\
        mesh body.vtu [SPACING CELL FACET] [parallel] [no-improve] [dompierre]
    # 2. in a fresh process (so the peak memory is the solver's): one frequency, then a sweep
    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/bioimpedance_body.py solve body.vtu \
        [TOLERANCE] [one | sweep] [groups]
    # 3. on two ranks: each frequency distributed over both, or (groups) the sweep shared by
    #    the ranks, each its block of the frequencies (FrequencyGroups)
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 --oversubscribe \\
        env PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/bioimpedance_body.py \\
        solve body.vtu [one | sweep] [groups] [metis]

no-improve: the mesher's sliver removal off (vtkLabelImageTetrahedralMesher Improve); dompierre:
the layer's prisms split by vertex ids (vtkSurfaceLayerExtrusion ChooseSplits off); one: the
50 kHz solve only, no sweep; sweep: the sweep only; groups: the sweep with FrequencyGroups = the
number of ranks (under mpirun; without it each frequency is solved by all the ranks together;
rank 0 prints, then every rank its peak memory); metis: the points split among the ranks by METIS
(default: coordinate bisection).

Prints the mesh size, and per run the wall time, assembly, multigrid and Krylov (GMRES-PRESB / COCG) seconds,
iterations, Z of the tetrapolar pair, and the process's peak resident memory.
"""
import resource
import sys
import time

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

from pamtk import bioimpedance, meshing
from pamtk.pamtkFilters import (vtkLabelImageTetrahedralMesher, vtkReferenceBodySource, vtkSurfaceLayerExtrusion,
                                vtkTetrahedralMeshQuality)


def peak_gb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 ** 2


def make_mesh(path, spacing, cell, facet, parallel, improve=True, choose_splits=True):
    body = vtkReferenceBodySource()
    body.SetSpacing(spacing)
    body.Update()
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(body.GetOutputPort())
    mesher.SetDefaultCellSize(cell)
    mesher.SetFacetDistance(facet)
    mesher.SetParallel(parallel)
    mesher.SetImprove(improve)
    # Perturb and exude at most 30 s each, as when the table's mesh was made: unbounded, CGAL's
    # parallel optimizers once ran over 14 minutes on a body they had done in 10 s.
    mesher.SetOptimizerTimeLimit(30.0)
    skin = vtkSurfaceLayerExtrusion()
    skin.SetChooseSplits(choose_splits)
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    where = meshing.landmarks(body.GetOutputDataObject(1))
    for name in ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront"):
        skin.AddElectrode(*(where[name] + (10.0,)))
    start = time.time()
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputConnection(skin.GetOutputPort())
    writer.SetFileName(path)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToNone()
    if not writer.Write():
        sys.exit("meshing failed")
    grid = skin.GetOutput()
    print("mesh: %d points, %d tets (%g mm voxels, %g mm cells, facet distance %g mm, %s, improvement %s, "
          "layer splits %s) in %.0f s -> %s"
          % (grid.GetNumberOfPoints(), grid.GetNumberOfCells(), spacing, cell, facet,
             "parallel" if parallel else "sequential", "on" if improve else "off",
             "chosen" if choose_splits else "Dompierre", time.time() - start, path))
    quality = vtkTetrahedralMeshQuality()
    quality.SetInputData(grid)
    quality.Update()
    summary = quality.GetOutputDataObject(1)
    tissue = summary.GetColumnByName("Tissue")
    all_rows = range(summary.GetNumberOfRows())
    for name, rows in (("volume", [r for r in all_rows if not tissue.GetValue(r).startswith(("Skin", "Electrode"))]),
                       ("skin", [r for r in all_rows if tissue.GetValue(r).startswith("Skin")]),
                       ("electrode", [r for r in all_rows if tissue.GetValue(r).startswith("Electrode")])):
        col = summary.GetColumnByName
        tets = sum(col("Tets").GetValue(r) for r in rows)
        print("  %s tets %d: dihedral %.2f to %.2f deg, under 5 / 10 / 15 deg %d / %d / %d (%.3f%% under 15), "
              "over 165 deg %d, largest radius ratio %.1f"
              % (name, tets, min(col("MinDihedralAngle").GetValue(r) for r in rows),
                 max(col("MaxDihedralAngle").GetValue(r) for r in rows),
                 sum(col("TetsUnder5Deg").GetValue(r) for r in rows), sum(col("TetsUnder10Deg").GetValue(r) for r in rows),
                 sum(col("TetsUnder15Deg").GetValue(r) for r in rows),
                 100.0 * sum(col("TetsUnder15Deg").GetValue(r) for r in rows) / tets,
                 sum(col("TetsOver165Deg").GetValue(r) for r in rows), max(col("MaxRadiusRatio").GetValue(r) for r in rows)))


RANK, RANKS = bioimpedance.mpi_rank_and_size()
if RANK != 0:
    print = lambda *a, **k: None  # noqa: E731 (one rank reports)


def run(grid, frequencies, label, tolerance, groups=1):
    start = time.time()
    solver = bioimpedance.solve(grid, frequencies=frequencies, measuring_pairs=((2, 3),), tolerance=tolerance,
                                frequency_groups=groups, partition="metis" if "metis" in sys.argv else "bisection")
    wall = time.time() - start
    fd = solver.GetOutput().GetFieldData()
    total = {n: sum(fd.GetArray(n).GetValue(k) for k in range(len(frequencies)))
             for n in ("AssemblySeconds", "PreconditionerSeconds", "SolveSeconds")}
    iterations = [fd.GetArray("SolverIterations").GetValue(k) for k in range(len(frequencies))]
    rows = bioimpedance.impedance_rows(solver)
    z50 = min(rows, key=lambda r: abs(r["frequency"] - 50e3))
    print("%s: %.1f s wall (system setup %.1f s, assembly %.1f s, multigrid %.1f s, Krylov %.1f s), iterations %s, "
          "Z(%g kHz) = %.1f %+.1fj ohm, peak memory %.2f GB"
          % (label, wall, fd.GetArray("SystemSetupSeconds").GetValue(0), total["AssemblySeconds"],
             total["PreconditionerSeconds"], total["SolveSeconds"],
             iterations, z50["frequency"] / 1e3, z50["R"], z50["X"], peak_gb()))
    return wall


if sys.argv[1] == "mesh":
    numbers = [a for a in sys.argv[3:] if a[0].isdigit()]
    args = [float(a) for a in numbers[:3]] or [2.0, 5.0, 1.0]
    make_mesh(sys.argv[2], *args, parallel="parallel" in sys.argv, improve="no-improve" not in sys.argv,
              choose_splits="dompierre" not in sys.argv)
else:
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(sys.argv[2])
    reader.Update()
    grid = reader.GetOutput()
    tolerance = float(sys.argv[3]) if len(sys.argv) > 3 and sys.argv[3][0].isdigit() else 1e-10
    groups = RANKS if "groups" in sys.argv[3:] else 1
    print("solve: %d points, %d tets, 2 cores, tolerance %g, %d rank(s), frequency groups %d"
          % (grid.GetNumberOfPoints(), grid.GetNumberOfCells(), tolerance, RANKS, groups))
    one = None if "sweep" in sys.argv[3:] else run(grid, (50e3,), "one frequency (50 kHz)", tolerance)
    if "one" not in sys.argv[3:]:
        sweep = run(grid, tuple(1e3 * 1e3 ** (k / 9.0) for k in range(10)), "sweep of 10 (1 kHz - 1 MHz)",
                    tolerance, groups)
        if one:
            print("sweep / one frequency: %.2f" % (sweep / one))
if RANKS > 1:
    sys.stdout.flush()
    __builtins__.print("rank %d of %d: peak memory %.2f GB" % (RANK, RANKS, peak_gb()), flush=True)
