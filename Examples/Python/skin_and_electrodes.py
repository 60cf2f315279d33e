"""Skin, electrodes and a quality report on the reference body: vtkReferenceBodySource ->
vtkLabelImageTetrahedralMesher -> vtkSurfaceLayerExtrusion (1.5 mm of skin and four electrodes
of the tetrapolar whole-body scheme: current on the right hand and foot, voltage at the right
wrist and ankle) -> vtkTetrahedralMeshQuality. Writes the mesh (.vtu), a cut through it by
material (PNG) and the quality table (CSV).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/skin_and_electrodes.py \\
        [OUTPUT_DIR] [VOXEL_MM]
"""
import argparse
import sys
import os


from pamtk import meshing, render
from pamtk.io import write, write_table_csv
from pamtk.pamtkFilters import (vtkLabelImageTetrahedralMesher, vtkReferenceBodySource, vtkSurfaceLayerExtrusion,
                                vtkTetrahedralMeshQuality)
from pamtk.pipeline import PipelineError, update

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("output", nargs="?", default="skin-and-electrodes", help="output folder")
parser.add_argument("voxel_mm", nargs="?", type=float, default=6.0, help="voxel size of the body [mm]")
args = parser.parse_args()
output, spacing = args.output, args.voxel_mm
os.makedirs(output, exist_ok=True)

body = vtkReferenceBodySource()
body.SetSpacing(spacing)
body.Update()
where = meshing.landmarks(body.GetOutputDataObject(1))

mesher = vtkLabelImageTetrahedralMesher()
mesher.SetInputConnection(body.GetOutputPort())
mesher.SetDefaultCellSize(5.0 * spacing)
# Exude alone: perturb without a time limit takes minutes on this body (measured: the whole mesh
# 22.7 s without it), and a wall-clock limit would make the mesh depend on the machine's speed.
mesher.PerturbOff()
skin = vtkSurfaceLayerExtrusion()
skin.SetInputConnection(mesher.GetOutputPort())
skin.SetThickness(1.5)
electrodes = ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront")
for name in electrodes:
    skin.AddElectrode(*(where[name] + (3.0 * spacing,)))
quality = vtkTetrahedralMeshQuality()
quality.SetInputConnection(skin.GetOutputPort())
try:
    update(quality, "the body chain")  # a failure carries the failing filter's message
except PipelineError as error:
    sys.exit(str(error))
write(quality.GetOutput(), os.path.join(output, "body_skin_electrodes.vtu"))

grid = skin.GetOutput()
render.plot_mesh_cut(grid, os.path.join(output, "cut.png"), names=grid.GetFieldData().GetAbstractArray("TissueNames"),
                     title="Body with skin and electrodes")
write_table_csv(quality.GetOutputDataObject(1), os.path.join(output, "quality.csv"))
areas = grid.GetFieldData().GetArray("ElectrodeArea")
electrode_id = grid.GetCellData().GetArray("ElectrodeId")
print("%d tets; skin and electrodes added, %d vertices clamped, %d pinched"
      % (grid.GetNumberOfCells(), grid.GetFieldData().GetArray("ClampedVertices").GetValue(0),
         grid.GetFieldData().GetArray("CollapsedVertices").GetValue(0)))
for e, name in enumerate(electrodes):
    tets = sum(1 for c in range(grid.GetNumberOfCells()) if electrode_id.GetValue(c) == e)
    print("electrode %d (%s): contact area %.0f mm^2, %d tets" % (e, name, areas.GetValue(e), tets))
summary = quality.GetOutputDataObject(1)
inverted = summary.GetColumnByName("Inverted")
print("inverted tets: %d; wrote body_skin_electrodes.vtu, cut.png, quality.csv in %s"
      % (sum(inverted.GetValue(r) for r in range(summary.GetNumberOfRows())), output))
