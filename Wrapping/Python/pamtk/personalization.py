"""Personalization helpers: control points for vtkPiecewiseAffineImageWarp (built from plane
lists, read from CSV or 3D Slicer .mrk.json), outline points of a body slice, and the example
control planes of the reference body."""
import csv
import json
import math
import os

import vtk

CSV_COLUMNS = ("PlaneId", "PatientX", "PatientY", "PatientZ", "ReferenceX", "ReferenceY", "ReferenceZ")


def control_points(planes):
    """A vtkPolyData of control points from a list of planes, each a dict with patient_z,
    reference_z and equal-length lists patient and reference of (x, y): points at the patient
    positions, point data ReferencePosition and PlaneId (vtkPiecewiseAffineImageWarp input 1)."""
    poly, points = vtk.vtkPolyData(), vtk.vtkPoints()
    reference, plane_id = vtk.vtkDoubleArray(), vtk.vtkIntArray()
    reference.SetName("ReferencePosition")
    reference.SetNumberOfComponents(3)
    plane_id.SetName("PlaneId")
    for k, plane in enumerate(planes):
        if len(plane["patient"]) != len(plane["reference"]):
            raise ValueError("plane %d: %d patient and %d reference points (give equal counts)"
                             % (k, len(plane["patient"]), len(plane["reference"])))
        for (px, py), (rx, ry) in zip(plane["patient"], plane["reference"]):
            points.InsertNextPoint(px, py, plane["patient_z"])
            reference.InsertNextTuple3(rx, ry, plane["reference_z"])
            plane_id.InsertNextValue(k)
    poly.SetPoints(points)
    poly.GetPointData().AddArray(reference)
    poly.GetPointData().AddArray(plane_id)
    return poly


def write_control_points_csv(planes, path):
    """Writes planes (as control_points takes them) as CSV with the columns CSV_COLUMNS."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for k, plane in enumerate(planes):
            for (px, py), (rx, ry) in zip(plane["patient"], plane["reference"]):
                w.writerow([k, px, py, plane["patient_z"], rx, ry, plane["reference_z"]])


def _planes_from_rows(rows):
    planes = {}
    for k, patient, reference in rows:
        plane = planes.setdefault(k, {"patient_z": patient[2], "reference_z": reference[2],
                                      "patient": [], "reference": []})
        if abs(patient[2] - plane["patient_z"]) > 1e-6 or abs(reference[2] - plane["reference_z"]) > 1e-6:
            raise ValueError("plane %s: its points have different z (control planes are z = const)" % k)
        plane["patient"].append(tuple(patient[:2]))
        plane["reference"].append(tuple(reference[:2]))
    return [planes[k] for k in sorted(planes)]


def _read_markups(path):
    """{label: (x, y, z) in LPS} of a 3D Slicer markups file (.mrk.json), RAS converted."""
    with open(path) as f:
        document = json.load(f)
    result = {}
    for markup in document.get("markups", []):
        ras = markup.get("coordinateSystem", "LPS").upper() == "RAS"
        for point in markup.get("controlPoints", []):
            x, y, z = point["position"]
            label = point.get("label") or point.get("id")
            if label in result:
                raise ValueError("%s: the label %r appears twice (points are paired by label)" % (path, label))
            result[label] = (-x, -y, z) if ras else (x, y, z)
    if not result:
        raise ValueError("%s has no control points" % path)
    return result


def read_control_points(path, reference_path=None):
    """Reads control planes, as control_points takes them, from
    - a CSV with the columns CSV_COLUMNS (one row per point), or
    - two 3D Slicer markups files (.mrk.json): `path` the patient's points, `reference_path` the
      reference's, paired by label, RAS or LPS (returned in LPS, pamtk's frame); planes are the
      patient points' distinct z (to 1e-3), in order.
    Raises ValueError naming what does not fit (a missing column, an unpaired label)."""
    if path.endswith(".mrk.json"):
        if reference_path is None:
            raise ValueError("a Slicer markups file holds one point set: give the reference file too")
        patient, reference = _read_markups(path), _read_markups(reference_path)
        unpaired = sorted(set(patient) ^ set(reference))
        if unpaired:
            raise ValueError("labels without a partner in the other file: %s" % ", ".join(map(str, unpaired)))
        levels = sorted({round(p[2], 3) for p in patient.values()})
        rows = [(levels.index(round(patient[label][2], 3)), patient[label], reference[label])
                for label in sorted(patient)]
        return _planes_from_rows(rows)
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in CSV_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError("%s: no column %s (columns: %s)" % (path, ", ".join(missing), ", ".join(CSV_COLUMNS)))
        rows = [(int(float(r["PlaneId"])), [float(r[c]) for c in CSV_COLUMNS[1:4]],
                 [float(r[c]) for c in CSV_COLUMNS[4:7]]) for r in reader]
    return _planes_from_rows(rows)


def outline_points(image, z, count=16, centre=None):
    """`count` points on the outline of the body (non-zero labels) of the slice nearest z: along
    rays from the slice's centroid (or `centre`) at equal angles, the last body voxel of each
    ray before it first leaves the body (rays that meet no body give no point). Returns
    [(x, y)]."""
    from vtk.util import numpy_support
    import numpy

    nx, ny, nz = image.GetDimensions()
    ox, oy, oz = image.GetOrigin()
    dx, dy, dz = image.GetSpacing()
    k = int(round((z - oz) / dz))
    labels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)[k]
    js, is_ = numpy.nonzero(labels)
    if len(is_) == 0:
        raise ValueError("no body at z = %g" % z)
    cx, cy = centre if centre else (ox + dx * is_.mean(), oy + dy * js.mean())
    result = []
    step = 0.25 * min(dx, dy)
    for a in range(count):
        angle = 2.0 * math.pi * a / count
        ux, uy = math.cos(angle), math.sin(angle)
        r, last = 0.0, None
        while True:
            x, y = cx + r * ux, cy + r * uy
            i, j = int(round((x - ox) / dx)), int(round((y - oy) / dy))
            if not (0 <= i < nx and 0 <= j < ny):
                break
            if labels[j, i]:
                last = r
            elif last is not None:
                break  # the first exit: the outline around the centre, not a limb beyond it
            r += step
        if last:
            result.append((cx + last * ux, cy + last * uy))
    return result


def example_patient_planes(image, fractions=(0.55, 0.62, 0.72), widening=(1.04, 1.12, 1.06), count=16):
    """Example control planes for the reference body `image` (the demo's patient): at the given
    fractions of the body height (hips, waist, chest), the body outline's points (reference) and
    the same points moved outwards by the given factors about the slice's centroid (patient: a
    fuller waist), plus the centroid itself, fixed. Planes at the same z in patient and reference
    (the scaling step has already matched the heights)."""
    from vtk.util import numpy_support
    import numpy

    nx, ny, nz = image.GetDimensions()
    oz, dz = image.GetOrigin()[2], image.GetSpacing()[2]
    labels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
    body = numpy.nonzero(labels.reshape(nz, -1).any(axis=1))[0]
    bottom, top = oz + dz * (body[0] - 0.5), oz + dz * (body[-1] + 0.5)
    planes = []
    for fraction, factor in zip(fractions, widening):
        z = oz + dz * round((bottom + fraction * (top - bottom) - oz) / dz)
        outline = outline_points(image, z, count)
        cx = sum(p[0] for p in outline) / len(outline)
        cy = sum(p[1] for p in outline) / len(outline)
        reference = [(cx, cy)] + outline
        patient = [(cx, cy)] + [(cx + factor * (x - cx), cy + factor * (y - cy)) for x, y in outline]
        planes.append({"patient_z": z, "reference_z": z, "patient": patient, "reference": reference})
    return planes


def shipped_control_points():
    """The path of the example control points shipped with pamtk (CSV, the reference body's three
    planes at 2 mm; see data/README.md)."""
    return os.path.join(os.path.dirname(__file__), "data", "example_control_planes.csv")


def scale_points(points, scaled):
    """Maps reference points (e.g. landmarks) forward through vtkAnthropometricScaling, from its
    output's field data (ReferenceBorders, PatientBorders, PartWidthFactors, BodyAxis): z part by
    part, x and y by the part's width factors about the axis (the blend at borders ignored).
    Returns {name: (x, y, z)} for a dict, else a list."""
    fd = scaled.GetFieldData()
    ref = [fd.GetArray("ReferenceBorders").GetValue(i) for i in range(fd.GetArray("ReferenceBorders").GetNumberOfTuples())]
    pat = [fd.GetArray("PatientBorders").GetValue(i) for i in range(len(ref))]
    widths = fd.GetArray("PartWidthFactors")
    ax, ay = fd.GetArray("BodyAxis").GetTuple2(0)

    def forward(p):
        x, y, z = p
        if z < ref[0]:
            return (x, y, z)
        if z >= ref[-1]:
            return (x, y, z - ref[-1] + pat[-1])
        i = max(k for k in range(len(ref) - 1) if ref[k] <= z)
        sx, sy = widths.GetTuple2(i)
        zp = pat[i] + (z - ref[i]) * (pat[i + 1] - pat[i]) / (ref[i + 1] - ref[i])
        return (ax + sx * (x - ax), ay + sy * (y - ay), zp)

    if isinstance(points, dict):
        return {name: forward(p) for name, p in points.items()}
    return [forward(p) for p in points]


def warp_points(points, displacement):
    """Maps reference points forward through vtkPiecewiseAffineImageWarp by its displacement
    field (output 1: reference position - output position per voxel): each point goes to the
    voxel whose reference position is nearest to it (to half a voxel where the map is smooth).
    Returns {name: (x, y, z)} for a dict, else a list."""
    from vtk.util import numpy_support
    import numpy

    nx, ny, nz = displacement.GetDimensions()
    ox, oy, oz = displacement.GetOrigin()
    dx, dy, dz = displacement.GetSpacing()
    d = numpy_support.vtk_to_numpy(displacement.GetPointData().GetArray("Displacement")).reshape(nz, ny, nx, 3)
    zs, ys, xs = numpy.meshgrid(oz + dz * numpy.arange(nz), oy + dy * numpy.arange(ny), ox + dx * numpy.arange(nx),
                                indexing="ij")
    reference = numpy.stack([xs + d[..., 0], ys + d[..., 1], zs + d[..., 2]], axis=-1)

    def forward(p):
        k = int(numpy.argmin(((reference - numpy.array(p)) ** 2).sum(axis=-1)))
        kz, rest = divmod(k, nx * ny)
        ky, kx = divmod(rest, nx)
        return (ox + dx * kx, oy + dy * ky, oz + dz * kz)

    if isinstance(points, dict):
        return {name: forward(p) for name, p in points.items()}
    return [forward(p) for p in points]
