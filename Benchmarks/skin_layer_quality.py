"""Quality of the skin layer on the reference body: the layer tets' smallest and largest dihedral
angles, how many are under 1, 2, 5, 10 degrees, and their largest radius ratio, for the layer's
prism splits chosen for quality (default) and by Dompierre's rule on vertex ids, each with the
layer quality step's sweeps given.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/skin_layer_quality.py \\
        [SPACING CELL FACET_SIZE [SWEEPS]] [parallel] [electrodes [gel=MM] [metal=MM]]

Defaults: 4 mm voxels, 16 mm cells, the mesher's default facet size (4 voxels), 5 sweeps.
electrodes: the chosen-splits run also gets the four 10 mm electrodes of the bioimpedance chain
(gel 1 mm, metal 0.5 mm, the filter's defaults, or gel= / metal=; 0: none), and their tets are
reported per sub-layer with, for those under 5 deg, the bound a right prism of height h on a
triangle of smallest altitude H puts on any split (one of its tets holds the whole base or top
triangle and a vertex h above it, a dihedral angle of at most atan(h / H) at the base edge). The
issue's layer figures are for facets <= 5 mm: e.g. `2 8 5 parallel` (CGAL's parallel mode).
Perturb and exude are limited to 30 s each here: unbounded, the sequential mesher took over 10
minutes on that body, and one parallel run 33 s but the next over 14 minutes (CGAL 5.5's parallel
exuder looping; parallel meshing no longer runs the exuder).
"""
import sys
import time

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkCellLocator
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality

from pamtk import meshing
from pamtk.pamtkFilters import (vtkLabelImageTetrahedralMesher, vtkReferenceBodySource, vtkSurfaceLayerExtrusion,
                                vtkTetrahedralMeshQuality)

numbers = [float(a) for a in sys.argv[1:] if a[0].isdigit()]
spacing, cell, facet = (numbers + [4.0, 16.0, 0.0][len(numbers):])[:3]
sweeps = int(numbers[3]) if len(numbers) > 3 else 5
body = vtkReferenceBodySource()
body.SetSpacing(spacing)
mesher = vtkLabelImageTetrahedralMesher()
mesher.SetInputConnection(body.GetOutputPort())
mesher.SetDefaultCellSize(cell)
mesher.SetFacetSize(facet)
mesher.SetParallel("parallel" in sys.argv)
mesher.SetOptimizerTimeLimit(30.0)
mesher.Update()
print("body: %g mm voxels, %g mm cells, facet size %s; %d tets"
      % (spacing, cell, "%g mm" % facet if facet > 0 else "4 voxels", mesher.GetOutput().GetNumberOfCells()))
# The surface the layer stands on: its triangles' smallest angles.
surface = vtkDataSetSurfaceFilter()
surface.SetInputConnection(mesher.GetOutputPort())
angles = vtkMeshQuality()
angles.SetInputConnection(surface.GetOutputPort())
angles.SetTriangleQualityMeasureToMinAngle()
angles.Update()
triangles = angles.GetOutput()
triangle_angle = numpy_support.vtk_to_numpy(triangles.GetCellData().GetArray("Quality"))
print("skin surface: %d triangles, smallest angle %.2f deg, under 10 / 20 / 30 deg: %d / %d / %d"
      % (len(triangle_angle), triangle_angle.min(), (triangle_angle < 10).sum(), (triangle_angle < 20).sum(),
         (triangle_angle < 30).sum()))
locator = vtkCellLocator()
locator.SetDataSet(triangles)
locator.BuildLocator()


def base_triangles(mesh, cells):
    """For each cell: the smallest angle of the surface triangle nearest its centroid (its base),
    and the local thickness (its vertices' largest distance from the surface)."""
    angle, thickness = [], []
    for c in cells:
        points = mesh.GetCell(int(c)).GetPoints()
        corners = [points.GetPoint(i) for i in range(points.GetNumberOfPoints())]
        closest = [0.0, 0.0, 0.0]
        cid, sid, d2 = reference(0), reference(0), reference(0.0)
        locator.FindClosestPoint(list(numpy.mean(corners, axis=0)), closest, cid, sid, d2)
        angle.append(triangle_angle[int(cid)])
        far = 0.0
        for corner in corners:
            locator.FindClosestPoint(list(corner), closest, cid, sid, d2)
            far = max(far, float(d2) ** 0.5)
        thickness.append(far)
    return numpy.array(angle), numpy.array(thickness)

for choose in (True, False):
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    skin.SetQualitySweeps(sweeps)
    skin.SetChooseSplits(choose)
    electrodes = choose and "electrodes" in sys.argv
    if electrodes:
        body.Update()
        where = meshing.landmarks(body.GetOutputDataObject(1))
        for flag in sys.argv:
            if flag.startswith("gel="):
                skin.SetElectrodeGelThickness(float(flag[4:]))
            if flag.startswith("metal="):
                skin.SetElectrodeMetalThickness(float(flag[6:]))
        sites = [numpy.array(where[name]) for name in
                 ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront")]
        for centre in sites:
            skin.AddElectrode(*(tuple(centre) + (10.0,)))
    start = time.time()
    skin.Update()
    seconds = time.time() - start
    quality = vtkTetrahedralMeshQuality()
    quality.SetInputConnection(skin.GetOutputPort())
    quality.Update()
    out = quality.GetOutput()
    layer_id = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("LayerId"))
    electrode_id = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("ElectrodeId"))
    layer = (layer_id >= 0) & (electrode_id < 0)
    lo = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MinDihedralAngle"))[layer]
    hi = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MaxDihedralAngle"))[layer]
    ratio = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("RadiusRatio"))[layer]
    fields = out.GetFieldData()
    print("splits %s: %d layer tets in %.1f s, %d sweeps (%d vertices resplit, %d moved); dihedral %.2f to %.2f deg, "
          "under 1 / 2 / 5 / 10 deg: %d / %d / %d / %d, largest radius ratio %.1f (%d over 10)"
          % ("chosen" if choose else "Dompierre", layer.sum(), seconds, sweeps,
             fields.GetArray("ResplitPrisms").GetValue(0), fields.GetArray("ImprovedVertices").GetValue(0),
             lo.min(), hi.max(), (lo < 1).sum(), (lo < 2).sum(), (lo < 5).sum(), (lo < 10).sum(), ratio.max(),
             (ratio > 10).sum()))
    # Where the layer's worst tets stand: the smallest angle of their base triangles.
    bad = numpy.nonzero(layer)[0][(lo < 5) | (ratio > 10)]
    if len(bad):
        base, height = base_triangles(out, bad)
        print("  %d layer tets under 5 deg or over radius ratio 10 stand on surface triangles of smallest angle "
              "%.1f - %.1f deg (median %.1f; %d under 20 deg), the layer %.2f - %.2f mm thick there (median %.2f); "
              "the layer: %d vertices clamped, %d collapsed, thinnest %.2f of its thickness"
              % (len(bad), base.min(), base.max(), numpy.median(base), (base < 20).sum(), height.min(), height.max(),
                 numpy.median(height), fields.GetArray("ClampedVertices").GetValue(0),
                 fields.GetArray("CollapsedVertices").GetValue(0),
                 fields.GetArray("SmallestThicknessFraction").GetValue(0)))
    if electrodes:
        every_lo = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("MinDihedralAngle"))
        every_ratio = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("RadiusRatio"))
        gel, metal = skin.GetElectrodeGelThickness(), skin.GetElectrodeMetalThickness()
        for sub, name, h in ((1, "gel", gel), (2 if gel > 0 else 1, "metal", metal)):
            cells = numpy.nonzero((electrode_id >= 0) & (layer_id == sub))[0]
            if h <= 0 or not len(cells):
                continue
            lo_e, ratio_e = every_lo[cells], every_ratio[cells]
            print("  electrode %s (%.2g mm): %d tets, dihedral from %.2f deg, under 5 deg %d, largest radius ratio %.1f"
                  % (name, h, len(cells), lo_e.min(), (lo_e < 5).sum(), ratio_e.max()))
            bad = cells[lo_e < 5]
            if len(bad):
                # The bound atan(h / H) of each bad tet's base triangle (the body's surface triangle
                # under it: the layers above are its offsets, of about its shape).
                bounds, reach = [], []
                for c in bad:
                    points = out.GetCell(int(c)).GetPoints()
                    centre = numpy.mean([points.GetPoint(i) for i in range(points.GetNumberOfPoints())], axis=0)
                    reach.append(numpy.linalg.norm(centre - sites[int(electrode_id[c])]) / 10.0)
                    closest = [0.0, 0.0, 0.0]
                    cid, sid, d2 = reference(0), reference(0), reference(0.0)
                    locator.FindClosestPoint(list(centre), closest, cid, sid, d2)
                    tri = triangles.GetCell(int(cid)).GetPoints()
                    p = [numpy.array(tri.GetPoint(i)) for i in range(3)]
                    area = 0.5 * numpy.linalg.norm(numpy.cross(p[1] - p[0], p[2] - p[0]))
                    longest = max(numpy.linalg.norm(p[i] - p[(i + 1) % 3]) for i in range(3))
                    bounds.append(numpy.degrees(numpy.arctan(h / (2.0 * area / longest))))
                bounds, reach = numpy.array(bounds), numpy.array(reach)
                print("    its %d tets under 5 deg: %.2f - %.2f deg; the bound atan(h / H) of their base triangles "
                      "%.2f - %.2f deg (%d under 5 deg); at %.2f - %.2f of the radius from the electrode's centre "
                      "(%d beyond 0.7); per electrode %s"
                      % (len(bad), lo_e[lo_e < 5].min(), lo_e[lo_e < 5].max(), bounds.min(), bounds.max(),
                         (bounds < 5).sum(), reach.min(), reach.max(), (reach > 0.7).sum(),
                         numpy.bincount(electrode_id[bad], minlength=4).tolist()))
