"""The reference body through the pamtk package: vtkReferenceBodySource in a pipeline, tissue
names, landmarks, and its mesh by vtkLabelImageTetrahedralMesher at a coarse spacing."""
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from pamtk import meshing
from pamtk.pamtkFilters import vtkLabelImageTetrahedralMesher, vtkReferenceBodySource


def test_body_labels_names_and_landmarks(tmp_path):
    source = vtkReferenceBodySource()
    source.SetSpacing(6.0)
    writer = vtkXMLImageDataWriter()
    writer.SetInputConnection(source.GetOutputPort())
    writer.SetFileName(str(tmp_path / "body.vti"))
    assert writer.Write() == 1
    image = source.GetOutput()
    names = image.GetFieldData().GetAbstractArray("TissueNames")
    assert names.GetValue(2) == "Muscle" and names.GetValue(8) == "Lung (Inflated)"
    volumes = meshing.voxel_volumes(image)
    assert set(volumes) == set(range(1, 19))
    landmarks = source.GetOutputDataObject(1)
    which = landmarks.GetPointData().GetAbstractArray("Name")
    found = {which.GetValue(i): landmarks.GetPoint(i) for i in range(landmarks.GetNumberOfPoints())}
    assert found["RightHand"][0] < 0 < found["LeftHand"][0]
    assert found["Vertex"][2] > found["Navel"][2] > found["RightFoot"][2]


def test_body_meshes_with_its_materials():
    source = vtkReferenceBodySource()
    source.SetSpacing(6.0)
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputConnection(source.GetOutputPort())
    mesher.SetDefaultCellSize(30.0)
    mesher.PerturbOff()  # volumes are checked, not angles: no optimizer time limit needed
    mesher.Update()
    grid = mesher.GetOutput()
    assert grid.GetFieldData().GetAbstractArray("TissueNames") is not None
    materials = meshing.material_volumes(grid)
    assert sorted(materials) == list(range(1, 19))
    # The organs keep their volume; at 6 mm voxels the layers thinner than two voxels (fat,
    # cortical bone, CSF, vessels) do not yet (issue 4: finer voxels or facets for them).
    voxels = meshing.voxel_volumes(source.GetOutput())
    for label in (8, 9, 11, 13, 14, 15):  # lungs, heart, liver, stomach, small intestine, colon
        assert abs(materials[label] / voxels[label] - 1.0) < 0.05, (label, materials[label], voxels[label])
