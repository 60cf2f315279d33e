"""Quality of the skin layer on the reference body: the smallest dihedral angle of the layer
tets and how many are under 1, 2, 5, 10 degrees, with the layer quality step's sweeps given.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/skin_layer_quality.py [SWEEPS]
"""
import sys
import time

from pamtk import meshing
from pamtk.pamtkFilters import vtkLabelImageTetrahedralMesher, vtkReferenceBodySource, vtkSurfaceLayerExtrusion

sweeps = int(sys.argv[1]) if len(sys.argv) > 1 else 5
body = vtkReferenceBodySource()
body.SetSpacing(4.0)
mesher = vtkLabelImageTetrahedralMesher()
mesher.SetInputConnection(body.GetOutputPort())
mesher.SetDefaultCellSize(16.0)
mesher.Update()
skin = vtkSurfaceLayerExtrusion()
skin.SetInputConnection(mesher.GetOutputPort())
skin.SetThickness(1.5)
skin.SetQualitySweeps(sweeps)
start = time.time()
skin.Update()
seconds = time.time() - start
grid = skin.GetOutput()
angles = meshing.tet_quality(grid)
layers = grid.GetCellData().GetArray("LayerId")
skin_angles = [angles.GetValue(c) for c in range(grid.GetNumberOfCells()) if layers.GetValue(c) >= 0]
print("skin layer: %d tets in %.1f s, %d sweeps; smallest dihedral %.3f deg" % (
    len(skin_angles), seconds, sweeps, min(skin_angles)))
for bound in (1, 2, 5, 10):
    print("  under %2d deg: %d" % (bound, sum(a < bound for a in skin_angles)))
fields = grid.GetFieldData()
for name in ("ClampedVertices", "CollapsedVertices", "ImprovedVertices"):
    print("  %s: %d" % (name, fields.GetArray(name).GetValue(0)))
