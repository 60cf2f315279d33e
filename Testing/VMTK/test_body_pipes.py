"""pamtk's body scripts inside VMTK's own pipes: the body chain from pamtkreferencebody to
pamtkbioimpedance (image, mesh and table files through pamtk's readers and writers), the
personalization chain, the tissue names and the mesh quality; each against the same filters
called from Python."""
import csv
import os

import numpy
import pytest

import pamtk
from pamtk import io, meshing, personalization
from pamtk.pipeline import update

from vmtkpipes import assert_same, arrays, run_command, run_vmtk

SPACING = 8.0  # mm: a CI-sized body (the chain is the demo's, at 4 mm)
ELECTRODES = ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront")


def reference_body():
    source = pamtk.vtkReferenceBodySource()
    source.SetSpacing(SPACING)
    update(source)
    return source


def test_body_chain_to_the_impedance(tmp_path):
    landmarks = meshing.landmarks(reference_body().GetOutputDataObject(1))
    electrodes = [tuple(landmarks[name]) + (2.5 * SPACING,) for name in ELECTRODES]
    values = " ".join("%r" % v for e in electrodes for v in e)
    run_vmtk("pamtkreferencebody -spacing %r -ofile body.vti -landmarksfile landmarks.vtp "
             "--pipe pamtklabelimagemesher -cellsize %r -ofile mesh.vtu "
             "--pipe pamtksurfacelayer -thickness 1.5 -electrodes %s -ofile layered.vtu "
             "--pipe pamtkbioimpedance -frequencies 5000 50000 -measuringpairs 2 3 -impedancefile z.csv "
             "-ofile solved.vtu" % (SPACING, 4 * SPACING, values), tmp_path)
    # The same filters from Python.
    source = reference_body()
    mesher = pamtk.vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(source.GetOutputPort())
    mesher.SetDefaultCellSize(4 * SPACING)
    skin = pamtk.vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    for e in electrodes:
        skin.AddElectrode(*e)
    solver = pamtk.vtkBioimpedanceSolver()
    solver.SetInputConnection(skin.GetOutputPort())
    solver.RemoveAllFrequencies()
    solver.AddFrequency(5000.0)
    solver.AddFrequency(50000.0)
    solver.AddMeasuringPair(2, 3)
    update(solver)
    assert_same(io.read(str(tmp_path / "body.vti")), source.GetOutput(), where=("point",))
    assert_same(io.read(str(tmp_path / "landmarks.vtp")), source.GetOutputDataObject(1), where=())
    assert_same(io.read_mesh(str(tmp_path / "mesh.vtu")), mesher.GetOutput())
    assert_same(io.read_mesh(str(tmp_path / "layered.vtu")), skin.GetOutput())
    assert_same(io.read_mesh(str(tmp_path / "solved.vtu")), solver.GetOutput())
    with open(str(tmp_path / "z.csv")) as f:
        rows = list(csv.DictReader(f))
    table = solver.GetOutputDataObject(1)
    assert len(rows) == table.GetNumberOfRows() == 2
    for k, row in enumerate(rows):
        for column in ("Frequency", "R", "X"):
            assert float(row[column]) == pytest.approx(table.GetColumnByName(column).GetValue(k), rel=1e-12)
    assert 100.0 < float(rows[1]["R"]) < 2000.0  # ohm: a hand-to-foot tetrapolar R


def test_personalization_chain(tmp_path):
    source = reference_body()
    borders = [pamtk.vtkAnthropometricScaling.GetDefaultPartBorder(k)
               for k in range(pamtk.vtkAnthropometricScaling.GetNumberOfDefaultParts() + 1)]
    bounds = source.GetOutput().GetBounds()
    height = bounds[5] - bounds[4]
    parts = [((borders[k + 1] - borders[k]) * height * (1.1 if k in (1, 2) else 1.0), w, w)
             for k, w in enumerate((1.0, 1.0, 1.05, 1.1, 1.1, 1.0, 1.0))]
    scaling = pamtk.vtkAnthropometricScaling()
    scaling.SetInputConnection(source.GetOutputPort())
    for p in parts:
        scaling.AddPatientPart(*p)
    update(scaling)
    planes = personalization.example_patient_planes(scaling.GetOutput())
    personalization.write_control_points_csv(planes, str(tmp_path / "planes.csv"))
    run_vmtk("pamtkreferencebody -spacing %r --pipe pamtkanthropometricscaling -patientparts %s -ofile scaled.vti "
             "--pipe pamtkpiecewiseaffinewarp -controlpointsfile planes.csv -displacement 1 -ofile warped.vti "
             "-displacementfieldfile displacement.vti"
             % (SPACING, " ".join("%r" % v for p in parts for v in p)), tmp_path)
    warp = pamtk.vtkPiecewiseAffineImageWarp()
    warp.SetInputConnection(scaling.GetOutputPort())
    warp.SetInputData(1, personalization.control_points(personalization.read_control_points(str(tmp_path / "planes.csv"))))
    warp.ProduceDisplacementFieldOn()
    update(warp)
    assert_same(io.read(str(tmp_path / "scaled.vti")), scaling.GetOutput(), where=("point",))
    assert_same(io.read(str(tmp_path / "warped.vti")), warp.GetOutput(), where=("point",))
    assert_same(io.read(str(tmp_path / "displacement.vti")), warp.GetOutputDataObject(1), where=("point",))


def test_tissue_names_and_mesh_quality(tmp_path):
    with open(str(tmp_path / "tissues.csv"), "w") as f:
        f.write("Label,Tissue\n" + "".join("%d,Tissue %d\n" % (k, k) for k in range(19)))
    run_command("pamtkreferencebody", "-spacing 12 --pipe pamtkassigntissuenames -tissuetablefile tissues.csv "
                "-ofile named.vti --pipe pamtklabelimagemesher -cellsize 48 --pipe pamtktetrahedralmeshquality "
                "-summaryfile summary.csv -ofile quality.vtu", tmp_path)
    named = io.read(str(tmp_path / "named.vti"))
    names = named.GetFieldData().GetAbstractArray("TissueNames")
    assert [names.GetValue(k) for k in (0, 2, 18)] == ["Tissue 0", "Tissue 2", "Tissue 18"]
    source = pamtk.vtkReferenceBodySource()
    source.SetSpacing(12.0)
    mesher = pamtk.vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(source.GetOutputPort())
    mesher.SetDefaultCellSize(48.0)
    quality = pamtk.vtkTetrahedralMeshQuality()
    quality.SetInputConnection(mesher.GetOutputPort())
    update(quality)
    assert_same(io.read_mesh(str(tmp_path / "quality.vtu")), quality.GetOutput())
    with open(str(tmp_path / "summary.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == quality.GetOutputDataObject(1).GetNumberOfRows() > 0


def test_body_script_errors(tmp_path):
    # A solve without electrodes in the mesh: the solver's own message, a non-zero exit.
    status, log = run_command("pamtkreferencebody", "-spacing 12 --pipe pamtklabelimagemesher -cellsize 48 "
                              "--pipe pamtkbioimpedance", tmp_path, expect=1)
    assert "Error: pamtkbioimpedance failed: vtkBioimpedanceSolver:" in log and "electrode" in log
    status, log = run_command("pamtksurfacelayer", "-ifile nosuchmesh.vtu", tmp_path, expect=1)
    assert "no such file: nosuchmesh.vtu" in log
    status, log = run_command("pamtkreferencebody", "-spacing 12 --pipe pamtklabelimagemesher -cellsize 48 "
                              "--pipe pamtksurfacelayer -electrodes 1 2 3", tmp_path, expect=1)
    assert "option -electrodes: 3 values given, a multiple of 4 expected" in log
    status, log = run_command("pamtkreferencebody", "-spacing 0.1", tmp_path, expect=1)
    assert "should be >= 0.5 and <= 20.0" in log


def test_bioimpedance_pipe_on_two_ranks(tmp_path):
    """`mpirun -np 2 pamtkbioimpedance ...`: every rank runs the pipe, the ranks solve together,
    rank 0 writes; Z equal to the serial pipe's within 1e-8."""
    source = reference_body()
    landmarks = meshing.landmarks(source.GetOutputDataObject(1))
    mesher = pamtk.vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(source.GetOutputPort())
    mesher.SetDefaultCellSize(4 * SPACING)
    skin = pamtk.vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    for name in ELECTRODES:
        skin.AddElectrode(*(tuple(landmarks[name]) + (2.5 * SPACING,)))
    io.write(update(skin), str(tmp_path / "layered.vtu"))
    options = "-ifile layered.vtu -frequencies 5000 50000 -measuringpairs 2 3 -tolerance 1e-12 -impedancefile %s"
    run_command("pamtkbioimpedance", options % "serial.csv", tmp_path)
    status, log = run_command("pamtkbioimpedance", options % "ranks.csv", tmp_path, mpi=2)
    assert "Z(50000 Hz, 2-3)" in log
    tables = []
    for name in ("serial.csv", "ranks.csv"):
        with open(str(tmp_path / name)) as f:
            tables.append([(float(r["R"]), float(r["X"])) for r in csv.DictReader(f)])
    assert len(tables[0]) == len(tables[1]) == 2
    for (r1, x1), (r2, x2) in zip(*tables):
        assert abs(complex(r2, x2) - complex(r1, x1)) <= 1e-8 * abs(complex(r1, x1)), (r1, x1, r2, x2)
