"""The pamtk Python package: pamtk classes in VTK pipelines, known answers, errors, the CLI."""
import json
import os

import pytest
from vtkmodules.vtkFiltersCore import vtkTubeFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import pamtk
from pamtk import cli, graphs

DATA = os.environ.get("PAMTK_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "Data"))


def reader(name):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(DATA, name))
    return r


class ErrorObserver:
    def __init__(self):
        self.messages = []

    def __call__(self, obj, event, *args):
        self.messages.append(obj.GetClassName())


def polyline_length(data, cell):
    ids = data.GetCell(cell).GetPointIds()
    total = 0.0
    for i in range(1, ids.GetNumberOfIds()):
        a, b = data.GetPoint(ids.GetId(i - 1)), data.GetPoint(ids.GetId(i))
        total += sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5
    return total


def test_pamtk_filters_connect_to_vtk_filters():
    # vtkXMLPolyDataReader -> vtkCenterlineGraphBuilder -> vtkCenterlineGraphMesher -> vtkTubeFilter
    # (a vtkAlgorithmOutput does not keep its producer alive: hold the reader)
    source = reader("aorta-centerline.vtp")
    builder = pamtk.vtkCenterlineGraphBuilder()
    builder.SetInputConnection(source.GetOutputPort())
    mesher = pamtk.vtkCenterlineGraphMesher()
    mesher.SetMaximumSpacing(1.5)
    mesher.SetInputConnection(builder.GetOutputPort(0))
    tube = vtkTubeFilter()
    tube.SetRadius(0.5)
    tube.SetInputConnection(mesher.GetOutputPort())
    tube.Update()
    assert tube.GetOutput().GetNumberOfPoints() > 0
    assert builder.GetOutput(0).GetNumberOfCells() == 3
    assert builder.GetOutput(1).GetNumberOfPoints() == 4


def test_carotid_edge_lengths_match_vmtk_merged_centerlines():
    # Known answer: VMTK's merged centerlines (bifurcation origin -> ends), max(5%, 1 radius).
    centerlines = reader("carotid_closed_idlist_centerlines.vtp")
    centerlines.Update()
    result = graphs.build_graph(centerlines.GetOutput())
    merged = reader("carotid_closed_idlist_merged.vtp")
    merged.Update()
    merged = merged.GetOutput()
    reference = sorted(polyline_length(merged, c) for c in range(merged.GetNumberOfCells()))
    edges = graphs.edge_table(result["graph"])
    ours = sorted(e["Length"] for e in edges)
    radii = [e["MeanRadius"] for e in sorted(edges, key=lambda e: e["Length"])]
    for length, ref, radius in zip(ours, reference, radii):
        assert abs(length - ref) <= max(0.05 * ref, radius), (length, ref, radius)
    types = sorted(n["NodeType"] for n in graphs.node_table(result["nodes"]))
    assert types == ["inlet", "junction", "outlet", "outlet"]


def test_mesh_spacing_is_bounded_and_nodes_are_shared():
    centerlines = reader("aorta-centerline.vtp")
    centerlines.Update()
    result = graphs.build_graph(centerlines.GetOutput(), maximum_spacing=2.5)
    mesh = result["mesh"]
    spacing = mesh.GetCellData().GetArray("NodeSpacing")
    length = mesh.GetCellData().GetArray("Length")
    for e in range(mesh.GetNumberOfCells()):
        n = mesh.GetCell(e).GetNumberOfPoints() - 1
        assert spacing.GetValue(e) <= 2.5
        assert spacing.GetValue(e) == pytest.approx(length.GetValue(e) / n, rel=1e-12)
    node_ids = mesh.GetPointData().GetArray("NodeId")
    assert [node_ids.GetValue(i) for i in range(4)] == [0, 1, 2, 3]


def test_missing_radius_array_is_an_error_not_a_crash():
    source = reader("aorta-centerline.vtp")
    builder = pamtk.vtkCenterlineGraphBuilder()
    builder.SetRadiusArrayName("NoSuchArray")
    builder.SetInputConnection(source.GetOutputPort())
    observer = ErrorObserver()
    builder.AddObserver("ErrorEvent", observer)
    assert builder.GetExecutive().Update() == 0
    assert observer.messages == ["vtkCenterlineGraphBuilder"]
    with pytest.raises(RuntimeError):
        centerlines = reader("aorta-centerline.vtp")
        centerlines.Update()
        graphs.build_graph(centerlines.GetOutput(), radius_array="NoSuchArray")


def test_cli_graph_writes_results_and_picture(tmp_path):
    out = tmp_path / "graph"
    assert cli.main(["graph", os.path.join(DATA, "svdemo_aorta_profiles_centerlines.vtp"),
                     "--output", str(out)]) == 0
    summary = json.loads((out / "graph.json").read_text())
    assert len(summary["edges"]) == 3
    for name in ("graph.vtp", "nodes.vtp", "tracts.vtp", "mesh.vtp", "graph.png"):
        assert (out / name).stat().st_size > 1000, name
    assert (out / "graph.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_reports_bad_input(tmp_path, capsys):
    assert cli.main(["graph", str(tmp_path / "missing.vtp"), "--output", str(tmp_path)]) == 1
    assert "no such file" in capsys.readouterr().err


def test_demo_runs_on_embedded_data(tmp_path):
    assert cli.main(["demo", "--output", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "vascular" / "graph.json").read_text())
    assert len(summary["edges"]) == 3 and len(summary["nodes"]) == 4
    # Image to graph without VMTK: the carotid image's surface, centerlines, graph and flow.
    for name in ("surface", "centerlines", "graph", "hemodynamics"):
        assert (tmp_path / "image-to-graph" / (name + ".vtp")).stat().st_size > 1000, name
    own = graphs.read_polydata(str(tmp_path / "image-to-graph" / "graph.vtp"))
    assert own.GetNumberOfCells() == 3
    # Bioimpedance of the body mesh (hand -> foot current, wrist - ankle voltage): 3 frequencies;
    # at 50 kHz the phase is in the measured adults' range (issue: 3-8 deg, capacitive); R is
    # reported (the isotropic Gabriel muscle makes it higher than the measured 595 +- 63 ohm).
    rows = (tmp_path / "bioimpedance" / "impedance.csv").read_text().strip().splitlines()
    header = [h.strip('"') for h in rows[0].split(",")]
    values = [dict(zip(header, map(float, r.split(",")))) for r in rows[1:]]
    assert "Phase" in header and [v["Frequency"] for v in values] == [5e3, 50e3, 500e3]
    at50 = values[1]
    print("measured: demo body at 50 kHz R %.1f X %.1f ohm phase %.2f deg" % (at50["R"], at50["X"], at50["Phase"]))
    assert -8.0 < at50["Phase"] < -3.0 and at50["R"] > 350.0
    assert values[0]["ImpedanceMagnitude"] > at50["ImpedanceMagnitude"] > values[2]["ImpedanceMagnitude"]
    assert (tmp_path / "bioimpedance" / "potential_cut.png").stat().st_size > 20000
    # With muscle twice as conductive along schematic limb fibres, R falls (about halves).
    rows = (tmp_path / "bioimpedance" / "impedance_anisotropic_muscle.csv").read_text().strip().splitlines()
    aniso = dict(zip(header, map(float, rows[1].split(","))))
    print("measured: demo body, anisotropic muscle (ratio 2): R %.1f X %.1f ohm phase %.2f deg"
          % (aniso["R"], aniso["X"], aniso["Phase"]))
    assert 0.4 * at50["R"] < aniso["R"] < 0.7 * at50["R"] and -8.0 < aniso["Phase"] < -3.0
    # Personalization: the patient (longer legs, wider trunk, fuller waist) against the reference
    # body, both meshed and solved the same way: a larger body, a lower-resistance trunk but
    # longer legs; |Z| within 25% of the reference's and a capacitive phase in the same range.
    rows = (tmp_path / "personalization" / "impedance_change.csv").read_text().strip().splitlines()
    z = {r.split(",")[0]: list(map(float, r.split(",")[1:])) for r in rows[1:]}
    print("measured: demo personalization |Z| reference %.1f, patient %.1f ohm" % (z["reference"][2], z["patient"][2]))
    assert abs(z["patient"][2] / z["reference"][2] - 1.0) < 0.25
    assert -8.0 < z["patient"][3] < -3.0
    assert (tmp_path / "personalization" / "control_planes.png").stat().st_size > 20000
