"""The bad-input matrix: every pamtk filter fed the classes of bad input a user meets.

Each filter has a small valid set-up (its inputs per port, the arrays it reads, its numeric
parameters); the cases are derived from it by class:

- empty: each input port given an empty object of its type;
- wrong-type: each input port given another data type (vtkTable, vtkPolyData, vtkImageData);
- missing-array, renamed-array, wrong-array-type: each array the filter reads removed, renamed,
  or replaced by a string array / a 3-component array of the same name;
- nan-points, inf-points: one point (an image: its origin) NaN or infinite;
- nan-array, inf-array: one value of each numeric array the filter reads NaN or infinite;
- degenerate-cells, out-of-range-ids: per filter (zero-area or zero-volume cells, repeated
  points; seed, electrode or point ids outside the data);
- absurd-parameters: each numeric parameter at 0, -1, 1e30 and NaN.

Run as `python3 bad_input_cases.py FILTER` it runs FILTER's cases one after another in this
process and prints the number of cases, then one JSON line per case as it starts and as it
finishes (the driver, test_bad_input.py, kills
the process when a case outlives its timeout and starts again after it). Outcomes: `error`
(RequestData returned 0 and an error was reported), `ok` (no error and finite outputs),
`clamped` (a parameter brought into its documented range by vtkSetClampMacro, finite outputs),
`refused` (the wrapping refused the value, e.g. a string for a number), `n/a` (the class does
not apply to that input),
`silent-failure` (0 returned without an error), `error-but-ok` (an error reported but 1
returned), `non-finite-output` (1 returned, NaN or Inf in an output), `exception` (Python saw
one), and, seen by the driver, `crash` and `timeout`.
"""
import json
import math
import os
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_FLOAT, VTK_STRING, VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonCore import (vtkDataArray, vtkDoubleArray, vtkIdList, vtkIntArray, vtkOutputWindow, vtkPoints, vtkStringArray, vtkStringOutputWindow)
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData, vtkTable, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkTriangleFilter, vtkTubeFilter
from vtkmodules.vtkFiltersSources import vtkLineSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from pamtk.pamtkFilters import (
    vtkAnthropometricScaling,
    vtkAssignTissueNames,
    vtkBioimpedanceSolver,
    vtkCenterlineGraphBuilder,
    vtkCenterlineGraphMesher,
    vtkCGALImageReader,
    vtkICRPPhantomReader,
    vtkLabelImageTetrahedralMesher,
    vtkNetworkHemodynamics,
    vtkPiecewiseAffineImageWarp,
    vtkReferenceBodySource,
    vtkSurfaceLayerExtrusion,
    vtkTetrahedralMeshQuality,
    vtkVesselSegmentation,
    vtkVoronoiCenterlines,
)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_bioimpedance import bar  # noqa: E402 - the bar of muscle between metal plates
from test_hemodynamics import straight_vessel  # noqa: E402 - one vessel along x with MeanRadius

DATA = os.environ.get("PAMTK_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "Data"))
OUT = os.environ.get("PAMTK_TEST_OUTPUT_DIR", "/tmp")
ABSURD = (0.0, -1.0, 1e30, float("nan"))


# ---------------------------------------------------------------------------------------------
# Small valid inputs
def label_box(n=12, spacing=2.0, inner=3):
    """An n^3 image of unsigned char labels: 0 outside, 1 in a box, `inner` in a box inside."""
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetSpacing(spacing, spacing, spacing)
    image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    s = image.GetPointData().GetScalars()
    s.SetName("labels")
    for p in range(image.GetNumberOfPoints()):
        i, j, k = p % n, (p // n) % n, p // (n * n)
        outer = all(2 <= c < n - 2 for c in (i, j, k))
        core = all(n // 2 - 2 <= c < n // 2 + 2 for c in (i, j, k))
        s.SetValue(p, inner if core else (1 if outer else 0))
    return image


def open_tube():
    line = vtkLineSource()
    line.SetPoint1(0, 0, 0)
    line.SetPoint2(30, 0, 0)
    line.SetResolution(20)
    tube = vtkTubeFilter()
    tube.SetInputConnection(line.GetOutputPort())
    tube.SetRadius(3.0)
    tube.SetNumberOfSides(16)
    tube.CappingOff()
    tri = vtkTriangleFilter()
    tri.SetInputConnection(tube.GetOutputPort())
    tri.Update()
    out = vtkPolyData()
    out.DeepCopy(tri.GetOutput())
    out.GetPointData().Initialize()
    return out


def read_polydata(name):
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(DATA, name))
    r.Update()
    out = vtkPolyData()
    out.DeepCopy(r.GetOutput())
    return out


def inflow_table():
    table = vtkTable()
    t, q = vtkDoubleArray(), vtkDoubleArray()
    t.SetName("Time")
    q.SetName("Flow")
    for i in range(11):
        t.InsertNextValue(0.1 * i)
        q.InsertNextValue(5e-6 * (1 + 0.5 * math.sin(2 * math.pi * 0.1 * i)))
    table.AddColumn(t)
    table.AddColumn(q)
    return table


def tissue_table():
    table = vtkTable()
    label, tissue = vtkIntArray(), vtkStringArray()
    label.SetName("Label")
    tissue.SetName("Tissue")
    for l, n in ((0, "Background"), (1, "Muscle"), (3, "Liver")):
        label.InsertNextValue(l)
        tissue.InsertNextValue(n)
    table.AddColumn(label)
    table.AddColumn(tissue)
    return table


def bright_tube_image():
    """A 24^3 float image, 1 mm voxels: a bright (300) tube of radius 4 along x in 0 background."""
    image = vtkImageData()
    image.SetDimensions(24, 24, 24)
    image.AllocateScalars(VTK_FLOAT, 1)
    s = image.GetPointData().GetScalars()
    s.SetName("ImageScalars")
    for p in range(image.GetNumberOfPoints()):
        x, y, z = image.GetPoint(p)
        s.SetValue(p, 300.0 if (y - 12) ** 2 + (z - 12) ** 2 < 16 else 0.0)
    return image


def control_points():
    """Two planes (z = 6 and 16 mm) of 3 points each on label_box()'s grid, the patient 1 mm
    wider than the reference in x."""
    data = vtkPolyData()
    points = vtkPoints()
    reference = vtkDoubleArray()
    reference.SetName("ReferencePosition")
    reference.SetNumberOfComponents(3)
    for z in (6.0, 16.0):
        for x, y in ((6.0, 6.0), (16.0, 6.0), (11.0, 16.0)):
            points.InsertNextPoint(x + (1.0 if x > 11 else -1.0 if x < 11 else 0.0), y, z)
            reference.InsertNextTuple3(x, y, z)
    data.SetPoints(points)
    data.GetPointData().AddArray(reference)
    return data


_CACHE = {}


def small_tet_mesh():
    """label_box() meshed coarsely (cached: the skin-layer cases start from it)."""
    if "mesh" not in _CACHE:
        m = vtkLabelImageTetrahedralMesher()
        m.SetInputData(label_box())
        m.SetDefaultCellSize(4.0)
        m.SetFacetSize(4.0)
        m.Update()
        grid = vtkUnstructuredGrid()
        grid.DeepCopy(m.GetOutput())
        _CACHE["mesh"] = grid
    out = vtkUnstructuredGrid()
    out.DeepCopy(_CACHE["mesh"])
    return out


# ---------------------------------------------------------------------------------------------
# The filters: a factory of the configured algorithm, its valid inputs per port (None: the
# port is optional and left empty), the arrays it reads (port, 'point' | 'cell' | 'field' |
# 'row', name), its numeric parameters, and per-filter cases.
def collapse_first_cell(data):
    """Repeated points: the first cell's points all moved onto its first point."""
    ids = vtkIdList()
    data.GetCellPoints(0, ids)
    x = data.GetPoint(ids.GetId(0))
    for k in range(1, ids.GetNumberOfIds()):
        data.GetPoints().SetPoint(ids.GetId(k), x)
    data.GetPoints().Modified()


def flatten_first_tet(grid):
    """A zero-volume tet: its fourth point moved onto the centroid of the other three."""
    ids = vtkIdList()
    grid.GetCellPoints(0, ids)
    pts = [grid.GetPoint(ids.GetId(k)) for k in range(3)]
    grid.GetPoints().SetPoint(ids.GetId(3), [sum(p[d] for p in pts) / 3.0 for d in range(3)])
    grid.GetPoints().Modified()


def set_value(algorithm, name, value):
    """Sets an absurd value; returns False where the class does not apply (NaN for an int), or
    "clamped to X" when the setter's documented range (vtkSetClampMacro) changed it."""
    if isinstance(getattr(algorithm, "Get" + name)(), int):
        if math.isnan(value):
            return False
        value = int(max(-2 ** 31, min(2 ** 31 - 1, value)))
    getattr(algorithm, "Set" + name)(value)
    got = getattr(algorithm, "Get" + name)()
    if got != value and not (isinstance(got, float) and math.isnan(got) and math.isnan(value)):
        return "clamped to %g" % got
    return None


FILTERS = {}


def register(name, make, inputs, arrays=(), parameters=(), extra=(), points=True):
    FILTERS[name] = dict(make=make, inputs=inputs, arrays=arrays, parameters=parameters,
                         extra=extra, points=points)


def _graph_builder():
    return vtkCenterlineGraphBuilder()


register("CenterlineGraphBuilder", _graph_builder,
         lambda: [read_polydata("aorta-centerline.vtp")],
         arrays=[(0, "point", "MaximumInscribedSphereRadius")],
         parameters=["MinimumBranchLengthFactor", "RootCenterlineId"],
         extra=[("degenerate-cells", "a line of repeated points", lambda a, i: collapse_first_cell(i[0]))])


def _graph_mesher():
    return vtkCenterlineGraphMesher()


def _graph():
    b = vtkCenterlineGraphBuilder()
    b.SetInputData(read_polydata("aorta-centerline.vtp"))
    b.Update()
    out = vtkPolyData()
    out.DeepCopy(b.GetOutput(0))
    return out


register("CenterlineGraphMesher", _graph_mesher, lambda: [_graph()],
         arrays=[(0, "point", "MaximumInscribedSphereRadius")],
         parameters=["MaximumSpacing", "MinimumNodesPerEdge"],
         extra=[("degenerate-cells", "an edge of repeated points", lambda a, i: collapse_first_cell(i[0]))])


def _voronoi():
    return vtkVoronoiCenterlines()


def _voronoi_bad_ids(a, i):
    a.SetSeedSelection(vtkVoronoiCenterlines.POINT_IDS)
    a.SetSourceSeedId(10 ** 7)
    a.AddTargetSeedId(-5)


register("VoronoiCenterlines", _voronoi, lambda: [open_tube()],
         parameters=["SmoothingIterations", "ResamplingStepLength", "SourceProfile"],
         extra=[("degenerate-cells", "a triangle of repeated points", lambda a, i: collapse_first_cell(i[0])),
                ("out-of-range-ids", "seed ids 1e7 and -5", _voronoi_bad_ids),
                ("out-of-range-ids", "target profile 99", lambda a, i: a.AddTargetProfile(99))])


def _hemodynamics():
    h = vtkNetworkHemodynamics()
    h.SetMaximumCycles(3)
    h.SetConvergenceTolerance(0.5)
    return h


register("NetworkHemodynamics", _hemodynamics, lambda: [straight_vessel(100.0, 3.0), inflow_table()],
         arrays=[(0, "cell", "MeanRadius"), (1, "row", "Time"), (1, "row", "Flow")],
         parameters=["LengthUnit", "Density", "Viscosity", "DefaultWaveSpeed", "CardiacPeriod",
                     "MaximumCycles", "ConvergenceTolerance", "NumberOfTimeSteps", "CellSize",
                     "Courant", "OutletResistance", "WindkesselR1", "WindkesselR2", "WindkesselC",
                     "InletFlow"],
         extra=[("degenerate-cells", "a vessel of zero length", lambda a, i: collapse_first_cell(i[0]))])


def _mesher():
    m = vtkLabelImageTetrahedralMesher()
    m.SetDefaultCellSize(4.0)
    m.SetFacetSize(4.0)
    return m


register("LabelImageTetrahedralMesher", _mesher, lambda: [label_box(), None],
         arrays=[(0, "point", "labels")],
         parameters=["FacetSize", "FacetDistance", "DefaultCellSize", "FacetAngle",
                     "CellRadiusEdgeRatio", "SliverBound", "LabelWeightSigma",
                     "OptimizerTimeLimit", "ImprovementAngle", "MaximumSurfaceBend"],
         extra=[("out-of-range-ids", "refinement sphere at 1e30, radius -1, size 0",
                 lambda a, i: a.AddRefinementSphere(1e30, 0, 0, -1, 0)),
                ("out-of-range-ids", "MinimumComponentSize larger than the image: one label left",
                 lambda a, i: a.SetMinimumComponentSize(10 ** 9))])


def _layer():
    s = vtkSurfaceLayerExtrusion()
    s.SetThickness(1.0)
    return s


register("SurfaceLayerExtrusion", _layer, lambda: [small_tet_mesh(), None],
         arrays=[(0, "cell", "Material")],
         parameters=["Thickness", "NumberOfSubLayers", "QualitySweeps", "QualityTarget",
                     "ElectrodeGelThickness", "ElectrodeMetalThickness", "LayerMaterial"],
         extra=[("degenerate-cells", "a flat tet", lambda a, i: flatten_first_tet(i[0])),
                ("out-of-range-ids", "an electrode 1e6 mm away", lambda a, i: a.AddElectrode(1e6, 0, 0, 5.0))])


register("TetrahedralMeshQuality", vtkTetrahedralMeshQuality, lambda: [small_tet_mesh()],
         arrays=[(0, "cell", "Material")], parameters=["HistogramBinWidth"],
         extra=[("degenerate-cells", "a flat tet", lambda a, i: flatten_first_tet(i[0]))])


def _assign():
    return vtkAssignTissueNames()


register("AssignTissueNames", _assign, lambda: [label_box(), tissue_table()],
         arrays=[(0, "point", "labels"), (1, "row", "Label"), (1, "row", "Tissue")])


def _bioimpedance():
    b = vtkBioimpedanceSolver()
    b.SetFrequency(50e3)
    return b


def _bio_bad_ids(a, i):
    a.SetSourceElectrode(7)


register("BioimpedanceSolver", _bioimpedance, lambda: [bar(), None],
         arrays=[(0, "cell", "Material"), (0, "cell", "ElectrodeId"), (0, "field", "TissueNames")],
         parameters=["LengthUnit", "Current", "Tolerance", "MaxIterations", "ContactImpedance",
                     "GroundPointId"],
         extra=[("degenerate-cells", "a flat tet", lambda a, i: flatten_first_tet(i[0])),
                ("out-of-range-ids", "source electrode 7", _bio_bad_ids),
                ("out-of-range-ids", "measuring pair (0, 99)", lambda a, i: a.AddMeasuringPair(0, 99)),
                ("out-of-range-ids", "ground point 1e7", lambda a, i: a.SetGroundPointId(10 ** 7))]
         + [("absurd-parameters", "Frequency = %g" % f, lambda a, i, f=f: a.SetFrequency(f))
            for f in ABSURD])


def _segmentation():
    s = vtkVesselSegmentation()
    s.AddSeed(4.0, 12.0, 12.0)
    s.AddSeed(20.0, 12.0, 12.0)
    s.SetMaximumIterations(20)
    return s


register("VesselSegmentation", _segmentation, lambda: [bright_tube_image()],
         arrays=[(0, "point", "ImageScalars")],
         parameters=["Lower", "Upper", "WindowSigmas", "EndMargin", "PropagationScaling",
                     "CurvatureScaling", "MaximumIterations", "MaximumRMSError",
                     "SmoothingIterations"],
         extra=[("out-of-range-ids", "a seed 1e6 mm away", lambda a, i: a.AddSeed(1e6, 0, 0))])


def _warp():
    return vtkPiecewiseAffineImageWarp()


register("PiecewiseAffineImageWarp", _warp, lambda: [label_box(), control_points(), None],
         arrays=[(0, "point", "labels"), (1, "point", "ReferencePosition")],
         parameters=["AuxiliaryGridSpacing", "OutsideValue"],
         extra=[("degenerate-cells", "two control points at one place", lambda a, i: [i[1].GetPoints().SetPoint(1, i[1].GetPoint(0)),
                                                   i[1].GetPoints().Modified()])])


def _scaling():
    s = vtkAnthropometricScaling()
    s.AddPart(0.0, 11.0, 12.0, 1.1, 1.0)
    s.AddPart(11.0, 22.0, 11.0, 1.0, 1.0)
    return s


register("AnthropometricScaling", _scaling, lambda: [label_box()],
         arrays=[(0, "point", "labels")], parameters=["BlendLength"],
         extra=[("absurd-parameters", "a part of zero extent, height 1e30, width -1",
                 lambda a, i: a.AddPart(5.0, 5.0, 1e30, -1.0, 0.0)),
                ("absurd-parameters", "a part from NaN",
                 lambda a, i: a.AddPart(float("nan"), 1.0, 1.0, 1.0, 1.0))])


def _body():
    b = vtkReferenceBodySource()
    b.SetSpacing(16.0)
    return b


register("ReferenceBodySource", _body, lambda: [], parameters=["Height", "GirthScale", "Spacing"],
         points=False)


def _reader():
    return vtkCGALImageReader()


def _reader_file(content):
    def set_file(a, i):
        path = os.path.join(OUT, "bad_input_%d.inr" % len(content))
        with open(path, "wb") as f:
            f.write(content)
        a.SetFileName(path)
    return set_file


register("CGALImageReader", _reader, lambda: [], points=False,
         extra=[("empty", "no such file", lambda a, i: a.SetFileName(os.path.join(OUT, "no_such_file.inr"))),
                ("empty", "an empty file", _reader_file(b"")),
                ("broken-file", "a header without its data", _reader_file(b"#INRIMAGE-4#{\nXDIM=10\nYDIM=10\nZDIM=10\n"
                                             b"VDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n"
                                             b"##}\n" + b"\n" * 200 + b"\x01\x02")),
                ("broken-file", "not an image", _reader_file(b"not an image at all" * 10))])


def _icrp():
    return vtkICRPPhantomReader()


def _icrp_folder(name, slices):
    """A folder of AM slice files: {slice number: text}."""
    def set_folder(a, i):
        folder = os.path.join(OUT, "bad_icrp_" + name)
        os.makedirs(folder, exist_ok=True)
        for k, text in slices.items():
            with open(os.path.join(folder, "AM_slice%d.g4dat" % k), "w") as f:
                f.write(text)
        if slices:
            with open(os.path.join(folder, "AM_organs.dat"), "w") as f:
                f.write("header\n107 Muscle, trunk 29 1.050\n")
        a.SetDirectoryName(folder)
    return set_folder


def _icrp_array(text):
    def set_file(a, i):
        path = os.path.join(OUT, "bad_icrp_%d" % len(text), "AM.dat")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        with open(os.path.join(os.path.dirname(path), "AM_organs.dat"), "w") as f:
            f.write("header\n107 Muscle, trunk 29 1.050\n")
        a.SetFileName(path)
    return set_file


_full_am_slice = "254\n127\n222\n" + "0 " * (254 * 127) + "\n"
register("ICRPPhantomReader", _icrp, lambda: [], points=False,
         parameters=[],
         extra=[("empty", "no DirectoryName or FileName", lambda a, i: None),
                ("empty", "an empty folder", _icrp_folder("empty", {})),
                ("empty", "an empty AM.dat", _icrp_array("")),
                ("broken-file", "a slice of 10 ids", _icrp_folder("short", {1: "254\n127\n222\n" + "0 " * 10})),
                ("broken-file", "slice 2 missing", _icrp_folder("missing", {1: _full_am_slice})),
                ("broken-file", "neither phantom's dimensions", _icrp_folder("dims", {1: "10\n10\n10\n" + "0 " * 100})),
                ("broken-file", "a slice with text", _icrp_folder("text", {1: "254\n127\n222\nnot numbers at all"})),
                ("broken-file", "a truncated AM.dat", _icrp_array("0 " * 1000)),
                ("absurd-parameters", "Phantom 'XY'", lambda a, i: (a.SetPhantom("XY"), a.SetFileName("AM.dat")))])


# ---------------------------------------------------------------------------------------------
# Cases
def empty_like(data):
    if data is None:
        return None
    return data.NewInstance()


def other_types(data):
    kinds = [vtkTable, vtkPolyData, vtkImageData, vtkUnstructuredGrid]
    return [k() for k in kinds if not isinstance(data, k)]


def attributes(data, where):
    getter = {"point": "GetPointData", "cell": "GetCellData", "field": "GetFieldData",
              "row": "GetRowData"}[where]
    return getattr(data, getter)()


def cases(name):
    """(case class, label, mutate(algorithm, inputs)) of the filter."""
    spec = FILTERS[name]
    out = []
    valid_inputs = spec["inputs"]()
    n_ports = len(valid_inputs)
    for port, valid in enumerate(valid_inputs):
        out.append(("empty", "port %d empty" % port,
                    lambda a, i, port=port: i.__setitem__(port, empty_like(i[port]) or vtkPolyData())))
        for k, other in enumerate(other_types(valid) if valid is not None else []):
            out.append(("wrong-type", "port %d given %s" % (port, other.GetClassName()),
                        lambda a, i, port=port, k=k: i.__setitem__(
                            port, other_types(i[port] or vtkPolyData())[k])))
    for port, where, array in spec["arrays"]:
        def remove(a, i, port=port, where=where, array=array):
            attributes(i[port], where).RemoveArray(array) if where != "row" else \
                i[port].RemoveColumnByName(array)

        def rename(a, i, port=port, where=where, array=array):
            attributes(i[port], where).GetAbstractArray(array).SetName("Renamed")

        def retype(a, i, port=port, where=where, array=array):
            attrs = attributes(i[port], where)
            old = attrs.GetAbstractArray(array)
            if isinstance(old, vtkStringArray):
                new = vtkDoubleArray()
                new.SetNumberOfComponents(3)
            else:
                new = vtkStringArray()
            new.SetName(array)
            new.SetNumberOfTuples(old.GetNumberOfTuples())
            if isinstance(new, vtkStringArray):
                for t in range(old.GetNumberOfTuples()):
                    new.SetValue(t, "x")
            else:
                new.Fill(1.0)
            was_scalars = where == "point" and attrs.GetScalars() is old
            if where == "row":
                i[port].RemoveColumnByName(array)
                i[port].AddColumn(new)
            else:
                attrs.RemoveArray(array)
                attrs.AddArray(new)
                if was_scalars and isinstance(new, vtkDataArray):
                    attrs.SetScalars(new)

        out.append(("missing-array", "%s %s removed" % (where, array), remove))
        out.append(("renamed-array", "%s %s renamed" % (where, array), rename))
        out.append(("wrong-array-type", "%s %s of another type" % (where, array), retype))
        for value, cls in ((float("nan"), "nan-array"), (float("inf"), "inf-array")):
            def poison(a, i, port=port, where=where, array=array, value=value):
                attrs = attributes(i[port], where)
                old = attrs.GetAbstractArray(array)
                if not isinstance(old, vtkDataArray):
                    return False  # not numeric: the class does not apply
                new = vtkDoubleArray()
                new.DeepCopy(old)
                new.SetName(array)
                new.SetComponent(old.GetNumberOfTuples() // 2, 0, value)
                was_scalars = where == "point" and attrs.GetScalars() is old
                if where == "row":
                    i[port].RemoveColumnByName(array)
                    i[port].AddColumn(new)
                else:
                    attrs.RemoveArray(array)
                    attrs.AddArray(new)
                    if was_scalars:
                        attrs.SetScalars(new)
            out.append((cls, "%s %s has %s" % (where, array, value), poison))
    if spec["points"]:
        for port in range(n_ports):
            for value, cls in ((float("nan"), "nan-points"), (float("inf"), "inf-points")):
                def poison_points(a, i, port=port, value=value):
                    data = i[port]
                    if data is None or isinstance(data, vtkTable):
                        return False
                    if isinstance(data, vtkImageData):
                        data.SetOrigin(value, 0.0, 0.0)
                        return None
                    p = data.GetNumberOfPoints() // 2
                    x = list(data.GetPoint(p))
                    x[1] = value
                    data.GetPoints().SetPoint(p, x)
                    data.GetPoints().Modified()
                out.append((cls, "port %d: a point (image: origin) %s" % (port, value), poison_points))
            out.append(("nan-points", "port %d: image spacing NaN" % port,
                        lambda a, i, port=port: i[port].SetSpacing(float("nan"), 1, 1)
                        if isinstance(i[port], vtkImageData) else False))
    for parameter in spec["parameters"]:
        for value in ABSURD:
            out.append(("absurd-parameters", "%s = %g" % (parameter, value),
                        lambda a, i, parameter=parameter, value=value: set_value(
                            a, parameter, value)))
    for cls, label, mutate in spec["extra"]:
        out.append((cls, label, mutate))
    # Labels unique within the filter.
    seen = {}
    unique = []
    for cls, label, mutate in out:
        seen[label] = seen.get(label, 0) + 1
        unique.append((cls, label if seen[label] == 1 else "%s #%d" % (label, seen[label]), mutate))
    return unique


# ---------------------------------------------------------------------------------------------
# Running one case
def finite_outputs(algorithm):
    """True when every output's points and numeric arrays are finite."""
    import numpy
    from vtkmodules.util import numpy_support
    for port in range(algorithm.GetNumberOfOutputPorts()):
        data = algorithm.GetOutputDataObject(port)
        if data is None:
            continue
        arrays = []
        if hasattr(data, "GetPoints") and data.GetPoints() is not None:
            arrays.append(data.GetPoints().GetData())
        for attrs in [getattr(data, g)() for g in ("GetPointData", "GetCellData", "GetRowData")
                      if hasattr(data, g)]:
            for k in range(attrs.GetNumberOfArrays()):
                if attrs.GetArray(k) is not None:
                    arrays.append(attrs.GetArray(k))
        for array in arrays:
            if array.GetNumberOfTuples() and not numpy.all(numpy.isfinite(numpy_support.vtk_to_numpy(array))):
                return False
    return True


def run_case(name, mutate):
    spec = FILTERS[name]
    algorithm = spec["make"]()
    inputs = spec["inputs"]()
    try:
        note = mutate(algorithm, inputs)
    except Exception as e:  # noqa: BLE001 - the wrapping refused the value
        return "refused", repr(e)
    if note is False:
        return "n/a", ""
    for port, data in enumerate(inputs):
        if data is not None:
            algorithm.SetInputDataObject(port, data)
    captured = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        captured.append(message)
    algorithm.AddObserver("ErrorEvent", on_error)
    output_window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(output_window)
    try:
        ok = algorithm.GetExecutive().Update()
    except Exception as e:  # noqa: BLE001 - reported as an outcome
        return "exception", repr(e)
    # The filter's own error (its observer took it), else what the pipeline printed.
    text = (captured[0] if captured else output_window.GetOutput()).strip().replace("\n", " ")
    if not captured:
        text = text.split("): ", 1)[-1]
    text = text[:400]
    reported = bool(captured) or "ERROR" in output_window.GetOutput()
    if not ok:
        return ("error" if reported else "silent-failure"), text
    if reported:
        return "error-but-ok", text
    if not finite_outputs(algorithm):
        return "non-finite-output", text
    if isinstance(note, str) and note.startswith("clamped"):
        return "clamped", note
    return "ok", text


def main(name, start=0):
    # The records go to the original stdout; whatever the libraries print (CGAL writes progress
    # to std::cout) goes to stderr.
    records = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)
    all_cases = cases(name)
    print(json.dumps({"total": len(all_cases)}), file=records, flush=True)
    for index, (cls, label, mutate) in enumerate(all_cases):
        if index < start:
            continue
        print(json.dumps({"index": index, "class": cls, "label": label, "started": True}),
              file=records, flush=True)
        outcome, message = run_case(name, mutate)
        print(json.dumps({"index": index, "class": cls, "label": label, "outcome": outcome,
                          "message": message}), file=records, flush=True)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 0)
