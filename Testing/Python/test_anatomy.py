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


def test_adult_male_body_chain_at_ci_size():
    """The body chain on ICRP AM at a CI-sized density: the phantom's one-voxel skin out, small
    components absorbed, one seed per component, then the paper's 1.5 mm prism skin layer with
    the four hand-to-foot electrodes at the reader's landmarks (today's chain failed there:
    "layer tets are inverted where the surface folds"). Every tissue thick enough to mesh at this
    size is there, no tet is inverted, and the body's volume is the phantom's without its skin."""
    import vtk
    from pamtk import meshing
    from pamtk.pamtkFilters import (vtkICRPPhantomReader, vtkLabelImageTetrahedralMesher,
                                    vtkSurfaceLayerExtrusion)
    reader = vtkICRPPhantomReader()
    reader.SetDirectoryName(os.path.join(ICRP, "AM"))
    reader.MergeTissuesOn()
    reader.RemoveSkinOn()
    reader.Update()
    image = reader.GetOutput()
    assert image.GetFieldData().GetArray("RemovedSkinVoxels").GetValue(0) > 90000
    where = meshing.landmarks(reader.GetOutputDataObject(1))
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetMinimumComponentSize(8)
    mesher.SetSeedingToComponents()
    mesher.SetDefaultCellSize(16.0)
    mesher.SetFacetSize(12.0)
    mesher.SetFacetDistance(3.0)
    mesher.SetOptimizerTimeLimit(10.0)
    mesher.ParallelOn()
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.5)
    names = image.GetFieldData().GetAbstractArray("TissueNames")
    skin.SetLayerMaterial([names.GetValue(k) for k in range(names.GetNumberOfValues())].index("Skin (Dry)"))
    for name in ("RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront"):
        skin.AddElectrode(*(tuple(where[name]) + (10.0,)))
    assert skin.GetExecutive().Update() == 1
    body = mesher.GetOutput()
    field = body.GetFieldData()
    print("measured: AM at CI size %d tets, %d components absorbed (%d voxels); layered %d cells"
          % (body.GetNumberOfCells(), field.GetArray("AbsorbedComponents").GetValue(0),
             field.GetArray("AbsorbedVoxels").GetValue(0), skin.GetOutput().GetNumberOfCells()))
    quality = vtk.vtkMeshQuality()
    quality.SetInputConnection(skin.GetOutputPort())
    quality.SetTetQualityMeasureToVolume()
    quality.Update()
    volumes = numpy_support.vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    assert volumes.min() > 0.0
    meshed = meshing.material_volumes(body)
    labels = ids_of(image)
    voxel = numpy.prod(image.GetSpacing())
    body_voxels = numpy.count_nonzero(labels) * voxel
    print("measured: body %.0f cm^3 meshed, %.0f cm^3 of voxels" % (sum(meshed.values()) / 1e3, body_voxels / 1e3))
    # Measured -1.2% at this facet distance (3 mm: the outline's staircase cut at its corners).
    assert abs(sum(meshed.values()) / body_voxels - 1.0) < 0.02
    for tissue in ("Muscle", "Fat (Not Infiltrated)", "Lung (Inflated)", "Liver", "Brain (Grey Matter)",
                   "Bone (Cancellous)", "Blood", "Kidney", "Heart"):
        label = [names.GetValue(k) for k in range(names.GetNumberOfValues())].index(tissue)
        print("  %s: %.0f cm^3 meshed, %.0f of voxels" % (tissue, meshed.get(label, 0.0) / 1e3,
                                                      numpy.count_nonzero(labels == label) * voxel / 1e3))
        assert meshed.get(label, 0.0) > 0.5 * numpy.count_nonzero(labels == label) * voxel, tissue
