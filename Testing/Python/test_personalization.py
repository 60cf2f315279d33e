"""vtkPiecewiseAffineImageWarp and vtkAnthropometricScaling through the pamtk package: known
answers (identity, one affine map against vtkImageReslice, scikit-image's piecewise affine warp,
untangling), the control point readers (CSV, 3D Slicer .mrk.json), scaling heights, errors."""
import json

import numpy
import pytest
from vtkmodules.util.vtkConstants import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersHybrid import vtkGridTransform
from vtkmodules.vtkImagingCore import vtkImageReslice
from vtkmodules.util import numpy_support

from pamtk import personalization
from pamtk.pamtkFilters import vtkAnthropometricScaling, vtkPiecewiseAffineImageWarp, vtkReferenceBodySource


def labels_of(image):
    nx, ny, nz = image.GetDimensions()
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)


def image_from(array, spacing=1.0, origin=(0.0, 0.0, 0.0)):
    image = vtkImageData()
    nz, ny, nx = array.shape
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(spacing, spacing, spacing)
    image.SetOrigin(*origin)
    values = numpy_support.numpy_to_vtk(array.ravel(), deep=True, array_type=VTK_UNSIGNED_CHAR)
    values.SetName("labels")
    image.GetPointData().SetScalars(values)
    return image


def warp(image, planes, **settings):
    w = vtkPiecewiseAffineImageWarp()
    w.SetInputData(image)
    w.SetInputData(1, personalization.control_points(planes))
    for name, value in settings.items():
        getattr(w, "Set" + name)(value)
    ok = w.GetExecutive().Update()
    return w, ok


@pytest.fixture(scope="module")
def body():
    source = vtkReferenceBodySource()
    source.SetSpacing(4.0)
    source.Update()
    return source.GetOutput()


def test_identical_points_reproduce_the_input(body):
    planes = personalization.example_patient_planes(body)
    for p in planes:
        p["patient"] = list(p["reference"])
    w, ok = warp(body, planes)
    assert ok
    assert numpy.array_equal(labels_of(w.GetOutput()), labels_of(body))


def resliced(image, transform):
    """vtkImageReslice of an image through a transform (output point -> input point), nearest
    neighbour, on the image's own grid."""
    reslice = vtkImageReslice()
    reslice.SetInputData(image)
    reslice.SetResliceTransform(transform)
    reslice.SetInterpolationModeToNearestNeighbor()
    reslice.SetOutputSpacing(image.GetSpacing())
    reslice.SetOutputOrigin(image.GetOrigin())
    reslice.SetOutputExtent(image.GetExtent())
    reslice.Update()
    return reslice.GetOutput()


def test_one_affine_map_equals_vtkImageReslice(body):
    # Every point of every plane moved by x' = A x + b (in-plane): inside the points' hull the
    # warp is vtkImageReslice with that transform's inverse (nearest), except on exact ties.
    A, b = numpy.array([[1.08, 0.05], [-0.03, 0.95]]), numpy.array([4.0, -6.0])
    planes = personalization.example_patient_planes(body)
    for p in planes:
        p["patient"] = [tuple(A @ numpy.array(r) + b) for r in p["reference"]]
    w, ok = warp(body, planes)
    assert ok
    transform = vtkTransform()
    matrix = numpy.eye(4)
    matrix[:2, :2], matrix[:2, 3] = A, b
    transform.SetMatrix(matrix.ravel())
    transform.Inverse()  # reslice: output point -> input point
    ours, theirs = labels_of(w.GetOutput()), labels_of(resliced(body, transform))
    # Compare between the outer planes, inside each slice's patient hull (the hull of the
    # middle plane's outline shrunk by 2 voxels, inside every plane's hull here).
    from matplotlib.path import Path
    nx, ny, nz = body.GetDimensions()
    ox, oy, oz = body.GetOrigin()
    h = body.GetSpacing()[0]
    xs, ys = numpy.meshgrid(ox + h * numpy.arange(nx), oy + h * numpy.arange(ny))
    pts = numpy.column_stack([xs.ravel(), ys.ravel()])
    inside = numpy.ones(len(pts), bool)
    for p in planes:
        hull = Path(numpy.array(p["patient"][1:]))
        inside &= hull.contains_points(pts, radius=-2 * h)
    inside = inside.reshape(ny, nx)
    k0 = int(round((planes[0]["patient_z"] - oz) / h))
    k1 = int(round((planes[-1]["patient_z"] - oz) / h))
    same = total = 0
    for k in range(k0, k1 + 1):
        same += int((ours[k][inside] == theirs[k][inside]).sum())
        total += int(inside.sum())
    print("measured: %d of %d voxels equal to vtkImageReslice (%.4f%%)" % (same, total, 100.0 * same / total))
    assert total > 10000
    assert same / total > 0.999


def test_against_scikit_image_piecewise_affine(body):
    skimage_transform = pytest.importorskip("skimage.transform")
    from matplotlib.path import Path

    # One axial slice (the trunk, 1 mm pixels) as a 2D image in pixel units; 20 points on a
    # jittered grid over the body inside 14 on an ellipse (a hull without slivers), moved by a
    # smooth field: no triangle folds (checked below), so both warps are the same map.
    source = vtkReferenceBodySource()
    source.SetSpacing(1.0)
    source.Update()
    labels = labels_of(source.GetOutput())
    slice2d = labels[int(0.62 * labels.shape[0])]
    rng = numpy.random.default_rng(7)
    ny, nx = slice2d.shape
    js, is_ = numpy.nonzero(slice2d)
    cx, cy = 0.5 * (is_.min() + is_.max()), 0.5 * (js.min() + js.max())
    ax, ay = 0.5 * (is_.max() - is_.min()) - 5, 0.5 * (js.max() - js.min()) - 5
    gx, gy = numpy.meshgrid(numpy.linspace(-0.6, 0.6, 5), numpy.linspace(-0.55, 0.55, 4))
    inner = numpy.column_stack([cx + ax * gx.ravel(), cy + ay * gy.ravel()]) + rng.uniform(-3.0, 3.0, (20, 2))
    angles = 2 * numpy.pi * numpy.arange(14) / 14
    reference = numpy.vstack([inner, numpy.column_stack([cx + ax * numpy.cos(angles), cy + ay * numpy.sin(angles)])])
    patient = reference + numpy.column_stack([8.0 * numpy.sin((reference[:, 1] - cy) / 60.0),
                                              6.0 * numpy.cos((reference[:, 0] - cx) / 80.0)])
    tform = skimage_transform.PiecewiseAffineTransform()
    assert tform.estimate(patient, reference)  # output (patient) -> input (reference)
    theirs = skimage_transform.warp(slice2d, tform, order=0, preserve_range=True).astype(numpy.uint8)
    image = image_from(slice2d[numpy.newaxis].copy())
    planes = [{"patient_z": 0.0, "reference_z": 0.0, "patient": [tuple(p) for p in patient],
               "reference": [tuple(r) for r in reference]}]
    w, ok = warp(image, planes)
    assert ok
    ours = labels_of(w.GetOutput())[0]
    xs, ys = numpy.meshgrid(numpy.arange(nx), numpy.arange(ny))
    from scipy.spatial import Delaunay
    hull = Delaunay(patient)
    inside = (hull.find_simplex(numpy.column_stack([xs.ravel(), ys.ravel()])) >= 0).reshape(ny, nx)
    agreement = (ours[inside] == theirs[inside]).mean()
    print("measured: %.4f%% of %d pixels in the hull equal to scikit-image's warp" % (100 * agreement, inside.sum()))
    assert inside.sum() > 1000
    assert agreement >= 0.999
    assert w.GetOutput().GetFieldData().GetArray("InvertedTrianglesBefore").GetValue(0) == 0
    # Outside the hull scikit-image has nothing (0); the frame anchors keep the body there.
    assert (ours[~inside] > 0).sum() > (theirs[~inside] > 0).sum()
    del Path


def test_a_tangled_plane_is_untangled_and_reported(body):
    planes = personalization.example_patient_planes(body)
    p = planes[1]
    # Push one outline point across its neighbour (patient order swapped, reference kept).
    p["patient"][3], p["patient"][4] = p["patient"][4], p["patient"][3]
    w, ok = warp(body, planes)
    assert ok
    fd = w.GetOutput().GetFieldData()
    assert fd.GetArray("InvertedTrianglesBefore").GetValue(1) > 0
    assert fd.GetArray("InvertedTrianglesAfter").GetValue(1) == 0
    assert fd.GetArray("AuxiliaryPoints").GetValue(1) > 0
    assert fd.GetArray("MinimumDetJ").GetValue(1) > 0
    triangulations = w.GetOutputDataObject(2)
    det = numpy_support.vtk_to_numpy(triangulations.GetCellData().GetArray("DetJ"))
    assert det.min() > 0
    # Only the input's labels.
    assert set(numpy.unique(labels_of(w.GetOutput()))) <= set(numpy.unique(labels_of(body)))


def in_plane_displacement(w, body):
    nx, ny, nz = body.GetDimensions()
    field = w.GetOutputDataObject(1).GetPointData().GetArray("Displacement")
    return numpy_support.vtk_to_numpy(field).reshape(nz, ny, nx, 3)[..., :2]


def test_a_folding_blend_between_planes_is_repaired(body):
    """Planes 0 and 2 as drawn, plane 1 with two outline points swapped: each plane's map is
    fold-free after untangling, their linear blend is not; the repaired blend is, it changes
    only near the fold, and as smoothly along z as the linear blend elsewhere."""
    planes = personalization.example_patient_planes(body)
    p = planes[1]
    p["patient"][3], p["patient"][4] = p["patient"][4], p["patient"][3]
    plain, ok = warp(body, planes, RepairBlend=False, ProduceDisplacementField=True)
    assert ok
    fd = plain.GetOutput().GetFieldData()
    assert fd.GetArray("FoldedVoxels").GetValue(0) > 0
    assert fd.GetArray("MinimumJacobian3D").GetValue(0) < 0
    assert fd.GetArray("FoldedBlendSlices").GetValue(0) > 0
    assert fd.GetArray("RepairedSlices").GetValue(0) == 0
    fixed, ok = warp(body, planes, ProduceDisplacementField=True)
    assert ok
    fd2 = fixed.GetOutput().GetFieldData()
    print("measured: linear blend %d folded voxels (min det J %.3f) on %d slices; repaired: %d "
          "(min det J %.4f), %d slices repaired" % (
              fd.GetArray("FoldedVoxels").GetValue(0), fd.GetArray("MinimumJacobian3D").GetValue(0),
              fd.GetArray("FoldedBlendSlices").GetValue(0), fd2.GetArray("FoldedVoxels").GetValue(0),
              fd2.GetArray("MinimumJacobian3D").GetValue(0), fd2.GetArray("RepairedSlices").GetValue(0)))
    assert fd2.GetArray("FoldedVoxels").GetValue(0) == 0
    assert fd2.GetArray("MinimumJacobian3D").GetValue(0) > 0
    assert fd2.GetArray("LinearBlendMinimumDetJ").GetValue(0) == fd.GetArray("LinearBlendMinimumDetJ").GetValue(0) < 0
    assert fd2.GetArray("RepairedSlices").GetValue(0) >= fd.GetArray("FoldedBlendSlices").GetValue(0)
    d0, d1 = in_plane_displacement(plain, body), in_plane_displacement(fixed, body)
    moved = numpy.linalg.norm(d1 - d0, axis=-1) > 1e-9
    # Local: the planes' own slices keep their maps, and most voxels between planes the blend.
    z = body.GetOrigin()[2] + body.GetSpacing()[2] * numpy.arange(body.GetDimensions()[2])
    for q in planes:
        assert not moved[numpy.argmin(abs(z - q["patient_z"]))].any()
    # ... and the voxels that moved by over 1 mm lie within two point spacings of the swapped
    # points (the repair region's large outer triangles carry smaller changes further).
    o, h = body.GetOrigin(), body.GetSpacing()
    change = numpy.linalg.norm(d1 - d0, axis=-1)
    ks, js, is_ = numpy.nonzero(change > 1.0)
    xy = numpy.column_stack([o[0] + h[0] * is_, o[1] + h[1] * js])
    swapped = numpy.array([p["patient"][3], p["patient"][4]])
    near = numpy.min([numpy.linalg.norm(xy - s, axis=1) for s in swapped], axis=0)
    spacing = numpy.linalg.norm(swapped[0] - swapped[1])
    print("measured: %.2f%% of the voxels moved, up to %.1f mm; those over 1 mm within %.0f mm of the "
          "swapped points (%.0f mm apart)" % (100 * moved.mean(), change.max(), near.max(), spacing))
    assert near.max() < 2 * spacing
    # Smooth along z: no step between slices larger than twice the linear blend's largest.
    step0 = numpy.abs(numpy.diff(d0, axis=0)).max()
    step1 = numpy.abs(numpy.diff(d1, axis=0)).max()
    print("measured: largest in-plane step between slices %.2f mm (linear blend %.2f mm)" % (step1, step0))
    assert step1 < 2 * step0
    assert set(numpy.unique(labels_of(fixed.GetOutput()))) <= set(numpy.unique(labels_of(body)))


def test_impossible_and_bad_input_are_errors(body):
    planes = personalization.example_patient_planes(body)
    bad = [dict(p) for p in planes]
    bad[0] = dict(bad[0], patient=list(bad[0]["patient"]))
    bad[0]["patient"][2] = bad[0]["patient"][1]  # two control points at one patient position
    w, ok = warp(body, bad)
    assert not ok
    wrong_order = [dict(p) for p in planes]
    wrong_order[0] = dict(wrong_order[0], reference_z=planes[2]["reference_z"] + 10.0)
    assert not warp(body, wrong_order)[1]
    with pytest.raises(ValueError):
        personalization.control_points([dict(planes[0], reference=planes[0]["reference"][:-1])])
    empty = vtkPiecewiseAffineImageWarp()
    empty.SetInputData(vtkImageData())
    empty.SetInputData(1, personalization.control_points(planes))
    assert not empty.GetExecutive().Update()


def test_displacement_field_drives_vtkGridTransform(body):
    planes = personalization.example_patient_planes(body)
    w, ok = warp(body, planes, ProduceDisplacementField=True)
    assert ok
    field = w.GetOutputDataObject(1)
    grid = vtkGridTransform()
    grid.SetDisplacementGridData(field)
    grid.SetInterpolationModeToLinear()
    agreement = (labels_of(resliced(body, grid)) == labels_of(w.GetOutput())).mean()
    print("measured: vtkImageReslice through vtkGridTransform agrees on %.4f%% of voxels" % (100 * agreement))
    assert agreement > 0.999


def test_control_point_readers(tmp_path, body):
    planes = personalization.example_patient_planes(body)
    path = tmp_path / "planes.csv"
    personalization.write_control_points_csv(planes, str(path))
    back = personalization.read_control_points(str(path))
    assert len(back) == 3 and back[1]["patient"] == pytest.approx(planes[1]["patient"])
    # 3D Slicer markups: the patient file in RAS, the reference in LPS, labels shuffled.
    def markups(points, system):
        sign = -1.0 if system == "RAS" else 1.0
        return {"markups": [{"type": "Fiducial", "coordinateSystem": system, "controlPoints": [
            {"label": label, "position": [sign * x, sign * y, z]} for label, (x, y, z) in points]}]}
    patient, reference = [], []
    for k, p in enumerate(planes):
        for n, ((px, py), (rx, ry)) in enumerate(zip(p["patient"], p["reference"])):
            patient.append(("P%d-%d" % (k, n), (px, py, p["patient_z"])))
            reference.append(("P%d-%d" % (k, n), (rx, ry, p["reference_z"])))
    (tmp_path / "patient.mrk.json").write_text(json.dumps(markups(patient[::-1], "RAS")))
    (tmp_path / "reference.mrk.json").write_text(json.dumps(markups(reference, "LPS")))
    slicer = personalization.read_control_points(str(tmp_path / "patient.mrk.json"), str(tmp_path / "reference.mrk.json"))
    assert len(slicer) == 3
    w1, _ = warp(body, planes)
    w2, _ = warp(body, slicer)
    assert numpy.array_equal(labels_of(w1.GetOutput()), labels_of(w2.GetOutput()))
    (tmp_path / "unpaired.mrk.json").write_text(json.dumps(markups(reference[:-1], "LPS")))
    with pytest.raises(ValueError, match="partner"):
        personalization.read_control_points(str(tmp_path / "patient.mrk.json"), str(tmp_path / "unpaired.mrk.json"))
    # The shipped example points load and warp the default body.
    assert len(personalization.read_control_points(personalization.shipped_control_points())) == 3


def test_anthropometric_scaling_heights_and_widths(body):
    heights = (72.0, 440.0, 420.0, 150.0, 330.0, 118.0, 240.0)
    scaling = vtkAnthropometricScaling()
    scaling.SetInputData(body)
    for h, f in zip(heights, (1.0, 1.0, 1.1, 1.15, 1.05, 1.0, 1.0)):
        scaling.AddPatientPart(h, f, f)
    scaling.Update()
    out = scaling.GetOutput()
    labels = labels_of(out)
    rows = numpy.nonzero(labels.reshape(labels.shape[0], -1).any(axis=1))[0]
    height = (rows[-1] - rows[0] + 1) * out.GetSpacing()[2]
    print("measured: scaled body height %.1f mm, sum of part heights %.1f mm" % (height, sum(heights)))
    assert abs(height - sum(heights)) <= out.GetSpacing()[2]
    assert numpy.all(numpy.diff(rows) == 1), "a gap between parts"
    assert set(numpy.unique(labels)) <= set(numpy.unique(labels_of(body)))
    borders = out.GetFieldData().GetArray("PatientBorders")
    assert borders.GetNumberOfTuples() == 8
    assert borders.GetValue(7) - borders.GetValue(0) == pytest.approx(sum(heights))
    # Bad input: six patient parts of seven.
    scaling.RemoveAllPatientParts()
    for h in heights[:6]:
        scaling.AddPatientPart(h, 1.0, 1.0)
    assert not scaling.GetExecutive().Update()
