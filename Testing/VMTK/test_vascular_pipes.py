"""pamtk's vascular scripts inside VMTK's own pipes (VMTK's PypeS and scripts, ../shared/vmtk),
found through pamtk-vmtk.pth as an installed pamtk is: VMTK's carotid surface to its centerlines,
graph and ARCH network; VMTK's centerlines resampled by VMTK, then pamtk's graph and 1D flow; the
image chain from pamtk's segmentation; each against the same filters called from Python; and
the exit status of a failing pipe, an unknown option, and of the commands without VMTK."""
import os
import xml.etree.ElementTree as ET

import numpy
import pytest
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import pamtk
from pamtk import graphs, io
from pamtk.pipeline import update

from vmtkpipes import DATA, VMTK_DIR, arrays, assert_same, run_command, run_vmtk

CAROTID_OPEN = os.path.join(DATA, "surfaces", "aorta-surface-open-ends.stl")
CAROTID_CENTERLINES = os.path.join(DATA, "aorta-centerline.vtp")


def read_stl(path):
    reader = vtkSTLReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def test_carotid_surface_to_an_arch_network(tmp_path):
    status, log = run_vmtk("vmtksurfacereader -ifile %s --pipe pamtkvoronoicenterlines -ofile centerlines.vtp "
                           "--pipe pamtkcenterlinegraph -ofile graph.vtp -nodesfile nodes.vtp "
                           "--pipe vmtknetworkwriter -f arch -ofile net.xml" % CAROTID_OPEN, tmp_path)
    # PypeS piped pamtk's members by VMTK's names: Surface, Centerlines, Network, RadiusArrayName.
    assert "Centerlines = pamtkvoronoicenterlines-0.Centerlines" in log
    assert "Network = pamtkcenterlinegraph-0.Network" in log
    assert "RadiusArrayName = pamtkcenterlinegraph-0.RadiusArrayName" in log
    # The same filters from Python, at their defaults.
    centerlines = pamtk.vtkVoronoiCenterlines()
    centerlines.SetInputData(read_stl(CAROTID_OPEN))
    builder = pamtk.vtkCenterlineGraphBuilder()
    builder.SetInputConnection(centerlines.GetOutputPort())
    update(builder)
    assert_same(io.read(str(tmp_path / "centerlines.vtp")), centerlines.GetOutput())
    graph = builder.GetOutput(0)
    assert_same(io.read(str(tmp_path / "graph.vtp")), graph)
    assert_same(io.read(str(tmp_path / "nodes.vtp")), builder.GetOutput(1))
    # VMTK's ARCH file: the graph's nodes and edges, lengths [m] and radii from the radius array.
    root = ET.parse(str(tmp_path / "net.xml")).getroot()
    nodes, edges = root.find("nodes").findall("node"), root.find("edges").findall("edge")
    assert len(nodes) == 4 and len(edges) == 3 == graph.GetNumberOfCells()
    radius = graph.GetPointData().GetArray("MaximumInscribedSphereRadius")
    for k, edge in enumerate(edges):
        cell = graph.GetCell(k)
        ids = [cell.GetPointId(j) for j in range(cell.GetNumberOfPoints())]
        xyz = numpy.array([graph.GetPoint(i) for i in ids])
        length = numpy.linalg.norm(numpy.diff(xyz, axis=0), axis=1).sum() * 1e-3
        assert float(edge.find("geometry/length/scalar").text) == pytest.approx(length, abs=1e-6)
        values = [float(v.find("scalar").text) for v in edge.find("properties/radius_array").iter("value")]
        expected = [radius.GetValue(i) * 1e-3 for i in ids]
        assert len(values) == len(expected) and numpy.allclose(values, expected, atol=1e-6), k
    # Edges sharing a graph node share its ARCH node: one inlet, two outlets, one junction.
    degree = {}
    for edge in edges:
        for end in ("node1_id", "node2_id"):
            degree[edge.get(end)] = degree.get(edge.get(end), 0) + 1
    assert sorted(degree.values()) == [1, 1, 1, 3]


def test_vmtk_resampled_centerlines_to_graph_and_flow(tmp_path):
    # vmtksurfacereader's output member is Surface: a script whose input is Centerlines takes it by
    # explicit piping (-i @.o), as in VMTK's own pipes.
    run_vmtk("vmtksurfacereader -ifile %s --pipe vmtkcenterlineresampling -i @.o -length 0.5 -ofile resampled.vtp "
             "--pipe pamtkcenterlinegraph -branchlengthfactor 2.5 --pipe pamtknetworkhemodynamics "
             "-inletflow 6e-6 -timesteps 10 -ofile flow.vtp -probesfile probes.csv" % CAROTID_CENTERLINES, tmp_path)
    # The same from Python on VMTK's resampled centerlines.
    builder = pamtk.vtkCenterlineGraphBuilder()
    builder.SetInputData(io.read(str(tmp_path / "resampled.vtp")))
    builder.SetMinimumBranchLengthFactor(2.5)
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetInputConnection(builder.GetOutputPort(0))
    flow.SetInletFlow(6e-6)
    flow.SetNumberOfTimeSteps(10)
    update(flow)
    piped = io.read(str(tmp_path / "flow.vtp"))
    assert_same(piped, flow.GetOutput())
    pressure = arrays(piped)["Pressure"]
    assert numpy.all(numpy.isfinite(pressure)) and pressure.max() > 0
    with open(str(tmp_path / "probes.csv")) as f:
        header, rows = f.readline(), f.readlines()
    assert header.startswith('"Time","Pressure_0"')
    assert len(rows) == flow.GetOutputDataObject(1).GetNumberOfRows() == 10


DECKS = os.path.join(VMTK_DIR, "..", "data", "hemodynamics", "svonedsolver", "cases")


def test_svonedsolver_deck_and_a_graph_written_as_a_deck(tmp_path):
    # An svOneDSolver deck run in a pipe (no input network), written by VMTK's surface writer.
    deck = os.path.join(DECKS, "bifurcation_RCR.in")
    run_vmtk("pamtknetworkhemodynamics -deckfile %s -ofile deck.vtp -probesfile samples.csv" % deck, tmp_path)
    flow = pamtk.vtkNetworkHemodynamics()
    flow.SetDeckFileName(deck)
    update(flow)
    piped = io.read(str(tmp_path / "deck.vtp"))
    assert_same(piped, flow.GetOutput())
    with open(str(tmp_path / "samples.csv")) as f:
        header = f.readline()
    assert header.startswith('"Time","seg0_inlet_Pressure","seg0_inlet_Flow"')
    # VMTK's centerlines -> pamtk's graph -> a deck (Olufsen wall), then that deck in a pipe.
    run_vmtk("vmtksurfacereader -ifile %s --pipe pamtkcenterlinegraph -i @.o --pipe pamtknetworkhemodynamics "
             "-walllaw olufsen -friction profile -referencepressure 1e4 -inletflow 6e-6 -timesteps 10 "
             "-deckoutputfile graph.in -ofile graph.vtp" % CAROTID_CENTERLINES, tmp_path)
    text = open(str(tmp_path / "graph.in")).read()
    assert text.count("SEGMENT ") == 3 and text.count("JOINT ") == 1 and "OLUFSEN" in text
    run_vmtk("pamtknetworkhemodynamics -deckfile graph.in -ofile graphdeck.vtp", tmp_path)
    assert io.read(str(tmp_path / "graphdeck.vtp")).GetNumberOfLines() == 3
    # The time scheme's options: the deck by the explicit scheme equals the package's.
    run_vmtk("pamtknetworkhemodynamics -deckfile %s -scheme explicit -courant 0.8 -ofile explicit.vtp" % deck,
             tmp_path)
    flow.SetTimeScheme(flow.EXPLICIT)
    flow.SetCourant(0.8)
    update(flow)
    assert_same(io.read(str(tmp_path / "explicit.vtp")), flow.GetOutput())
    # A network and a deck together, and neither: errors.
    run_vmtk("vmtksurfacereader -ifile %s --pipe pamtkcenterlinegraph -i @.o --pipe pamtknetworkhemodynamics "
             "-deckfile %s -ofile x.vtp" % (CAROTID_CENTERLINES, deck), tmp_path, expect=1)
    _, log = run_vmtk("pamtknetworkhemodynamics -ofile x.vtp", tmp_path, expect=1)
    assert "no input Network and no -deckfile" in log


def test_image_chain_from_the_segmentation(tmp_path):
    """pamtk's command pamtkvesselsegmentation starting the pipe (as VMTK's vmtk<name> commands
    do), on VMTK's carotid image and pamtk's three seeds, to the 1D flow."""
    seeds = graphs.CAROTID_SEEDS
    points = " ".join("%r %r %r" % s for s in seeds)
    run_command("pamtkvesselsegmentation",
                "-ifile %s -seeds %s -ofile surface.vtp --pipe pamtkvoronoicenterlines -seedselector pointlist "
                "-sourcepoints %r %r %r -targetpoints %s -resamplingstep 0.5 --pipe pamtkcenterlinegraph "
                "--pipe pamtkcenterlinegraphmesher --pipe pamtknetworkhemodynamics -ofile flow.vtp"
                % (graphs.CAROTID_IMAGE, points, seeds[0][0], seeds[0][1], seeds[0][2],
                   " ".join("%r %r %r" % s for s in seeds[1:])), tmp_path)
    chain = graphs.image_to_hemodynamics(io.read_image(graphs.CAROTID_IMAGE), seeds)
    assert_same(io.read(str(tmp_path / "surface.vtp")), chain["segmentation"].GetOutput())
    assert_same(io.read(str(tmp_path / "flow.vtp")), chain["flow"].GetOutput())


def test_in_process_registration():
    """pamtk.vmtkscripts.register() in a running Python (what the .pth does at start-up), then
    VMTK's own PypeRun."""
    import importlib
    import sys
    sys.path.insert(0, os.path.join(VMTK_DIR, "site"))
    try:
        import pamtk.vmtkscripts
        pamtk.vmtkscripts.register()
        from vmtk import pypes
        pipe = pypes.PypeRun("pamtkcenterlinegraph -ifile %s --pipe pamtkcenterlinegraphmesher" % CAROTID_CENTERLINES)
        graph, mesh = pipe.ScriptObjectList
        assert graph.ScriptName == "pamtkcenterlinegraph" and graph.Network.GetNumberOfCells() == 3
        assert mesh.ScriptName == "pamtkcenterlinegraphmesher" and mesh.Network.GetNumberOfCells() == 3
        module = importlib.import_module("vmtk.pamtkcenterlinegraph")
        assert module is sys.modules["pamtk.vmtkscripts.pamtkcenterlinegraph"]
    finally:
        sys.path.remove(os.path.join(VMTK_DIR, "site"))


def test_failing_pipes_and_unknown_options(tmp_path):
    # A filter's error: centerlines without the radius array (a surface is not centerlines).
    status, log = run_vmtk("vmtksurfacereader -ifile %s --pipe pamtkcenterlinegraph -i @.o" % CAROTID_OPEN,
                           tmp_path, expect=1)
    assert "Error: pamtkcenterlinegraph failed: vtkCenterlineGraphBuilder:" in log and "MaximumInscribedSphereRadius" in log
    status, log = run_command("pamtkcenterlinegraph", "-ifile %s" % CAROTID_OPEN, tmp_path, expect=1)
    assert status == 1 and "MaximumInscribedSphereRadius" in log
    # An unknown option, a value out of range, a missing input.
    status, log = run_vmtk("pamtkcenterlinegraph -ifile %s -nosuchoption 3" % CAROTID_CENTERLINES, tmp_path, expect=1)
    assert "pamtkcenterlinegraph error: unknown option -nosuchoption" in log
    status, log = run_command("pamtkcenterlinegraph", "-ifile %s -branchlengthfactor 12" % CAROTID_CENTERLINES,
                              tmp_path, expect=1)
    assert status == 1 and "Error for option -branchlengthfactor: should be >= 0.0 and <= 10.0" in log
    status, log = run_command("pamtknetworkhemodynamics", "-outletmodel windkessle", tmp_path, expect=1)
    assert 'should be in [\'resistance\', \'windkessel\', \'reflection\']' in log
    status, log = run_command("pamtkcenterlinegraph", "", tmp_path, expect=1)
    assert "no input Centerlines (give -ifile FILE, or pipe it from an earlier script)" in log
    status, log = run_command("pamtkvoronoicenterlines", "-ifile %s -seedselector idlist -sourceids 1 2"
                              % CAROTID_OPEN, tmp_path, expect=1)
    assert "idlist needs -sourceids ID (one) and -targetids ID" in log
    status, log = run_command("pamtkcgalimagereader", "", tmp_path, expect=1)
    assert "Error: pamtkcgalimagereader: no InputFileName (give -ifile)." in log
    status, log = run_command("pamtkimagereader", "-ifile nosuchfile.mha", tmp_path, expect=1)
    assert "no such file: nosuchfile.mha" in log
    # Without VMTK the commands say so, with status 2.
    status, log = run_command("pamtkcenterlinegraph", "-ifile %s" % CAROTID_CENTERLINES, tmp_path, expect=2,
                              with_vmtk=False)
    assert status == 2 and "needs VMTK's Python layer" in log
    # --help prints VMTK's usage of the members, with types, ranges and defaults.
    status, log = run_command("pamtkbioimpedance", "--help", tmp_path)
    assert "-frequencies Frequencies (float,-1)" in log and "-method SolverMethod (str,1) in ['presb', 'cocg']" in log
