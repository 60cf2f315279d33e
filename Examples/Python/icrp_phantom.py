"""Reads an ICRP Publication 110 adult reference phantom from your own copy of the ICRP data
(vtkICRPPhantomReader, tissues merged by pamtk's organ -> tissue table), prints the volume of
each tissue and writes a picture of a coronal and a sagittal slice and the image (.vti) into
the output folder. pamtk ships no phantom data.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/icrp_phantom.py \\
        ICRP_DIR [--phantom AM|AF] [--output DIR]

ICRP_DIR: the folder holding AM/ and AF/ (with the AM_slice*.g4dat files) and P110_data_V1.2/,
as `tar xzf ICRPdata.tar.gz` unpacks it (ICRPdata/ICRP110_g4dat), or a phantom's own folder of
slices, or its single-file array AM.dat / AF.dat.
"""
import argparse
import os

from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from pamtk import anatomy, render

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("icrp", help="the ICRP data folder, a phantom's slices folder, or AM.dat / AF.dat")
parser.add_argument("--phantom", choices=("AM", "AF"), default="AM", help="which phantom (default AM)")
parser.add_argument("--output", default="icrp-phantom", help="output folder")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

path = args.icrp
if os.path.isdir(os.path.join(path, args.phantom)):
    path = os.path.join(path, args.phantom)
image = anatomy.read_icrp_phantom(path, phantom=args.phantom, merge_tissues=True)
nx, ny, nz = image.GetDimensions()
sx, sy, sz = image.GetSpacing()
print("%s: %d x %d x %d voxels of %.3f x %.3f x %.2f mm, %.0f mm tall" % (
    args.phantom, nx, ny, nz, sx, sy, sz, nz * sz))
for name, volume in sorted(anatomy.tissue_volumes(image).items(), key=lambda item: -item[1]):
    if name != "Background":
        print("  %-32s %8.0f cm^3" % (name, volume))
writer = vtkXMLImageDataWriter()
writer.SetInputData(image)
writer.SetFileName(os.path.join(args.output, args.phantom + ".vti"))
writer.Write()
picture = render.plot_label_slices(image, os.path.join(args.output, args.phantom + "_slices.png"),
                                   title="ICRP 110 %s (tissues)" % args.phantom)
print("wrote %s.vti and %s" % (args.phantom, os.path.basename(picture)))
