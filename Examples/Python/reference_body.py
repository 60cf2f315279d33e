"""pamtk's reference body (vtkReferenceBodySource): writes the labeled image as .vti, its
landmarks as .vtp and a PNG of a coronal and a sagittal slice with the tissues named.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/reference_body.py \\
        [OUTPUT_DIR] [HEIGHT_MM] [GIRTH_SCALE]
"""
import argparse
import os

from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter

from pamtk import meshing, render
from pamtk.pamtkFilters import vtkReferenceBodySource

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("output", nargs="?", default="reference-body", help="output folder")
parser.add_argument("height", nargs="?", type=float, help="standing height [mm]")
parser.add_argument("girth_scale", nargs="?", type=float, help="girth factor (1 = the reference)")
args = parser.parse_args()
output = args.output
os.makedirs(output, exist_ok=True)
source = vtkReferenceBodySource()
if args.height is not None:
    source.SetHeight(args.height)
if args.girth_scale is not None:
    source.SetGirthScale(args.girth_scale)
writer = vtkXMLImageDataWriter()
writer.SetInputConnection(source.GetOutputPort(0))
writer.SetFileName(os.path.join(output, "reference_body.vti"))
writer.Write()
landmarks = vtkXMLPolyDataWriter()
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
