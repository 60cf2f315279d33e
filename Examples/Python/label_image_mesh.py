"""A labeled image -> multi-material tetrahedral mesh (vtkLabelImageTetrahedralMesher, CGAL
Mesh_3), with a per-material cell size table, written as .vtu; prints each material's volume
against its voxels and the smallest dihedral angle. With a label -> tissue table (a CSV with
the header Label,Tissue), vtkAssignTissueNames names the labels in the pipeline and the mesh
carries the names (field data TissueNames).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/label_image_mesh.py \\
        [OUTPUT.vtu] [LABELS.nii.gz|.nrrd|.mha|.vti|.inr.gz] [TISSUES.csv]

Without an image it meshes two nested balls (labels 1 and 2) made here.
"""
import argparse
import sys

from vtkmodules.util.vtkConstants import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkTable
from vtkmodules.vtkIOInfovis import vtkDelimitedTextReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from pamtk import meshing
from pamtk.pamtkFilters import vtkAssignTissueNames, vtkCGALImageReader, vtkLabelImageTetrahedralMesher

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("output", nargs="?", default="label_image_mesh.vtu", help="the mesh (.vtu)")
parser.add_argument("labels", nargs="?", help="labeled image (.nii/.nii.gz, .nrrd, .mha/.mhd, .vti, .inr/.inr.gz)")
parser.add_argument("tissues", nargs="?", help="label -> tissue table (CSV with the header Label,Tissue)")
args = parser.parse_args()
output = args.output
if args.labels and args.labels.endswith((".inr", ".inr.gz")):
    # CGAL's own format (e.g. its liver segmentation) through pamtk's reader, in the pipeline.
    reader = vtkCGALImageReader()
    reader.SetFileName(args.labels)
    reader.Update()
    image = reader.GetOutput()
elif args.labels:
    image = meshing.read_label_image(args.labels)  # .nii/.nii.gz, .nrrd, .mha/.mhd, .vti
else:
    image = vtkImageData()
    image.SetDimensions(32, 32, 32)
    image.SetSpacing(1.5, 1.5, 1.5)
    image.SetOrigin(-23.25, -23.25, -23.25)
    image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    labels = image.GetPointData().GetScalars()
    for p in range(image.GetNumberOfPoints()):
        x, y, z = image.GetPoint(p)
        r2 = x * x + y * y + z * z
        labels.SetValue(p, 2 if r2 < 144.0 else (1 if r2 < 400.0 else 0))

# Cell size per label: fine inside (label 2), coarse outside; other labels the default.
sizes = vtkTable()
label, size = vtkIntArray(), vtkDoubleArray()
label.SetName("Label")
size.SetName("CellSize")
voxels = meshing.voxel_volumes(image)
for l in sorted(voxels):
    label.InsertNextValue(l)
    size.InsertNextValue(2.0 if l == 2 else 6.0)
sizes.AddColumn(label)
sizes.AddColumn(size)

mesher = vtkLabelImageTetrahedralMesher()
mesher.SetInputData(0, image)
if args.tissues:
    table = vtkDelimitedTextReader()
    table.SetFileName(args.tissues)
    table.SetHaveHeaders(True)
    table.SetDetectNumericColumns(True)
    names = vtkAssignTissueNames()
    names.SetInputData(image)
    names.SetInputConnection(1, table.GetOutputPort())
    mesher.SetInputConnection(0, names.GetOutputPort())
mesher.SetInputData(1, sizes)
mesher.SetFacetDistance(0.5)
mesher.SetFacetSize(3.0)
writer = vtkXMLUnstructuredGridWriter()
writer.SetInputConnection(mesher.GetOutputPort())
writer.SetFileName(output)
if not writer.Write():
    sys.exit("meshing failed")
grid = mesher.GetOutput()
smallest = meshing.tet_quality(grid).GetRange()[0]
meshed = meshing.material_volumes(grid)
tissues = grid.GetFieldData().GetAbstractArray("TissueNames")
print("%d points, %d tets, smallest dihedral angle %.1f deg" % (grid.GetNumberOfPoints(), grid.GetNumberOfCells(),
                                                                 smallest))
for l in sorted(voxels):
    name = " (%s)" % tissues.GetValue(l) if tissues is not None and l < tissues.GetNumberOfValues() else ""
    print("material %d%s: %.0f mm^3 meshed, %.0f mm^3 of voxels (%+.1f%%)"
          % (l, name, meshed.get(l, 0.0), voxels[l], 100.0 * (meshed.get(l, 0.0) / voxels[l] - 1.0)))
print("wrote " + output)
