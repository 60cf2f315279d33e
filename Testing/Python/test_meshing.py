"""Body meshing through the pamtk package: vtkLabelImageTetrahedralMesher in a VTK pipeline,
volumes per material against the voxels, the readers, errors."""
import os

import pytest
from vtkmodules.util.vtkConstants import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData, vtkTable
from vtkmodules.vtkIOImage import vtkMetaImageWriter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from pamtk import meshing
from pamtk.pamtkFilters import vtkLabelImageTetrahedralMesher


def nested_boxes():
    """A 40 x 30 x 20 mm box (label 1) holding a 20 x 14 x 10 mm box (label 3), 1 mm voxels."""
    image = vtkImageData()
    image.SetDimensions(46, 36, 26)
    image.SetOrigin(-22.5, -17.5, -12.5)
    image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    labels = image.GetPointData().GetScalars()
    for p in range(image.GetNumberOfPoints()):
        x, y, z = image.GetPoint(p)
        inner = abs(x) < 10 and abs(y) < 7 and abs(z) < 5
        outer = abs(x) < 20 and abs(y) < 15 and abs(z) < 10
        labels.SetValue(p, 3 if inner else (1 if outer else 0))
    return image


def test_mesher_in_a_pipeline_keeps_material_volumes(tmp_path):
    image = nested_boxes()
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(image)
    mesher.SetFacetDistance(0.3)
    mesher.SetFacetSize(2.0)
    mesher.SetDefaultCellSize(3.0)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputConnection(mesher.GetOutputPort())
    writer.SetFileName(str(tmp_path / "boxes.vtu"))
    assert writer.Write() == 1
    grid = mesher.GetOutput()
    meshed, voxels = meshing.material_volumes(grid), meshing.voxel_volumes(image)
    assert set(meshed) == {1, 3}
    for label, volume in voxels.items():
        assert abs(meshed[label] / volume - 1.0) < 0.03, (label, meshed[label], volume)


def test_small_components_absorbed_and_component_seeding():
    """Specks (single voxels of label 2 inside label 1, two voxels of label 3 touching only by a
    corner in the background: one component) go to the label around them; seeding per component (faces, edges, corners)
    meshes the boxes to the same volumes."""
    image = nested_boxes()
    labels = image.GetPointData().GetScalars()
    specks = [((-15.5, 0.5, 0.5), 2), ((15.5, -10.5, 5.5), 2), ((-21.5, -16.5, -11.5), 3),
              ((-20.5, -15.5, -10.5), 3)]
    for point, label in specks:
        labels.SetValue(image.FindPoint(point), label)
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(image)
    mesher.SetFacetDistance(0.3)
    mesher.SetFacetSize(2.0)
    mesher.SetDefaultCellSize(3.0)
    mesher.SetMinimumComponentSize(3)
    mesher.SetSeedingToComponents()
    mesher.Update()
    grid = mesher.GetOutput()
    field = grid.GetFieldData()
    assert field.GetArray("AbsorbedComponents").GetValue(0) == 3
    assert field.GetArray("AbsorbedVoxels").GetValue(0) == 4
    meshed, voxels = meshing.material_volumes(grid), meshing.voxel_volumes(nested_boxes())
    assert set(meshed) == {1, 3}
    for label, volume in voxels.items():
        assert abs(meshed[label] / volume - 1.0) < 0.03, (label, meshed[label], volume)


def interface_faces(grid, label):
    """The number of faces of material `label`'s tets not shared with another of its tets."""
    material = grid.GetCellData().GetArray("Material")
    count = {}
    for c in range(grid.GetNumberOfCells()):
        if material.GetValue(c) != label:
            continue
        ids = grid.GetCell(c).GetPointIds()
        v = [ids.GetId(i) for i in range(4)]
        for skip in range(4):
            face = tuple(sorted(v[i] for i in range(4) if i != skip))
            count[face] = count.get(face, 0) + 1
    return sum(1 for n in count.values() if n == 1)


def size_table(rows):
    """A vtkTable of (Label, CellSize, FacetSize, FacetDistance) rows."""
    table = vtkTable()
    for k, name in enumerate(("Label", "CellSize", "FacetSize", "FacetDistance")):
        column = vtkIntArray() if k == 0 else vtkDoubleArray()
        column.SetName(name)
        for row in rows:
            column.InsertNextValue(row[k])
        table.AddColumn(column)
    return table


def test_per_material_facet_size_from_the_table():
    image = nested_boxes()
    grids = []
    for inner_facet in (0.0, 1.0):  # 0: the global FacetSize for that label
        mesher = vtkLabelImageTetrahedralMesher()
        mesher.SetInputData(image)
        mesher.SetInputDataObject(1, size_table([(1, 3.0, 0.0, 0.0), (3, 3.0, inner_facet, 0.0)]))
        mesher.SetFacetSize(3.0)
        # No perturb (the box's corners keep it busy for long) and no wall-clock limit: the
        # facets checked here come from the refinement, the same on any machine.
        mesher.PerturbOff()
        mesher.Update()
        grids.append(mesher.GetOutput())
    coarse, fine = interface_faces(grids[0], 3), interface_faces(grids[1], 3)
    assert fine > 3 * coarse, (coarse, fine)


def test_box_edge_protection_and_parallel_mode():
    """Two labels filling the image (each cut by the box): protected, each is exactly half the
    box of voxel centres; the parallel mode meshes it too."""
    image = vtkImageData()
    image.SetDimensions(20, 16, 12)
    image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    labels = image.GetPointData().GetScalars()
    for p in range(image.GetNumberOfPoints()):
        labels.SetValue(p, 1 if image.GetPoint(p)[0] < 9.5 else 2)
    half = 0.5 * 19 * 15 * 11
    for parallel in (False, True):
        mesher = vtkLabelImageTetrahedralMesher()
        mesher.SetInputData(image)
        mesher.ProtectBoxEdgesOn()
        mesher.SetFeatureEdgeSize(2.0)
        mesher.SetParallel(parallel)
        mesher.Update()
        meshed = meshing.material_volumes(mesher.GetOutput())
        for label in (1, 2):
            assert abs(meshed[label] / half - 1.0) < 0.005, (parallel, label, meshed[label], half)


def test_parallel_meshing_without_improvement_warns_of_its_slivers():
    """Parallel meshing runs no exuder (CGAL 5.5's parallel exuder can fail to end): with the
    improvement off, the filter warns that the mesh keeps Mesh_3's slivers; with it on, not."""
    for improve in (True, False):
        mesher = vtkLabelImageTetrahedralMesher()
        mesher.SetInputData(nested_boxes())
        mesher.ParallelOn()
        mesher.SetImprove(improve)
        warnings = []
        # The observer takes the warning (nothing printed); warnings must be on for it to fire.
        mesher.AddObserver("WarningEvent", lambda obj, event: warnings.append(event))
        shown = mesher.GetGlobalWarningDisplay()
        mesher.GlobalWarningDisplayOn()
        try:
            assert mesher.GetExecutive().Update() == 1
        finally:
            mesher.SetGlobalWarningDisplay(shown)
        assert mesher.GetOutput().GetNumberOfCells() > 0
        assert len(warnings) == (0 if improve else 1), (improve, warnings)


def test_readers_by_extension(tmp_path):
    image = nested_boxes()
    path = str(tmp_path / "boxes.mha")
    writer = vtkMetaImageWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.SetCompression(False)
    writer.Write()
    read = meshing.read_label_image(path)
    assert read.GetDimensions() == image.GetDimensions()
    assert meshing.voxel_volumes(read) == meshing.voxel_volumes(image)
    with pytest.raises(ValueError):
        meshing.read_label_image(str(tmp_path / "labels.xyz"))
    with pytest.raises(ValueError):
        meshing.read_label_image(str(tmp_path / "missing.nii.gz"))


def test_non_integer_labels_are_an_error():
    image = nested_boxes()
    values = vtkFloatArray()
    values.SetNumberOfTuples(image.GetNumberOfPoints())
    values.Fill(0.5)
    image.GetPointData().SetScalars(values)
    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(image)
    mesher.GlobalWarningDisplayOff()
    assert mesher.GetExecutive().Update() == 0


def test_skin_layer_in_a_pipeline():
    from pamtk.pamtkFilters import vtkSurfaceLayerExtrusion

    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(nested_boxes())
    mesher.SetDefaultCellSize(4.0)
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.SetThickness(1.0)
    skin.SetNumberOfSubLayers(2)
    skin.Update()
    grid = skin.GetOutput()
    layers = grid.GetCellData().GetArray("LayerId")
    assert set(int(layers.GetValue(c)) for c in range(grid.GetNumberOfCells())) == {-1, 0, 1}
    volumes = meshing.material_volumes(grid)
    assert min(volumes.values()) > 0 and 4 in volumes  # the skin: one above the largest label (3)
    assert meshing.tet_quality(grid, "Volume").GetRange()[0] > 0.0


def test_layer_quality_step_raises_the_smallest_angle():
    from pamtk.pamtkFilters import vtkSurfaceLayerExtrusion

    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(nested_boxes())
    mesher.SetDefaultCellSize(4.0)
    smallest = {}
    for sweeps in (0, 5):
        skin = vtkSurfaceLayerExtrusion()
        skin.SetInputConnection(mesher.GetOutputPort())
        skin.SetThickness(0.5)
        skin.SetQualitySweeps(sweeps)
        skin.SetQualityTarget(10.0)
        skin.Update()
        grid = skin.GetOutput()
        fields = grid.GetFieldData()
        before = fields.GetArray("SmallestLayerDihedralBefore").GetValue(0)
        after = fields.GetArray("SmallestLayerDihedralAfter").GetValue(0)
        angles = meshing.tet_quality(grid)
        layers = grid.GetCellData().GetArray("LayerId")
        layer_min = min(angles.GetValue(c) for c in range(grid.GetNumberOfCells()) if layers.GetValue(c) >= 0)
        assert abs(layer_min - after) < 1e-6 * max(1.0, after), (layer_min, after)  # the report is the mesh's
        assert meshing.tet_quality(grid, "Volume").GetRange()[0] > 0.0
        smallest[sweeps] = (before, after, fields.GetArray("ImprovedVertices").GetValue(0))
    assert smallest[0][0] == smallest[0][1] and smallest[0][2] == 0  # off: nothing moves
    assert smallest[5][0] == smallest[0][0]
    assert smallest[5][1] > smallest[5][0] and smallest[5][2] > 0, smallest


def test_electrodes_on_the_skin():
    from pamtk.pamtkFilters import vtkSurfaceLayerExtrusion

    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(nested_boxes())
    mesher.SetDefaultCellSize(4.0)
    mesher.SetFacetSize(2.0)
    skin = vtkSurfaceLayerExtrusion()
    skin.SetInputConnection(mesher.GetOutputPort())
    skin.AddElectrode(0.0, 0.0, 11.0, 5.0)   # on the top face of the outer box (z = 10)
    skin.AddElectrode(0.0, 0.0, -11.0, 5.0)  # and the bottom one
    skin.Update()
    grid = skin.GetOutput()
    ids = grid.GetCellData().GetArray("ElectrodeId")
    assert set(int(ids.GetValue(c)) for c in range(grid.GetNumberOfCells())) == {-1, 0, 1}
    areas = grid.GetFieldData().GetArray("ElectrodeArea")
    for e in range(2):  # a disc on a plane face: pi r^2 within 10% on this coarse mesh
        assert abs(areas.GetValue(e) / (3.14159265 * 25.0) - 1.0) < 0.1, areas.GetValue(e)

    # A polygon electrode (input 1): a 16 x 10 mm rectangle on the box's side face x = 20.
    outline = vtkPolyData()
    corners = vtkPoints()
    for y, z in ((-8, -5), (8, -5), (8, 5), (-8, 5)):
        corners.InsertNextPoint(20.5, y, z)
    polygons = vtkCellArray()
    polygons.InsertNextCell(4)
    for i in range(4):
        polygons.InsertCellPoint(i)
    outline.SetPoints(corners)
    outline.SetPolys(polygons)
    skin.SetInputData(1, outline)
    skin.Update()
    areas = skin.GetOutput().GetFieldData().GetArray("ElectrodeArea")
    assert areas.GetNumberOfTuples() == 3
    assert abs(areas.GetValue(2) / 160.0 - 1.0) < 0.2, areas.GetValue(2)


def test_refinement_spheres_make_electrode_patches_match_their_discs():
    from pamtk.pamtkFilters import vtkSurfaceLayerExtrusion

    ratios = {}
    for refine in (False, True):  # coarse 4 mm facets, refined to 0.5 mm around the electrodes
        mesher = vtkLabelImageTetrahedralMesher()
        mesher.SetInputData(nested_boxes())
        mesher.SetDefaultCellSize(4.0)
        mesher.SetFacetSize(4.0)
        skin = vtkSurfaceLayerExtrusion()
        skin.SetInputConnection(mesher.GetOutputPort())
        for z in (10.0, -10.0):
            if refine:
                mesher.AddRefinementSphere(0.0, 0.0, z, 8.0, 0.5)
            skin.AddElectrode(0.0, 0.0, 1.1 * z, 5.0)
        skin.Update()
        areas = skin.GetOutput().GetFieldData().GetArray("ElectrodeArea")
        ratios[refine] = [areas.GetValue(e) / (3.14159265 * 25.0) for e in range(2)]
    assert mesher.GetNumberOfRefinementSpheres() == 2
    assert max(abs(r - 1.0) for r in ratios[False]) > 0.1, ratios  # whole 4 mm faces: off by > 10%
    assert max(abs(r - 1.0) for r in ratios[True]) < 0.02, ratios


def test_sliver_removal_keeps_volumes_and_conformity():
    """vtkLabelImageTetrahedralMesher's Improve (on by default) against the same mesh without it:
    fewer tets under 15 deg, the smallest dihedral angle no lower, each material's volume kept
    (surface flips move interfaces by slivers' thickness only), still conformal."""
    from pamtk.pamtkFilters import vtkTetrahedralMeshQuality

    reports = {}
    for improve in (False, True):
        mesher = vtkLabelImageTetrahedralMesher()
        mesher.SetInputData(nested_boxes())
        mesher.SetDefaultCellSize(4.0)
        mesher.SetPerturb(False)  # Mesh_3's own sliver removal off: slivers to work on
        mesher.SetExude(False)
        mesher.SetImprove(improve)
        report = vtkTetrahedralMeshQuality()
        report.SetInputConnection(mesher.GetOutputPort())
        report.Update()
        summary = report.GetOutputDataObject(1)
        col = summary.GetColumnByName
        rows = range(summary.GetNumberOfRows())
        reports[improve] = dict(
            under15=sum(col("TetsUnder15Deg").GetValue(r) for r in rows),
            smallest=min(col("MinDihedralAngle").GetValue(r) for r in rows),
            volume={int(col("Material").GetValue(r)): col("Volume").GetValue(r) for r in rows},
            conformal=summary.GetFieldData().GetArray("Conformal").GetValue(0),
            counts=mesher.GetOutput().GetFieldData().GetArray("TetsUnderTarget"))
    before, after = reports[False], reports[True]
    print("measured: tets under 15 deg %d -> %d, smallest dihedral %.2f -> %.2f deg"
          % (before["under15"], after["under15"], before["smallest"], after["smallest"]))
    assert before["counts"] is None  # no improvement, no counts
    assert after["counts"].GetComponent(0, 0) > after["counts"].GetComponent(0, 1)
    assert before["under15"] > 0 and after["under15"] < before["under15"] / 2
    assert after["smallest"] >= before["smallest"]
    assert after["conformal"] == 1
    for material, volume in before["volume"].items():
        assert abs(after["volume"][material] / volume - 1.0) < 1e-3, material


def test_quality_report_per_material():
    from pamtk.pamtkFilters import vtkTetrahedralMeshQuality

    mesher = vtkLabelImageTetrahedralMesher()
    mesher.SetInputData(nested_boxes())
    mesher.SetDefaultCellSize(4.0)
    report = vtkTetrahedralMeshQuality()
    report.SetInputConnection(mesher.GetOutputPort())
    report.Update()
    summary = report.GetOutputDataObject(1)
    rows = {int(summary.GetColumnByName("Material").GetValue(r)): r for r in range(summary.GetNumberOfRows())}
    assert set(rows) == {1, 3}
    tets = sum(summary.GetColumnByName("Tets").GetValue(r) for r in rows.values())
    assert tets == mesher.GetOutput().GetNumberOfCells()
    assert all(summary.GetColumnByName("Inverted").GetValue(r) == 0 for r in rows.values())
    assert min(summary.GetColumnByName("MinDihedralAngle").GetValue(r) for r in rows.values()) >= 10.0
    histogram = report.GetOutputDataObject(2)
    for name in ("All", "MaxDihedral_All"):
        counts = histogram.GetColumnByName(name)
        assert sum(counts.GetValue(b) for b in range(counts.GetNumberOfTuples())) == tets
    # Mesh_3's output is conformal: every interior face in two tets, the boundary closed.
    fields = summary.GetFieldData()
    assert fields.GetArray("Conformal").GetValue(0) == 1
    assert fields.GetArray("OverSharedFaces").GetValue(0) == 0
    assert fields.GetArray("HangingVertices").GetValue(0) == 0
    assert fields.GetArray("InterfaceFaces").GetValue(0) > 0  # the two boxes meet
    # 4 faces a tet, boundary faces once and interior faces twice.
    assert 4 * tets == fields.GetArray("BoundaryFaces").GetValue(0) + 2 * fields.GetArray("InteriorFaces").GetValue(0)
    under = [summary.GetColumnByName("TetsUnder%dDeg" % d) for d in (5, 10, 15)]
    assert all(u.GetValue(r) == 0 for u in under[:2] for r in rows.values())  # smallest >= 10 deg


def test_liver_inr_with_a_tissue_table(tmp_path):
    data = os.environ.get("PAMTK_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "Data"))
    table = tmp_path / "liver_tissues.tsv"
    table.write_text("# label, tissue\n84\tBlood\n85\tBlood\n127\tGall Bladder\n255\tLiver\n")
    image = meshing.read_label_image(os.path.join(data, "images", "liver.inr.gz"), str(table))
    assert image.GetDimensions() == (438, 353, 165)
    names = image.GetFieldData().GetAbstractArray("TissueNames")
    assert names.GetValue(255) == "Liver" and names.GetValue(0) == "Background"
    with pytest.raises(ValueError):
        meshing.read_label_image(os.path.join(data, "images", "liver.inr.gz"), {255: "Liver"})
