"""Speed of vtkPiecewiseAffineImageWarp (the issue's benchmark).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/personalization_warp.py \\
        [NX NY NZ] [--no-skimage]

1. A NX x NY x NZ label volume (default 512 x 512 x 500, uint8, 1 mm) with 30 control points
   on each of 3 planes: wall time of the warp (whole filter, 2 cores via TBB) per slice, and of
   scikit-image's PiecewiseAffineTransform + warp (order 0) on one 512^2 slice with the same
   points, for the ratio.
2. Untangling: a 100-point plane (10 x 10 grid) with patient points pushed across their
   neighbours so that about 20 reference triangles fold: the time of the filter on a one-slice
   image (triangulation, untangling, sampling), folded triangles before and after.
3. A folding blend: the volume of 1 with two neighbouring outline points of the middle plane
   swapped (its map untangled, the blends with both neighbours fold): the warp with RepairBlend
   off and on, folded voxels and repaired slices.
"""
import resource
import sys
import time

import numpy
from vtkmodules.util.vtkConstants import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util import numpy_support

from pamtk import personalization
from pamtk.pamtkFilters import vtkPiecewiseAffineImageWarp


def labels_volume(nx, ny, nz):
    y, x = numpy.mgrid[0:ny, 0:nx]
    body = ((x - nx / 2) / (0.4 * nx)) ** 2 + ((y - ny / 2) / (0.3 * ny)) ** 2 < 1.0
    organ = ((x - 0.4 * nx) / (0.08 * nx)) ** 2 + ((y - ny / 2) / (0.1 * ny)) ** 2 < 1.0
    slab = (body.astype(numpy.uint8) + organ.astype(numpy.uint8))
    volume = numpy.broadcast_to(slab, (nz, ny, nx)).copy()
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    values = numpy_support.numpy_to_vtk(volume.ravel(), deep=True, array_type=VTK_UNSIGNED_CHAR)
    values.SetName("labels")
    image.GetPointData().SetScalars(values)
    return image, slab


def planes_for(nx, ny, nz, count=30, seed=1):
    rng = numpy.random.default_rng(seed)
    planes = []
    for z in (0.2 * nz, 0.5 * nz, 0.8 * nz):
        angles = numpy.linspace(0, 2 * numpy.pi, count - 6, endpoint=False)
        outline = numpy.column_stack([nx / 2 + 0.4 * nx * numpy.cos(angles), ny / 2 + 0.3 * ny * numpy.sin(angles)])
        inner = numpy.column_stack([nx / 2 + rng.uniform(-0.2, 0.2, 6) * nx, ny / 2 + rng.uniform(-0.15, 0.15, 6) * ny])
        reference = numpy.vstack([outline, inner])
        patient = reference + rng.normal(0.0, 4.0, reference.shape)
        planes.append({"patient_z": float(round(z)), "reference_z": float(round(z)),
                       "patient": [tuple(p) for p in patient], "reference": [tuple(r) for r in reference]})
    return planes


def warp_seconds(image, planes, repair=True):
    warp = vtkPiecewiseAffineImageWarp()
    warp.SetRepairBlend(repair)
    warp.SetInputData(image)
    warp.SetInputData(1, personalization.control_points(planes))
    start = time.perf_counter()
    if not warp.GetExecutive().Update():
        raise RuntimeError("the warp failed")
    return time.perf_counter() - start, warp


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    nx, ny, nz = (int(a) for a in args[:3]) if len(args) >= 3 else (512, 512, 500)
    image, slab = labels_volume(nx, ny, nz)
    planes = planes_for(nx, ny, nz)
    seconds, warp = warp_seconds(image, planes)
    seconds2, _ = warp_seconds(image, planes)
    best = min(seconds, seconds2)
    fd = warp.GetOutput().GetFieldData()
    print("warp %d x %d x %d, 3 planes x 30 points: %.2f s (%.2f ms per slice; runs %.2f, %.2f s), "
          "folded voxels %d, peak RSS %.2f GB"
          % (nx, ny, nz, best, 1e3 * best / nz, seconds, seconds2, fd.GetArray("FoldedVoxels").GetValue(0),
             resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 ** 2))
    if "--no-skimage" not in sys.argv:
        from skimage.transform import PiecewiseAffineTransform, warp as skwarp
        p = planes[1]
        tform = PiecewiseAffineTransform()
        tform.estimate(numpy.array(p["patient"]), numpy.array(p["reference"]))
        start = time.perf_counter()
        skwarp(slab, tform, order=0, preserve_range=True)
        sk = time.perf_counter() - start
        print("scikit-image %s, one %d x %d slice: %.1f ms (%.0fx pamtk's per-slice time)"
              % (__import__("skimage").__version__, nx, ny, 1e3 * sk, sk / (best / nz)))

    # Untangling: a 10 x 10 grid of control points, some pushed past their right neighbour.
    reference = [(100.0 + 35.0 * i, 100.0 + 35.0 * j) for j in range(10) for i in range(10)]
    patient = list(reference)
    for k in (22, 26, 44, 48, 63, 67, 75):
        x, y = patient[k]
        patient[k] = (x + 45.0, y + 3.0)
    one = vtkImageData()
    one.SetDimensions(512, 512, 1)
    one.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    one.GetPointData().GetScalars().Fill(1)
    plane = [{"patient_z": 0.0, "reference_z": 0.0, "patient": patient, "reference": reference}]
    seconds, warp = warp_seconds(one, plane)
    fd = warp.GetOutput().GetFieldData()
    print("untangling a 100-point plane: %d folded triangles before, %d after, %d auxiliary points, "
          "min det J %.3g, %.3f s (the whole filter on a 512^2 slice)"
          % (fd.GetArray("InvertedTrianglesBefore").GetValue(0), fd.GetArray("InvertedTrianglesAfter").GetValue(0),
             fd.GetArray("AuxiliaryPoints").GetValue(0), fd.GetArray("MinimumDetJ").GetValue(0), seconds))

    # A folding blend between planes.
    swapped = [dict(p) for p in planes]
    swapped[1]["patient"] = list(swapped[1]["patient"])
    swapped[1]["patient"][3], swapped[1]["patient"][4] = swapped[1]["patient"][4], swapped[1]["patient"][3]
    for repair in (False, True):
        seconds, warp = warp_seconds(image, swapped, repair)
        fd = warp.GetOutput().GetFieldData()
        print("middle plane with a swapped pair, RepairBlend %s: %.2f s, %d folded voxels (min 3D det J "
              "%.3g), linear blend folds on %d slices, %d slices repaired, peak RSS so far %.2f GB"
              % ("on" if repair else "off", seconds, fd.GetArray("FoldedVoxels").GetValue(0),
                 fd.GetArray("MinimumJacobian3D").GetValue(0), fd.GetArray("FoldedBlendSlices").GetValue(0),
                 fd.GetArray("RepairedSlices").GetValue(0),
                 resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 ** 2))


if __name__ == "__main__":
    main()
