"""Quality of the skin layer on the reference body: the layer tets' smallest and largest dihedral
angles, how many are under 1, 2, 5, 10 degrees, and their largest radius ratio, for the layer's
prism splits chosen for quality (default) and by Dompierre's rule on vertex ids, each with the
layer quality step's sweeps given.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/skin_layer_quality.py \\
        [SPACING CELL FACET_SIZE [SWEEPS]] [parallel]

Defaults: 4 mm voxels, 16 mm cells, the mesher's default facet size (4 voxels), 5 sweeps. The
issue's layer figures are for facets <= 5 mm: e.g. `2 8 5 parallel` (CGAL's parallel mode).
Perturb and exude are limited to 30 s each here: unbounded, the sequential mesher took over 10
minutes on that body, and one parallel run 33 s but the next over 14 minutes.
"""
import sys
import time

from vtkmodules.util import numpy_support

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
for choose in (True, False):
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    skin.SetQualitySweeps(sweeps)
    skin.SetChooseSplits(choose)
    start = time.time()
    skin.Update()
    seconds = time.time() - start
    quality = vtkTetrahedralMeshQuality()
    quality.SetInputConnection(skin.GetOutputPort())
    quality.Update()
    out = quality.GetOutput()
    layer = numpy_support.vtk_to_numpy(out.GetCellData().GetArray("LayerId")) >= 0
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
