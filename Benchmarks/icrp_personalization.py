"""Personalization validated on a real second body (issue 15, item 5): ICRP AM personalized to
ICRP AF, Dice overlaps with AF's own labels, and the hand-to-foot impedance of AM, personalized
AM and AF.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/icrp_personalization.py ICRP_DIR \\
        [--impedance] [--write DIR]

1. Both phantoms read as the body chain reads them (tissues merged, their one-voxel skin out).
2. Anthropometric scaling of AM to AF (pamtk.personalization.scaling_to): five parts (feet,
   shanks, thighs, trunk, head and neck) between each body's sole, ankles, knees, hip joints,
   shoulders and vertex (the readers' joint landmarks), heights to AF's, widths by the ratio of
   the parts' mean x and y extents.
3. The piecewise affine warp (pamtk.personalization.personalize_body) on 7 control planes (mid
   feet, mid shanks, mid thighs, 15%, 50% and 80% up the trunk, 60% up the head and neck, at the
   same fraction of the part in both bodies, moved where the bodies' region counts differ), the
   control points found automatically (pamtk.personalization.matched_control_planes: body
   regions paired, their centroids and 16 outline points each, mutual-nearest bone centroids),
   onto AF's grid.
4. Dice per tissue against AF's labels on AF's grid (AM as is and scaled resampled there by
   nearest neighbour), on the control planes' slices and on every other slice.
5. With --impedance: the body chain (pamtk.anatomy.body_chain's meshing at the paper's density,
   1.5 mm prism skin layer, 10 mm electrodes at AM's landmarks mapped through both steps) on the
   personalized AM and the hand-to-foot Z at 50 kHz, Gabriel's isotropic tissues and the in vivo
   muscle, against AM's and AF's Z (Benchmarks/icrp_bioimpedance.py, the same chain).
"""
import os
import sys
import time

from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from icrp_bioimpedance import segment_drops  # noqa: E402 (beside this script)
from pamtk import anatomy, bioimpedance, personalization

def labels_of(image):
    return personalization._labels(image)


def impedance(image, where, names, label):
    """The body chain's meshing, layer and 50 kHz solve on a labeled image with landmarks."""
    grid = anatomy.mesh_body(image, where, label=label)["layered"]
    muscle = [names.index("Muscle")]
    bioimpedance.limb_fibres(grid, where, muscle)
    solver = bioimpedance.solve(grid, frequencies=(50e3,), measuring_pairs=((2, 3),), tolerance=1e-8)
    iso = bioimpedance.impedance_rows(solver)[0]
    iso["segments"] = segment_drops(solver, where, 1e-3)
    del solver
    _, solver, _ = next(bioimpedance.in_vivo_solves(grid, (50e3,), muscle, measuring_pairs=((2, 3),), tolerance=1e-8))
    vivo = bioimpedance.impedance_rows(solver)[0]
    vivo["segments"] = segment_drops(solver, where, 1e-3)
    return grid.GetNumberOfCells(), iso, vivo


def main():
    folder = [a for a in sys.argv[1:] if not a.startswith("--")][0]
    out = sys.argv[sys.argv.index("--write") + 1] if "--write" in sys.argv else None
    start = time.time()
    am, am_where = anatomy.read_body(folder, "AM")
    af, af_where = anatomy.read_body(folder, "AF")
    names = am.GetFieldData().GetAbstractArray("TissueNames")
    names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
    af_names = af.GetFieldData().GetAbstractArray("TissueNames")
    assert names == [af_names.GetValue(k) for k in range(af_names.GetNumberOfValues())], "AM and AF label differently"
    print("read AM %s and AF %s in %.1f s" % (am.GetDimensions(), af.GetDimensions(), time.time() - start))

    start = time.time()
    bones = [names.index(n) for n in ("Bone (Cancellous)", "Bone (Cortical)", "Bone Marrow (Not Infiltrated)")]
    result = personalization.personalize_body(am, am_where, af, af_where, bones)
    scaled, warped, warp, summary = result["scaled"], result["warped"], result["warp"], result["summary"]
    for p in result["parts"]:
        print("  %-11s AM %6.0f-%6.0f mm -> AF %6.0f-%6.0f mm (height x %.3f), widths x %.3f, %.3f"
              % (p["name"], p["reference"][0], p["reference"][1], p["patient"][0], p["patient"][1],
                 (p["patient"][1] - p["patient"][0]) / (p["reference"][1] - p["reference"][0]),
                 p["width_factors"][0], p["width_factors"][1]))
    for (part, fraction), s in zip(result["planes"], summary):
        print("  plane %-11s %.2f: AM scaled z %6.1f, AF z %6.1f: regions %d / %d, %d paired, %d bone pairs, "
              "%d points (%d dropped where regions touch)"
              % ((part, fraction, s["reference_z"], s["patient_z"]) + s["regions"] + (s["bones"], s["points"],
                                                                                     s["dropped"])))
    wfd = warp.GetOutput().GetFieldData()
    n = len(summary)
    print("scaling and warp %.1f s: %d auxiliary points, min det J %.3f, 3D Jacobian >= %.3f, %d folded voxels"
          % (time.time() - start, sum(wfd.GetArray("AuxiliaryPoints").GetValue(k) for k in range(n)),
             min(wfd.GetArray("MinimumDetJ").GetValue(k) for k in range(n)),
             wfd.GetArray("MinimumJacobian3D").GetValue(0), wfd.GetArray("FoldedVoxels").GetValue(0)))

    target = labels_of(af)
    oz, dz = af.GetOrigin()[2], af.GetSpacing()[2]
    on_planes = sorted({int(round((s["patient_z"] - oz) / dz)) for s in summary})
    between = [k for k in range(target.shape[0]) if k not in on_planes]
    groups = {"body outline": None, "fat": [names.index("Fat (Not Infiltrated)")], "muscle": [names.index("Muscle")],
              "bone": bones, "lungs": [names.index("Lung (Inflated)")], "liver": [names.index("Liver")]}
    steps = (("AM as is", labels_of(personalization.resample_labels(am, af))),
             ("AM scaled", labels_of(personalization.resample_labels(scaled, af))),
             ("AM scaled + warped", labels_of(warped)))
    print("| Dice with AF | where | " + " | ".join(groups) + " |")
    print("|---|---|" + "---:|" * len(groups))
    for label, labels in steps:
        for where, slices in (("control planes (%d slices)" % len(on_planes), on_planes),
                              ("between (%d slices)" % len(between), between)):
            d = personalization.dice(labels[slices], target[slices], groups)
            print("| %s | %s | %s |" % (label, where, " | ".join("%.3f" % d[g] for g in groups)))
    if out:
        os.makedirs(out, exist_ok=True)
        for image, name in ((warped, "AM_personalized_to_AF.vti"), (scaled, "AM_scaled_to_AF.vti")):
            writer = vtkXMLImageDataWriter()
            writer.SetInputData(image)
            writer.SetFileName(os.path.join(out, name))
            writer.Write()
        from pamtk import render
        render.plot_control_planes(warp.GetOutputDataObject(2), os.path.join(out, "am_to_af_planes.png"))
        y = 0.5 * (af_where["RightWrist"][1] + af_where["RightAnkle"][1])
        for image, name in ((warped, "AM personalized to AF"), (af, "AF")):
            render.plot_label_slices(image, os.path.join(out, name.replace(" ", "_") + ".png"), title=name,
                                     through=(af.GetOrigin()[0] + 0.5 * af.GetDimensions()[0] * af.GetSpacing()[0], y))

    if "--impedance" in sys.argv:
        mapped = result["landmarks"]
        start = time.time()
        cells, iso, vivo = impedance(result["whole"], mapped, names, "personalized AM")
        print("personalized AM: %d cells, meshed and solved in %.0f s; 50 kHz R %.1f, Xc %.1f ohm, %.2f deg "
              "(isotropic); R %.1f, Xc %.1f ohm, %.2f deg (in vivo muscle)"
              % (cells, time.time() - start, iso["R"], -iso["X"], -iso["phase"], vivo["R"], -vivo["X"], -vivo["phase"]))
        for label, row in (("isotropic", iso), ("in vivo", vivo)):
            print("  50 kHz segments, %s: arm %.1f, trunk %.1f, leg %.1f ohm" % ((label,) + tuple(row["segments"])))


if __name__ == "__main__":
    main()
