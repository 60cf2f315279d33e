"""vtkICRPPhantomReader through the pamtk package on the shared copy of the ICRP 110 phantoms
(PAMTK_ICRP_DIR, unpacked by the test fixture from ../shared): the slices and the single-file
array written from them read the same; merged tissue volumes equal the organs' sums; errors
carry the reader's message."""
import os

import numpy
import pytest
from vtkmodules.util import numpy_support

from pamtk import anatomy

ICRP = os.environ.get("PAMTK_ICRP_DIR", "")


def ids_of(image):
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())


def test_slices_and_array_agree(tmp_path):
    am = anatomy.read_icrp_phantom(os.path.join(ICRP, "AM"))
    assert am.GetDimensions() == (254, 127, 222)
    ids = ids_of(am)
    # The single-file layout as ICRP distributes it: 16 ids a line, rows continuing mid-line.
    path = tmp_path / "AM.dat"
    with open(path, "w") as f:
        padded = numpy.concatenate([ids, numpy.full((-len(ids)) % 16, -1)]).reshape(-1, 16)
        for row in padded:
            f.write(" ".join(str(v) for v in row if v >= 0) + "\n")
    back = anatomy.read_icrp_phantom(str(path), organ_table=os.path.join(
        ICRP, "P110_data_V1.2", "AM", "AM_organs.dat"))
    assert numpy.array_equal(ids_of(back), ids)
    assert back.GetSpacing() == pytest.approx((2.137, 2.137, 8.0))


def test_merged_tissue_volumes():
    organs = anatomy.read_icrp_phantom(os.path.join(ICRP, "AF"))
    merged = anatomy.read_icrp_phantom(os.path.join(ICRP, "AF", "AF_slice1.g4dat"), merge_tissues=True)
    a, b = anatomy.tissue_volumes(organs), anatomy.tissue_volumes(merged)
    assert a.keys() == b.keys()
    for name in a:
        assert a[name] == pytest.approx(b[name], rel=1e-12)
    names = organs.GetFieldData().GetAbstractArray("OrganNames")
    assert names.GetValue(95) == "Liver"
    print("measured: AF muscle %.0f cm^3, fat %.0f cm^3, skin %.0f cm^3, %d tissues" % (
        b["Muscle"], b["Fat (Not Infiltrated)"], b["Skin (Dry)"], len(b)))
    assert merged.GetFieldData().GetAbstractArray("Phantom").GetValue(0) == "AF"


def test_electrode_landmarks():
    from pamtk import meshing
    from pamtk.pamtkFilters import vtkICRPPhantomReader
    reader = vtkICRPPhantomReader()
    reader.SetDirectoryName(os.path.join(ICRP, "AM"))
    reader.Update()
    points = meshing.landmarks(reader.GetOutputDataObject(1))
    for name in ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront"):
        assert name in points
    # The right hand is at the body's right (small x), below the wrist; the foot below the ankle.
    assert points["RightHand"][0] < points["LeftHand"][0]
    assert points["RightHand"][2] < points["RightWrist"][2]
    assert points["RightFoot"][2] < points["RightAnkle"][2]


def test_errors_carry_the_message(tmp_path):
    with pytest.raises(RuntimeError, match="No AM_slice1.g4dat or AF_slice1.g4dat"):
        anatomy.read_icrp_phantom(str(tmp_path))
    (tmp_path / "AF.dat").write_text("0 0 0\n")
    with pytest.raises(RuntimeError, match="is truncated: it holds 3 organ ids of AF's"):
        anatomy.read_icrp_phantom(str(tmp_path / "AF.dat"),
                                  organ_table=os.path.join(ICRP, "P110_data_V1.2", "AF", "AF_organs.dat"))


def test_find_phantom_in_the_layouts_users_have(tmp_path):
    # ICRPdata/ as unpacked, ICRP110_g4dat/, the phantom's folder, a single-file array.
    icrpdata = os.path.dirname(ICRP.rstrip("/"))  # ICRP = ICRPdata/ICRP110_g4dat
    for path in (icrpdata, ICRP, os.path.join(ICRP, "AF")):
        assert anatomy.find_phantom(path, "AF") == os.path.join(ICRP, "AF")
    (tmp_path / "AM").mkdir()
    (tmp_path / "AM" / "AM.dat").write_text("")
    assert anatomy.find_phantom(str(tmp_path), "AM") == str(tmp_path / "AM" / "AM.dat")
    with pytest.raises(OSError, match="no ICRP 110 phantom AF under"):
        anatomy.find_phantom(str(tmp_path), "AF")


def test_demo_on_the_adult_male_at_ci_size(tmp_path):
    """`pamtk demo --icrp` on ICRP AM at a CI-sized density (the paper's density is the
    benchmark's): the phantom's one-voxel skin out, small components absorbed, one seed per
    component, the paper's 1.5 mm prism skin layer with the four hand-to-foot electrodes at the
    reader's landmarks (today's chain failed there: "layer tets are inverted where the surface
    folds"), then the hand-to-foot impedance with Gabriel's tissues and with the in vivo
    muscle. No tet is inverted, the body's volume is the phantom's without its skin, every
    tissue thick enough to mesh at this size is there, the electrodes have labels of their own
    and Z is finite and capacitive."""
    import csv

    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from pamtk import cli

    out = tmp_path / "demo"
    assert cli.main(["demo", "--icrp", ICRP, "--cell-size", "16", "--facet-size", "12", "--facet-distance", "3",
                     "--frequencies", "50e3", "--output", str(out)]) == 0
    for name in ("body/AM.vti", "body/AM.png", "body/body_mesh_cut.png", "body/landmarks.vtp",
                 "body/dihedral_histogram.png", "bioimpedance/potential_cut.png", "bioimpedance/bioimpedance.vtu"):
        assert (out / name).stat().st_size > 1000, name
    with open(out / "body" / "mesh_quality.csv") as f:
        quality = list(csv.DictReader(f))
    assert sum(int(float(r["Inverted"])) for r in quality) == 0
    # The counts a FEM engineer reads, nested as their thresholds: under 5 <= under 10 <= under 15 deg.
    for r in quality:
        assert int(r["TetsUnder5Deg"]) <= int(r["TetsUnder10Deg"]) <= int(r["TetsUnder15Deg"]) <= int(r["Tets"])
    assert {r["Tissue"] for r in quality} >= {"Muscle", "Skin (Dry)"}
    with open(out / "body" / "tissue_volumes.csv") as f:
        volumes = {r["Tissue"]: (float(r["VoxelVolume"]), float(r["MeshVolume"])) for r in csv.DictReader(f)}
    body = [v for name, v in volumes.items() if not name.startswith(("Electrode", "Skin"))]
    voxels, meshed = sum(v[0] for v in body), sum(v[1] for v in body)
    print("measured: body %.0f cm^3 meshed, %.0f cm^3 of voxels" % (meshed, voxels))
    # Measured -1.2% at this facet distance (3 mm: the outline's staircase cut at its corners).
    assert abs(meshed / voxels - 1.0) < 0.02
    for tissue in ("Muscle", "Fat (Not Infiltrated)", "Lung (Inflated)", "Liver", "Brain (Grey Matter)",
                   "Bone (Cancellous)", "Blood", "Kidney", "Heart", "Small Intestine"):
        print("  %s: %.0f cm^3 meshed, %.0f of voxels" % (tissue, volumes[tissue][1], volumes[tissue][0]))
        assert volumes[tissue][1] > 0.5 * volumes[tissue][0], tissue
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(out / "body" / "body_mesh.vtu"))
    reader.Update()
    grid = reader.GetOutput()
    names = grid.GetFieldData().GetAbstractArray("TissueNames")
    material = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("Material"))
    electrode = numpy_support.vtk_to_numpy(grid.GetCellData().GetArray("ElectrodeId"))
    tissue_labels = set(numpy.unique(material[electrode < 0]))
    electrode_labels = set(numpy.unique(material[electrode >= 0]))
    assert {names.GetValue(int(m)) for m in electrode_labels} == {"Electrode Gel", "Electrode Metal"}
    assert not tissue_labels & electrode_labels
    with open(out / "bioimpedance" / "impedance.csv") as f:
        isotropic = list(csv.DictReader(f))
    with open(out / "bioimpedance" / "impedance_in_vivo_muscle.csv") as f:
        in_vivo = list(csv.DictReader(f))
    for rows in (isotropic, in_vivo):
        assert len(rows) == 1 and float(rows[0]["Frequency"]) == 50e3
        assert 100.0 < float(rows[0]["R"]) < 5000.0 and float(rows[0]["X"]) < 0.0
    print("measured: AM at CI size, 50 kHz: R %.1f ohm isotropic, %.1f ohm with the in vivo muscle"
          % (float(isotropic[0]["R"]), float(in_vivo[0]["R"])))


def test_personalize_adult_male_to_female():
    """Issue 15 item 5 at full size (it is quick; the impedance of the personalized body is the
    benchmark's, Benchmarks/icrp_personalization.py): AM scaled to AF's part heights and widths
    and warped on control planes found automatically on both bodies. No voxel folds, at least
    five planes are used, and on AF's grid the overlap with AF's own labels grows step by step:
    Dice of the body outline measured 0.784 (AM as is), 0.831 (scaled), 0.912 (warped) between
    the planes; fat, muscle and bone overlaps grow too."""
    from pamtk import personalization

    bodies = {phantom: anatomy.read_body(ICRP, phantom) for phantom in ("AM", "AF")}
    names = bodies["AM"][0].GetFieldData().GetAbstractArray("TissueNames")
    names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
    bones = [names.index(n) for n in ("Bone (Cancellous)", "Bone (Cortical)", "Bone Marrow (Not Infiltrated)")]
    result = personalization.personalize_body(*bodies["AM"], *bodies["AF"], bones)
    assert result["warp"].GetOutput().GetFieldData().GetArray("FoldedVoxels").GetValue(0) == 0
    assert len(result["planes"]) >= 5
    af = bodies["AF"][0]
    target = ids_of(af).reshape(af.GetDimensions()[::-1])
    oz, dz = af.GetOrigin()[2], af.GetSpacing()[2]
    on_planes = {int(round((s["patient_z"] - oz) / dz)) for s in result["summary"]}
    between = [k for k in range(target.shape[0]) if k not in on_planes]
    groups = {"body": None, "fat": [names.index("Fat (Not Infiltrated)")], "muscle": [names.index("Muscle")],
              "bone": bones}
    dice = {}
    for step, image in (("as is", personalization.resample_labels(bodies["AM"][0], af)),
                        ("scaled", personalization.resample_labels(result["scaled"], af)),
                        ("warped", result["warped"])):
        labels = ids_of(image).reshape(af.GetDimensions()[::-1])
        dice[step] = personalization.dice(labels[between], target[between], groups)
        print("measured: Dice with AF between the planes, AM %s: %s"
              % (step, ", ".join("%s %.3f" % item for item in dice[step].items())))
    assert dice["as is"]["body"] < dice["scaled"]["body"] < dice["warped"]["body"]
    assert dice["warped"]["body"] > 0.85
    for tissue in ("fat", "muscle", "bone"):
        assert dice["warped"][tissue] > dice["as is"][tissue] + 0.1, tissue
    # The landmarks mapped through both steps stay inside the personalized body (the electrodes
    # of its chain): the right wrist and ankle, bone centroids, land on body voxels.
    warped = result["warped"]
    for name in ("RightWrist", "RightAnkle"):
        x = result["landmarks"][name]
        ijk = [int(round((x[d] - warped.GetOrigin()[d]) / warped.GetSpacing()[d])) for d in range(3)]
        assert warped.GetScalarComponentAsDouble(*ijk, 0) > 0, name
