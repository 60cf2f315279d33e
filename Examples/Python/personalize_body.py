"""Personalization of pamtk's reference body (the paper's Sect. 9.3.2): anthropometric scaling
by parts (vtkAnthropometricScaling), then the piecewise affine warp on control planes
(vtkPiecewiseAffineImageWarp, the shipped example points or a CSV / Slicer .mrk.json pair);
writes the patient's labels (.vti), the displacement field and a picture of the control planes.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/personalize_body.py \\
        [--output DIR] [--spacing MM] [--points CSV | --points PATIENT.mrk.json --reference REF.mrk.json]
"""
import argparse
import os

from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from pamtk import personalization, render
from pamtk.pamtkFilters import vtkAnthropometricScaling, vtkPiecewiseAffineImageWarp, vtkReferenceBodySource

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--output", default="personalized-body", help="output folder")
parser.add_argument("--spacing", type=float, default=4.0, help="voxel size of the reference body [mm]")
parser.add_argument("--points", help="control points (CSV, or the patient's .mrk.json)")
parser.add_argument("--reference", help="the reference's .mrk.json (with --points PATIENT.mrk.json)")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

source = vtkReferenceBodySource()
source.SetSpacing(args.spacing)
scaling = vtkAnthropometricScaling()  # the seven default parts, feet first: height [mm], width x, y
scaling.SetInputConnection(source.GetOutputPort())
for height, width in ((70, 1.0), (457, 1.0), (455, 1.0), (160, 1.1), (348, 1.1), (125, 1.0), (205, 1.0)):
    scaling.AddPatientPart(height, width, width)
scaling.Update()
planes = (personalization.read_control_points(args.points, args.reference) if args.points
          else personalization.example_patient_planes(scaling.GetOutput()))
warp = vtkPiecewiseAffineImageWarp()
warp.SetInputConnection(scaling.GetOutputPort())
warp.SetInputData(1, personalization.control_points(planes))
warp.ProduceDisplacementFieldOn()
warp.Update()
for port, name in ((0, "patient_labels.vti"), (1, "displacement.vti")):
    writer = vtkXMLImageDataWriter()
    writer.SetInputConnection(warp.GetOutputPort(port))
    writer.SetFileName(os.path.join(args.output, name))
    writer.Write()
render.plot_control_planes(warp.GetOutputDataObject(2), os.path.join(args.output, "control_planes.png"))
fd = warp.GetOutput().GetFieldData()
borders = scaling.GetOutput().GetFieldData().GetArray("PatientBorders")
print("scaled body: %.0f mm tall (parts %s mm)" % (borders.GetValue(7) - borders.GetValue(0),
      ", ".join("%.0f" % (borders.GetValue(k + 1) - borders.GetValue(k)) for k in range(7))))
for k in range(fd.GetArray("MinimumDetJ").GetNumberOfTuples()):
    print("plane %d: %d folded triangles before untangling, %d after, min det J %.3f"
          % (k, fd.GetArray("InvertedTrianglesBefore").GetValue(k), fd.GetArray("InvertedTrianglesAfter").GetValue(k),
             fd.GetArray("MinimumDetJ").GetValue(k)))
print("3D Jacobian >= %.3f, folded voxels: %d (the linear blend between planes folds on %d slices, "
      "%d slices repaired)" % (fd.GetArray("MinimumJacobian3D").GetValue(0), fd.GetArray("FoldedVoxels").GetValue(0),
                               fd.GetArray("FoldedBlendSlices").GetValue(0), fd.GetArray("RepairedSlices").GetValue(0)))
print("wrote patient_labels.vti, displacement.vti, control_planes.png in " + args.output)
