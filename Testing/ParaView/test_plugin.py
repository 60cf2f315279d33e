"""pvbatch test of the pamtk ParaView plugin: load it, apply every pamtk filter to real VMTK
centerlines and check the outputs.

Usage: pvbatch test_plugin.py PLUGIN.so DATA_DIR
"""
import math
import os
import sys

from paraview import servermanager
from paraview import simple


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)


plugin, data = sys.argv[1], sys.argv[2]
icrp = sys.argv[3]  # the ICRP 110 phantoms unpacked from ../shared by the test fixture
decks = sys.argv[4]  # svOneDSolver's decks in ../shared
check(os.path.exists(plugin), "no plugin at " + plugin)
simple.LoadPlugin(plugin, remote=False, ns=globals())

reader = simple.XMLPolyDataReader(FileName=[os.path.join(data, "aorta-centerline.vtp")])
graph = CenterlineGraphBuilder(  # noqa: F821 (defined by LoadPlugin)
    Input=reader)
check(graph.RadiusArrayName == "MaximumInscribedSphereRadius",
      "RadiusArrayName default: %s" % graph.RadiusArrayName)
graph.MinimumBranchLengthFactor = 3.0
graph.UpdatePipeline()

edges = servermanager.Fetch(graph, idx=0)
nodes = servermanager.Fetch(graph, idx=1)
tracts = servermanager.Fetch(graph, idx=2)
check(edges.GetNumberOfCells() == 3, "carotid graph has %d edges, expected 3" % edges.GetNumberOfCells())
check(nodes.GetNumberOfPoints() == 4, "carotid graph has %d nodes, expected 4" % nodes.GetNumberOfPoints())
types = sorted(int(nodes.GetPointData().GetArray("NodeType").GetValue(i)) for i in range(4))
check(types == [0, 1, 1, 2], "node types %s, expected one inlet, two outlets, one junction" % types)
for name in ("EdgeId", "StartNodeId", "EndNodeId", "Length", "MeanRadius"):
    check(edges.GetCellData().GetArray(name) is not None, "graph cell array %s missing" % name)

# VoronoiCenterlines on the open-ended carotid surface (STL), then the graph of its centerlines.
surface = simple.STLReader(FileNames=[os.path.join(data, "surfaces", "aorta-surface-open-ends.stl")])
voronoi = VoronoiCenterlines(Input=surface)  # noqa: F821
voronoi.ResamplingStepLength = 1.0
own_graph = CenterlineGraphBuilder(Input=voronoi)  # noqa: F821
own_graph.UpdatePipeline()
own_lines = servermanager.Fetch(voronoi)
check(own_lines.GetNumberOfLines() == 2 and own_lines.GetPointData().GetArray("MaximumInscribedSphereRadius") is not None,
      "VoronoiCenterlines made %d lines" % own_lines.GetNumberOfLines())
check(servermanager.Fetch(own_graph, idx=0).GetNumberOfCells() == 3, "the graph of pamtk's centerlines has not 3 edges")
for name in ("CenterlineIds", "TractIds", "GroupIds", "Blanking"):
    check(tracts.GetCellData().GetArray(name) is not None, "tract cell array %s missing" % name)

# The image-to-hemodynamics chain: VMTK's carotid image -> VesselSegmentation (seeds in the
# common, internal and external carotid) -> VoronoiCenterlines (the same seed points) ->
# CenterlineGraphBuilder -> CenterlineGraphMesher -> NetworkHemodynamics, at their defaults.
seeds = [(-90.79, 126.68, 21.7), (-78.49, 52.08, 29.0), (-102.69, 53.78, 31.7)]
image_reader = simple.OpenDataFile(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Wrapping", "Python", "pamtk", "data", "carotid.mha"))
segmented = VesselSegmentation(Input=image_reader)  # noqa: F821
segmented.Seeds = [c for seed in seeds for c in seed]
chain_lines = VoronoiCenterlines(Input=segmented)  # noqa: F821
chain_lines.SeedSelection = 2
chain_lines.SourceSeedPoint = list(seeds[0])
chain_lines.TargetSeedPoints = [c for seed in seeds[1:] for c in seed]
chain_graph = CenterlineGraphBuilder(Input=chain_lines)  # noqa: F821
chain_mesh = CenterlineGraphMesher(Input=chain_graph)  # noqa: F821
chain_flow = NetworkHemodynamics(Input=chain_mesh)  # noqa: F821
chain_flow.UpdatePipeline()
check(servermanager.Fetch(chain_graph, idx=0).GetNumberOfCells() == 3, "the segmented carotid's graph has not 3 edges")
chain_result = servermanager.Fetch(chain_flow)
check(chain_result.GetPointData().GetArray("Pressure") is not None
      and chain_result.GetFieldData().GetArray("PeakVelocity").GetNumberOfTuples() == 3,
      "the image-to-hemodynamics chain gave no flow")

mesher = CenterlineGraphMesher(  # noqa: F821
    Input=graph)
mesher.MaximumSpacing = 2.0
mesher.UpdatePipeline()
mesh = servermanager.Fetch(mesher)
spacing = mesh.GetCellData().GetArray("NodeSpacing")
check(mesh.GetNumberOfCells() == 3, "mesh has %d edges" % mesh.GetNumberOfCells())
check(all(spacing.GetValue(e) <= 2.0 for e in range(3)), "a node spacing exceeds MaximumSpacing")
check(mesh.GetPointData().GetArray("Abscissa") is not None, "Abscissa missing")
flow = NetworkHemodynamics(Input=mesher)  # noqa: F821
flow.OutletModel = 1
flow.WindkesselR1, flow.WindkesselR2, flow.WindkesselC = 2e7, 2e8, 1e-9
flow.InletFlow = 6e-6
flow.JunctionPressure = 1  # total pressure across the junction
flow.NumberOfTimeSteps = 20
flow.UpdatePipelineInformation()
check(len(flow.TimestepValues) == 20, "NetworkHemodynamics has %d time steps" % len(flow.TimestepValues))
flow.UpdatePipeline(flow.TimestepValues[5])
result = servermanager.Fetch(flow, idx=0)
for name in ("Pressure", "Velocity", "Area", "Flow"):
    check(result.GetPointData().GetArray(name) is not None, "hemodynamics point array %s missing" % name)
mean = result.GetFieldData().GetArray("MeanFlow")
check(abs(mean.GetValue(0) - 6e-6) < 6e-9, "mean inlet flow %g, expected 6e-6" % mean.GetValue(0))
check(abs(mean.GetValue(1) + mean.GetValue(2) - mean.GetValue(0)) < 6e-9, "mean flows do not balance")
probes = servermanager.Fetch(flow, idx=1)
check(probes.GetNumberOfRows() == 20, "probe table has %d rows" % probes.GetNumberOfRows())

# LabelImageTetrahedralMesher on a labeled image of two nested balls (labels 1 and 2).
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_UNSIGNED_CHAR  # noqa: E402

image = vtkImageData()
image.SetDimensions(24, 24, 24)
image.SetSpacing(2.0, 2.0, 2.0)
image.SetOrigin(-23.0, -23.0, -23.0)
image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
labels = image.GetPointData().GetScalars()
labels.SetName("labels")
for p in range(image.GetNumberOfPoints()):
    x, y, z = image.GetPoint(p)
    r2 = x * x + y * y + z * z
    labels.SetValue(p, 2 if r2 < 100.0 else (1 if r2 < 400.0 else 0))
producer = PVTrivialProducer()  # noqa: F821
producer.GetClientSideObject().SetOutput(image)
tets = LabelImageTetrahedralMesher(Input=producer)  # noqa: F821
tets.DefaultCellSize = 6.0
tets.LabelWeightSigma = 1.0  # smooth ball surfaces (CGAL label weights)
tets.RefinementSpheres = [0.0, 0.0, 20.0, 12.0, 1.5]  # fine facets where the electrode goes
tets.Seeding = 2  # one seed per component through faces, edges and corners
tets.MinimumComponentSize = 2
tets.UpdatePipeline()
grid = servermanager.Fetch(tets)
material = grid.GetCellData().GetArray("Material")
check(grid.GetNumberOfCells() > 50 and material is not None, "LabelImageTetrahedralMesher made no tets")
check(set(int(material.GetValue(c)) for c in range(material.GetNumberOfTuples())) == {1, 2},
      "the tets do not carry both materials")
check(grid.GetFieldData().GetArray("AbsorbedComponents") is not None
      and grid.GetFieldData().GetArray("AbsorbedComponents").GetValue(0) == 0,
      "MinimumComponentSize reported no AbsorbedComponents (the balls have no small parts)")
# The sliver removal is on by default and reports its counts.
under = grid.GetFieldData().GetArray("TetsUnderTarget")
check(tets.Improve == 1 and under is not None and under.GetNumberOfComponents() == 2
      and under.GetComponent(0, 1) <= under.GetComponent(0, 0),
      "LabelImageTetrahedralMesher's Improve: no TetsUnderTarget, or more after than before")
skin = SurfaceLayerExtrusion(Input=tets)  # noqa: F821
skin.Thickness = 1.0
skin.QualitySweeps = 5  # the layer quality step (the default)
skin.QualityTarget = 10.0
skin.Electrodes = [0.0, 0.0, 20.0, 6.0]  # one electrode on the top of the outer ball
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402

outline = vtkPolyData()  # and one polygon electrode, a square on the bottom of the outer ball
corners = vtkPoints()
for x, y in ((-4, -4), (4, -4), (4, 4), (-4, 4)):
    corners.InsertNextPoint(x, y, -20.5)
square = vtkCellArray()
square.InsertNextCell(4)
for i in range(4):
    square.InsertCellPoint(i)
outline.SetPoints(corners)
outline.SetPolys(square)
outline_producer = PVTrivialProducer()  # noqa: F821
outline_producer.GetClientSideObject().SetOutput(outline)
skin.ElectrodePolygons = outline_producer
skin.UpdatePipeline()
skinned = servermanager.Fetch(skin)
electrode_area = skinned.GetFieldData().GetArray("ElectrodeArea")
check(electrode_area is not None and electrode_area.GetNumberOfTuples() == 2, "no disc and polygon electrodes")
check(abs(electrode_area.GetValue(0) / (math.pi * 36.0) - 1.0) < 0.1,
      "the disc electrode on refined facets has %g mm^2, pi r^2 = %g" % (electrode_area.GetValue(0), math.pi * 36.0))
check(skinned.GetNumberOfCells() > grid.GetNumberOfCells()
      and skinned.GetCellData().GetArray("LayerId") is not None, "SurfaceLayerExtrusion added no layer")
report = TetrahedralMeshQuality(Input=skin)  # noqa: F821
report.UpdatePipeline()
summary = servermanager.Fetch(report, idx=1)
check(summary.GetNumberOfRows() >= 3 and summary.GetColumnByName("Inverted") is not None,
      "TetrahedralMeshQuality made no summary")
check(sum(summary.GetColumnByName("Inverted").GetValue(r) for r in range(summary.GetNumberOfRows())) == 0,
      "inverted tets after the skin layer")

liver = CGALImageReader(FileName=os.path.join(data, "images", "liver.inr.gz"))  # noqa: F821
liver.UpdatePipeline()
check(servermanager.Fetch(liver).GetDimensions() == (438, 353, 165), "CGALImageReader did not read the liver")

body = ReferenceBodySource()  # noqa: F821
body.Spacing = 8.0
body.UpdatePipeline()
labels_image = servermanager.Fetch(body)
names = labels_image.GetFieldData().GetAbstractArray("TissueNames")
check(names is not None and names.GetNumberOfValues() == 19, "ReferenceBodySource has no TissueNames")
check(labels_image.GetPointData().GetScalars().GetRange()[1] == 18, "ReferenceBodySource labels")

import tempfile  # noqa: E402

# AnthropometricScaling then PiecewiseAffineImageWarp on the reference body, control points
# from a CSV (PlaneId, PatientX..ReferenceZ) read by ParaView's CSV reader: one plane whose
# points are scaled by 1.1 about the body's centre at mid-height.
scaled = AnthropometricScaling(Input=body)  # noqa: F821
scaled.PatientParts = [h for part in range(7) for h in ((60.0, 1.0, 1.0) if part else (80.0, 1.1, 1.1))]
scaled.UpdatePipeline()
scaled_image = servermanager.Fetch(scaled)
check(scaled_image.GetFieldData().GetArray("PatientBorders") is not None, "AnthropometricScaling made no borders")
bounds = labels_image.GetBounds()
zc = 8.0 * round(0.5 * (bounds[4] + bounds[5]) / 8.0)
points_path = os.path.join(tempfile.mkdtemp(), "planes.csv")
with open(points_path, "w") as f:
    f.write("PlaneId,PatientX,PatientY,PatientZ,ReferenceX,ReferenceY,ReferenceZ\n")
    for a in range(8):
        x, y = 60.0 * math.cos(a * math.pi / 4), 40.0 * math.sin(a * math.pi / 4)
        f.write("0,%g,%g,%g,%g,%g,%g\n" % (1.1 * x, 1.1 * y, zc, x, y, zc))
control_table = CSVReader(FileName=[points_path])  # noqa: F821
warped = PiecewiseAffineImageWarp(Input=body, ControlPoints=control_table)  # noqa: F821
warped.ProduceDisplacementField = 1
warped.UpdatePipeline()
warped_image = servermanager.Fetch(warped)
triangulation = servermanager.Fetch(warped, idx=2)
check(warped_image.GetPointData().GetScalars() is not None
      and warped_image.GetFieldData().GetArray("MinimumJacobian3D").GetValue(0) > 0.0,
      "PiecewiseAffineImageWarp made no warped labels")
check(triangulation.GetNumberOfCells() > 8, "PiecewiseAffineImageWarp made no triangulation")
# A second plane 80 mm up with two patient points swapped: its own map is untangled, the blend
# between the planes folds; RepairBlend (default on) repairs it, off reports the folded voxels.
with open(points_path, "a") as f:
    for a in range(8):
        b = {1: 2, 2: 1}.get(a, a)
        x, y = 60.0 * math.cos(a * math.pi / 4), 40.0 * math.sin(a * math.pi / 4)
        px, py = 66.0 * math.cos(b * math.pi / 4), 44.0 * math.sin(b * math.pi / 4)
        f.write("1,%g,%g,%g,%g,%g,%g\n" % (px, py, zc + 80.0, x, y, zc + 80.0))
two_planes = CSVReader(FileName=[points_path])  # noqa: F821
blend_folds = {}
for repair in (0, 1):
    repaired = PiecewiseAffineImageWarp(Input=body, ControlPoints=two_planes, RepairBlend=repair)  # noqa: F821
    repaired.UpdatePipeline()
    fd = servermanager.Fetch(repaired).GetFieldData()
    blend_folds[repair] = (fd.GetArray("FoldedVoxels").GetValue(0), fd.GetArray("RepairedSlices").GetValue(0))
check(blend_folds[0][0] > 0 and blend_folds[0][1] == 0 and blend_folds[1][0] == 0 and blend_folds[1][1] > 0,
      "PiecewiseAffineImageWarp RepairBlend: folded voxels / repaired slices off %s, on %s" % (blend_folds[0], blend_folds[1]))

# ICRPPhantomReader: AM from one of its slice files (the folder is read), tissues merged.
phantom = ICRPPhantomReader(FileName=os.path.join(icrp, "AM", "AM_slice1.g4dat"), MergeTissues=1)  # noqa: F821
phantom.UpdatePipeline()
am = servermanager.Fetch(phantom)
am_names = am.GetFieldData().GetAbstractArray("TissueNames")
check(am.GetDimensions() == (254, 127, 222) and am_names is not None and am_names.GetValue(0) == "Background"
      and am.GetPointData().GetScalars().GetName() == "Tissue", "ICRPPhantomReader did not read AM")
phantom.RemoveSkin = 1
phantom.UpdatePipeline()
removed = servermanager.Fetch(phantom).GetFieldData().GetArray("RemovedSkinVoxels")
check(removed is not None and removed.GetValue(0) > 90000, "ICRPPhantomReader RemoveSkin removed no skin")

# AssignTissueNames: a label -> tissue CSV (header Label,Tissue) read by ParaView's CSV reader.

table_path = os.path.join(tempfile.mkdtemp(), "tissues.csv")
with open(table_path, "w") as f:
    f.write("Label,Tissue\n1,Fat (Not Infiltrated)\n2,Muscle\n")
tissue_table = CSVReader(FileName=[table_path])  # noqa: F821
named = AssignTissueNames(Input=producer, TissueTable=tissue_table)  # noqa: F821
named.UpdatePipeline()
tissue_names = servermanager.Fetch(named).GetFieldData().GetAbstractArray("TissueNames")
check(tissue_names is not None and tissue_names.GetValue(2) == "Muscle"
      and tissue_names.GetValue(0) == "Background", "AssignTissueNames did not name the labels")

# BioimpedanceSolver on the skinned balls, with user values from a CSV (Material,
# Conductivity, RelativePermittivity) read by ParaView's CSV reader, at two frequencies.
values_path = os.path.join(tempfile.mkdtemp(), "materials.csv")
with open(values_path, "w") as f:
    f.write("Material,Conductivity,RelativePermittivity\n")
    for label in range(0, 12):
        f.write("%d,%g,%g\n" % (label, 0.3 + 0.05 * label, 1000.0))
materials = CSVReader(FileName=[values_path])  # noqa: F821
impedance = BioimpedanceSolver(Input=skin, MaterialProperties=materials)  # noqa: F821
impedance.Frequencies = [10000.0, 100000.0]
# An svOneDSolver deck opened as a ParaView user opens a file: the reader by its extension.
deck = simple.OpenDataFile(os.path.join(decks, "bifurcation_RCR.in"))
check(deck is not None and deck.GetXMLName() == "SvOneDSolverDeckReader",
      "OpenDataFile(.in) did not choose SvOneDSolverDeckReader")
deck.UpdatePipelineInformation()
check(len(deck.TimestepValues) == 100 and abs(deck.TimestepValues[-1] - 2.174) < 1e-9,
      "the deck's last cycle has %d time steps" % len(deck.TimestepValues))
deck.UpdatePipeline(deck.TimestepValues[10])
segments = servermanager.Fetch(deck, idx=0)
deck_stats = segments.GetFieldData().GetArray("SegmentEndStatistics")
check(segments.GetNumberOfLines() == 3 and segments.GetPointData().GetArray("Pressure") is not None,
      "the deck's segments have no Pressure")
check(abs(deck_stats.GetComponent(0, 3) - 7.5571e-6) < 1e-8,
      "the deck's mean inflow is %g, the table's 7.5571e-6" % deck_stats.GetComponent(0, 3))
check(servermanager.Fetch(deck, idx=1).GetNumberOfRows() == 201, "the deck's samples table")
# The same deck by the explicit scheme (the reader's TimeScheme): the same mean inflow, an inlet
# pressure mean within 0.2% of the implicit one.
implicit_p = deck_stats.GetComponent(0, 0)
deck.TimeScheme = "Explicit"
deck.UpdatePipeline(deck.TimestepValues[10])
explicit_stats = servermanager.Fetch(deck, idx=0).GetFieldData().GetArray("SegmentEndStatistics")
check(abs(explicit_stats.GetComponent(0, 0) - implicit_p) < 2e-3 * implicit_p,
      "explicit and implicit inlet pressures %g, %g" % (explicit_stats.GetComponent(0, 0), implicit_p))

impedance.UpdatePipeline()
solved = servermanager.Fetch(impedance)
z_table = servermanager.Fetch(impedance, idx=1)
check(solved.GetPointData().GetArray("Potential") is not None, "BioimpedanceSolver wrote no Potential")
check(z_table.GetNumberOfRows() == 2 and z_table.GetColumnByName("R").GetValue(0) > 0.0,
      "BioimpedanceSolver made no impedance table")

# The proxies as a ParaView user meets them: every one in the pamtk menu, the label array chosen
# from the input's arrays, expert settings advanced, outlet values shown only for their model.
pxm = servermanager.ProxyManager()
names = ("CenterlineGraphBuilder", "CenterlineGraphMesher", "NetworkHemodynamics", "LabelImageTetrahedralMesher",
         "ReferenceBodySource", "SurfaceLayerExtrusion", "TetrahedralMeshQuality", "CGALImageReader",
         "AssignTissueNames", "BioimpedanceSolver", "PiecewiseAffineImageWarp", "AnthropometricScaling",
         "VoronoiCenterlines", "VesselSegmentation", "ICRPPhantomReader", "SvOneDSolverDeckReader")
for name in names:
    group = ("sources" if name in ("ReferenceBodySource", "CGALImageReader", "ICRPPhantomReader",
                                   "SvOneDSolverDeckReader") else "filters")
    prototype = pxm.SMProxyManager.GetPrototypeProxy(group, name)
    check(prototype is not None, "no %s proxy in %s" % (name, group))
    hints = prototype.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "pamtk", "%s is not in the pamtk menu" % name)


def decorator(proxy, prop):
    hints = proxy.GetProperty(prop).SMProperty.GetHints()
    d = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
    return (d.GetAttribute("property"), d.GetAttribute("value")) if d else None


check(decorator(tets, "MaximumSurfaceBend") == ("Improve", "1"),
      "LabelImageTetrahedralMesher's MaximumSurfaceBend is not shown by Improve")
check(decorator(flow, "WindkesselR1") == ("OutletModel", "1") and decorator(flow, "OutletResistance") == ("OutletModel", "0"),
      "NetworkHemodynamics' outlet values are not shown by OutletModel")
check(tets.GetProperty("FacetAngle").SMProperty.GetPanelVisibility() == "advanced"
      and tets.GetProperty("FacetSize").SMProperty.GetPanelVisibility() == "default",
      "LabelImageTetrahedralMesher's advanced properties")
arrays = tets.GetProperty("LabelArrayName").SMProperty.GetDomain("array_list")
arrays.Update(None)
listed = [arrays.GetString(i) for i in range(arrays.GetNumberOfStrings())]
check(listed == ["labels"], "LabelArrayName does not list the input's point arrays: %r" % listed)
check(tets.LabelArrayName in ("labels", ""), "LabelImageTetrahedralMesher's label array: %r" % tets.LabelArrayName)

print("pvbatch: pamtk plugin loaded; CenterlineGraphBuilder, CenterlineGraphMesher, NetworkHemodynamics and "
      "LabelImageTetrahedralMesher, SurfaceLayerExtrusion, TetrahedralMeshQuality, ReferenceBodySource, CGALImageReader, ICRPPhantomReader, AssignTissueNames, BioimpedanceSolver, AnthropometricScaling, PiecewiseAffineImageWarp, VoronoiCenterlines, VesselSegmentation (image -> hemodynamics chain), SvOneDSolverDeckReader applied: %d edges, %d mesh points, mean flows %.3g = %.3g + %.3g m^3/s, "
      "%d tets, Z(10 kHz) = %.1f %+.1fj ohm" % (edges.GetNumberOfCells(), mesh.GetNumberOfPoints(), mean.GetValue(0), mean.GetValue(1),
                   mean.GetValue(2), grid.GetNumberOfCells(), z_table.GetColumnByName("R").GetValue(0),
                   z_table.GetColumnByName("X").GetValue(0)))
