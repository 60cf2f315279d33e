"""pamtk's reference body (vtkReferenceBodySource): writes the labeled image as .vti, its
landmarks as .vtp and a PNG of a coronal and a sagittal slice with the tissues named.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/reference_body.py \\
        [OUTPUT_DIR] [HEIGHT_MM] [GIRTH_SCALE]
"""
import os
import sys

import vtk

from pamtk import meshing, render
from pamtk.pamtkFilters import vtkReferenceBodySource

output = sys.argv[1] if len(sys.argv) > 1 else "reference-body"
os.makedirs(output, exist_ok=True)
source = vtkReferenceBodySource()
if len(sys.argv) > 2:
    source.SetHeight(float(sys.argv[2]))
if len(sys.argv) > 3:
    source.SetGirthScale(float(sys.argv[3]))
writer = vtk.vtkXMLImageDataWriter()
writer.SetInputConnection(source.GetOutputPort(0))
writer.SetFileName(os.path.join(output, "reference_body.vti"))
writer.Write()
landmarks = vtk.vtkXMLPolyDataWriter()
landmarks.SetInputConnection(source.GetOutputPort(1))
landmarks.SetFileName(os.path.join(output, "landmarks.vtp"))
landmarks.Write()
image = source.GetOutput()
render.plot_label_slices(image, os.path.join(output, "reference_body.png"))
names = image.GetFieldData().GetAbstractArray("TissueNames")
volumes = meshing.voxel_volumes(image)
print("reference body: %d x %d x %d voxels of %g mm" % (image.GetDimensions() + (image.GetSpacing()[0],)))
for label in sorted(volumes):
    print("  %2d %-30s %8.0f mL" % (label, names.GetValue(label), volumes[label] / 1000.0))
print("total %.1f L; wrote reference_body.vti, landmarks.vtp, reference_body.png in %s"
      % (sum(volumes.values()) / 1e6, output))
