"""Personalizes one ICRP 110 phantom to the other (the paper's Sect. 9.3.2 on real bodies): AM
scaled to AF's part heights and widths, then warped on control planes whose points are found
automatically on both bodies (pamtk.personalization.personalize_body). Prints the parts, the
planes and the Dice overlap with AF's own labels before and after; writes the personalized
labels (.vti), a picture of them beside AF's and one of the control planes. From your own copy
of the ICRP data (pamtk ships none).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/icrp_personalize.py \\
        ICRP_DIR [--output DIR]

ICRP_DIR: the unpacked ICRPdata/ (or ICRP110_g4dat/, or a folder with AM/ and AF/).
"""
import argparse
import os

from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from pamtk import anatomy, personalization, render

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("icrp", help="the ICRP data folder")
parser.add_argument("--output", default="icrp-personalize", help="output folder")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

# Both phantoms as the body chain reads them (tissues merged, their skin out), with landmarks.
bodies = {phantom: anatomy.read_body(args.icrp, phantom) for phantom in ("AM", "AF")}
names = bodies["AM"][0].GetFieldData().GetAbstractArray("TissueNames")
names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
bones = [names.index(n) for n in ("Bone (Cancellous)", "Bone (Cortical)", "Bone Marrow (Not Infiltrated)")]

result = personalization.personalize_body(*bodies["AM"], *bodies["AF"], bones)
for part in result["parts"]:
    print("%-11s AM %4.0f-%4.0f mm -> AF %4.0f-%4.0f mm, widths x %.2f, %.2f"
          % ((part["name"],) + part["reference"] + part["patient"] + part["width_factors"]))
for (part, fraction), plane in zip(result["planes"], result["summary"]):
    print("plane %-11s at %.2f of it (AF z %.0f mm): %d control points, %d bone centroids"
          % (part, fraction, plane["patient_z"], plane["points"], plane["bones"]))

af = bodies["AF"][0]
target = personalization._labels(af)
groups = {"body": None, "fat": [names.index("Fat (Not Infiltrated)")], "muscle": [names.index("Muscle")],
          "bone": bones, "lungs": [names.index("Lung (Inflated)")], "liver": [names.index("Liver")]}
for step, image in (("AM as is", personalization.resample_labels(bodies["AM"][0], af)),
                    ("AM scaled", personalization.resample_labels(result["scaled"], af)),
                    ("AM personalized", result["warped"])):
    d = personalization.dice(personalization._labels(image), target, groups)
    print("Dice with AF, %-15s %s" % (step + ":", ", ".join("%s %.3f" % item for item in d.items())))

writer = vtkXMLImageDataWriter()
writer.SetInputData(result["warped"])
writer.SetFileName(os.path.join(args.output, "AM_personalized_to_AF.vti"))
writer.Write()
render.plot_control_planes(result["warp"].GetOutputDataObject(2), os.path.join(args.output, "control_planes.png"))
for image, title in ((result["warped"], "AM personalized to AF"), (af, "AF")):
    render.plot_label_slices(image, os.path.join(args.output, title.replace(" ", "_") + ".png"), title=title)
print("wrote AM_personalized_to_AF.vti, control_planes.png, AM_personalized_to_AF.png, AF.png in " + args.output)
