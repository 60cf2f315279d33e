"""vtkVoronoiCenterlines through the pamtk package: VMTK's centerlines of the open-ended carotid
reproduced (same seeds: the cap centres, the largest the source), the graph built from them,
point-id seeds on the closed surface, and errors."""
import os

import numpy
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkCellLocator
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOImage import vtkMetaImageReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util import numpy_support

import pamtk
from pamtk import graphs

DATA = os.path.join(os.path.dirname(__file__), "..", "Data")


def read(name):
    reader = vtkSTLReader() if name.endswith(".stl") else vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, name))
    reader.Update()
    return reader.GetOutput()


def distances(points, lines):
    """Distance of each point to the nearest point of the densely resampled `lines`."""
    locator = vtkCellLocator()
    locator.SetDataSet(lines)
    locator.BuildLocator()
    out = []
    for p in points:
        closest, cell, sub, d2 = [0.0, 0.0, 0.0], reference(0), reference(0), reference(0.0)
        locator.FindClosestPoint(p, closest, cell, sub, d2)
        out.append(float(d2) ** 0.5)
    return numpy.array(out)


def test_open_ended_carotid_matches_vmtk():
    centerlines = pamtk.vtkVoronoiCenterlines()
    centerlines.SetInputData(read("surfaces/aorta-surface-open-ends.stl"))
    centerlines.Update()
    ours = centerlines.GetOutput()
    vmtk = read("carotid_openends_profiles_centerlines.vtp")
    assert ours.GetNumberOfLines() == vmtk.GetNumberOfLines() == 2
    ours_xyz = numpy_support.vtk_to_numpy(ours.GetPoints().GetData())
    vmtk_xyz = numpy_support.vtk_to_numpy(vmtk.GetPoints().GetData())
    mean_r = numpy_support.vtk_to_numpy(vmtk.GetPointData().GetArray("MaximumInscribedSphereRadius")).mean()
    d_ours, d_vmtk = distances(ours_xyz, vmtk), distances(vmtk_xyz, ours)
    print("measured: mean distance %.3f R, Hausdorff %.3f R" % (d_ours.mean() / mean_r, max(d_ours.max(), d_vmtk.max()) / mean_r))
    assert d_ours.mean() <= 0.2 * mean_r and max(d_ours.max(), d_vmtk.max()) <= mean_r
    radii = centerlines.GetOutput().GetFieldData().GetArray("ProfileRadii")
    assert radii.GetNumberOfTuples() == 3
    # The graph of pamtk's centerlines: one inlet, two outlets, one junction (as from VMTK's).
    graph = pamtk.vtkCenterlineGraphBuilder()
    graph.SetInputConnection(centerlines.GetOutputPort())
    graph.Update()
    assert graph.GetOutput(0).GetNumberOfCells() == 3 and graph.GetOutput(1).GetNumberOfPoints() == 4


def test_point_id_seeds_and_errors():
    centerlines = pamtk.vtkVoronoiCenterlines()
    centerlines.SetInputData(read("surfaces/aorta-surface.vtp"))
    assert not centerlines.GetExecutive().Update()  # closed: no profiles to seed from
    centerlines.SetSeedSelection(pamtk.vtkVoronoiCenterlines.POINT_IDS)
    centerlines.SetSourceSeedId(2334)
    for target in (5561, 6131):
        centerlines.AddTargetSeedId(target)
    assert centerlines.GetExecutive().Update()
    lines = centerlines.GetOutput()
    assert lines.GetNumberOfLines() == 2
    radius = numpy_support.vtk_to_numpy(lines.GetPointData().GetArray("MaximumInscribedSphereRadius"))
    assert 1.0 < numpy.median(radius) < 8.0  # mm: a carotid
    centerlines.SetSourceSeedId(10 ** 7)
    assert not centerlines.GetExecutive().Update()


CAROTID_SEEDS = graphs.CAROTID_SEEDS  # common, internal, external carotid


def test_image_to_hemodynamics_end_to_end():
    """The carotid image (pamtk/data/carotid.mha) -> vtkVesselSegmentation -> vtkVoronoiCenterlines -> vtkCenterlineGraphBuilder ->
    vtkCenterlineGraphMesher -> vtkNetworkHemodynamics, every filter at its defaults but the seeds."""
    reader = vtkMetaImageReader()
    reader.SetFileName(graphs.CAROTID_IMAGE)
    chain = graphs.image_to_hemodynamics(reader, CAROTID_SEEDS)
    graph, flow = chain["graph"], chain["flow"]
    assert graph.GetOutput(0).GetNumberOfCells() == 3 and graph.GetOutput(1).GetNumberOfPoints() == 4
    result = flow.GetOutput()
    pressure = result.GetPointData().GetArray("Pressure")
    peak = result.GetFieldData().GetArray("PeakVelocity")
    assert pressure is not None and peak is not None and peak.GetNumberOfTuples() == 3
    print("measured: image -> hemodynamics: %d 1D nodes, peak velocities %s m/s, pressure %.0f-%.0f Pa"
          % (result.GetNumberOfPoints(), ", ".join("%.2f" % peak.GetValue(e) for e in range(3)),
             *pressure.GetRange()))
    assert all(0.0 < peak.GetValue(e) < 5.0 for e in range(3))
    # Mass over the cycle: what enters leaves (the bifurcation's one inlet, two outlets).
    fd = result.GetFieldData()
    inflow, outflow = fd.GetArray("InflowVolume").GetValue(0), fd.GetArray("OutflowVolume").GetValue(0)
    assert inflow > 0.0 and abs(outflow / inflow - 1.0) < 0.01, (inflow, outflow)
