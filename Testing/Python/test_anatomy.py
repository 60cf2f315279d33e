"""vtkICRPPhantomReader through the pamtk package on the shared copy of the ICRP 110 phantoms
(PAMTK_ICRP_DIR, unpacked by the test fixture from ../shared): the slices and the single-file
array written from them read the same; merged tissue volumes equal the organs' sums; errors
carry the reader's message."""
import os

import numpy
import pytest
from vtk.util import numpy_support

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
