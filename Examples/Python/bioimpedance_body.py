"""Whole-body bioimpedance on the reference body, all in one VTK pipeline:
vtkReferenceBodySource -> vtkLabelImageTetrahedralMesher -> vtkSurfaceLayerExtrusion (1.5 mm of
dry skin, four electrodes: current on the right hand and foot, voltage at the right wrist and
ankle) -> vtkBioimpedanceSolver at 5, 50 and 500 kHz. Prints R, X, |Z| and phase, writes the
solved mesh (.vtu, fields at 50 kHz), the impedance table (CSV) and a cut of the potential with
current streamlines (PNG, like the paper's Fig. 9.1).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/bioimpedance_body.py \\
        [OUTPUT_DIR] [VOXEL_MM]
"""
import argparse
import os


from pamtk import bioimpedance, meshing, render
from pamtk.io import write, write_table_csv
from pamtk.pipeline import PipelineError, update
from pamtk.pamtkFilters import (vtkBioimpedanceSolver, vtkLabelImageTetrahedralMesher, vtkReferenceBodySource,
                                vtkSurfaceLayerExtrusion)

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("output", nargs="?", default="bioimpedance-body", help="output folder")
parser.add_argument("voxel_mm", nargs="?", type=float, default=8.0, help="voxel size of the body [mm]")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

body = vtkReferenceBodySource()
body.SetSpacing(args.voxel_mm)
body.Update()
where = meshing.landmarks(body.GetOutputDataObject(1))

mesher = vtkLabelImageTetrahedralMesher()
mesher.SetInputConnection(body.GetOutputPort())
mesher.SetDefaultCellSize(4.0 * args.voxel_mm)
skin = vtkSurfaceLayerExtrusion()
skin.SetInputConnection(mesher.GetOutputPort())
skin.SetThickness(1.5)
for name in ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront"):
    skin.AddElectrode(*(where[name] + (2.5 * args.voxel_mm,)))

solver = vtkBioimpedanceSolver()  # tissues by name (TissueNames from the body source)
solver.SetInputConnection(skin.GetOutputPort())
solver.RemoveAllFrequencies()
for f in (5e3, 50e3, 500e3):
    solver.AddFrequency(f)
solver.SetSourceElectrode(0)  # right hand
solver.SetSinkElectrode(1)  # right foot
solver.AddMeasuringPair(2, 3)  # right wrist - right ankle
solver.SetFieldFrequencyIndex(1)
try:
    update(solver, "the body chain")  # a failure carries the filter's message
except PipelineError as error:
    raise SystemExit(str(error))
write(solver.GetOutput(), os.path.join(args.output, "bioimpedance.vtu"))

grid = solver.GetOutput()
print("%d points, %d tets (%g mm voxels)" % (grid.GetNumberOfPoints(), grid.GetNumberOfCells(), args.voxel_mm))
print(bioimpedance.format_table(bioimpedance.impedance_rows(solver)))
write_table_csv(solver.GetOutputDataObject(1), os.path.join(args.output, "impedance.csv"))
render.plot_potential_cut(grid, os.path.join(args.output, "potential_cut.png"), title="50 kHz")
print("wrote bioimpedance.vtu, impedance.csv, potential_cut.png in " + args.output)
