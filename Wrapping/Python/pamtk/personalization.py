"""Personalization helpers: control points for vtkPiecewiseAffineImageWarp (built from plane
lists, read from CSV or 3D Slicer .mrk.json), outline points of a body slice, and the example
control planes of the reference body."""
import csv
import json
import math
import os

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from vtkmodules.vtkImagingCore import vtkExtractVOI, vtkImageReslice

from .pipeline import update

CSV_COLUMNS = ("PlaneId", "PatientX", "PatientY", "PatientZ", "ReferenceX", "ReferenceY", "ReferenceZ")


def control_points(planes):
    """A vtkPolyData of control points from a list of planes, each a dict with patient_z,
    reference_z and equal-length lists patient and reference of (x, y): points at the patient
    positions, point data ReferencePosition and PlaneId (vtkPiecewiseAffineImageWarp input 1)."""
    poly, points = vtkPolyData(), vtkPoints()
    reference, plane_id = vtkDoubleArray(), vtkIntArray()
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
    from vtkmodules.util import numpy_support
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
    # Rays that meet no body, or leave it at once, give no point.
    return [p for p in _region_outline(labels != 0, (cx, cy), ox, oy, dx, dy, count) if p not in (None, (cx, cy))]


def example_patient_planes(image, fractions=(0.55, 0.62, 0.72), widening=(1.04, 1.12, 1.06), count=16):
    """Example control planes for the reference body `image` (the demo's patient): at the given
    fractions of the body height (hips, waist, chest), the body outline's points (reference) and
    the same points moved outwards by the given factors about the slice's centroid (patient: a
    fuller waist), plus the centroid itself, fixed. Planes at the same z in patient and reference
    (the scaling step has already matched the heights)."""
    from vtkmodules.util import numpy_support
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
    from vtkmodules.util import numpy_support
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


# Personalizing one labeled body to another (e.g. ICRP AM to AF): the parts both bodies are
# cut into, from the joint landmarks of vtkICRPPhantomReader / vtkReferenceBodySource.
PART_NAMES = ("Feet", "Shanks", "Thighs", "Trunk", "HeadAndNeck")
# The smallest body region of a slice that gets control points [mm^2] (trunk, arms, legs).
MIN_REGION_AREA = 400.0


def _labels(image):
    from vtkmodules.util import numpy_support

    nx, ny, nz = image.GetDimensions()
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)


def part_borders(image, landmarks):
    """The z [mm] of the borders of PART_NAMES in a labeled body: its lowest voxel face, the
    ankles, the knees, the hip joints, the shoulders (each the mean of both sides' landmarks:
    RightAnkle, RightKnee, HipJointRight, RightShoulder and their Left ones), its highest voxel
    face. `landmarks`: {name: (x, y, z)} (pamtk.meshing.landmarks of the reader's output 1)."""
    import numpy

    labels = _labels(image)
    oz, dz = image.GetOrigin()[2], image.GetSpacing()[2]
    body = numpy.nonzero(labels.reshape(labels.shape[0], -1).any(axis=1))[0]
    if not len(body):
        raise ValueError("the image holds no body (every label is 0)")
    joints = [0.5 * (landmarks["Right" + n][2] + landmarks["Left" + n][2]) for n in ("Ankle", "Knee")]
    joints += [0.5 * (landmarks["HipJointRight"][2] + landmarks["HipJointLeft"][2]),
               0.5 * (landmarks["RightShoulder"][2] + landmarks["LeftShoulder"][2])]
    borders = [oz + dz * (body[0] - 0.5)] + joints + [oz + dz * (body[-1] + 0.5)]
    if any(b >= c for b, c in zip(borders[:-1], borders[1:])):
        raise ValueError("the landmarks' heights are not in order sole < ankle < knee < hip < shoulder < vertex: %s"
                         % ", ".join("%.0f" % b for b in borders))
    return borders


def part_widths(image, borders):
    """Per part between `borders`: the mean over its slices of the body's extent in x and in y
    (the distance between its outermost voxels' faces) [mm]. Returns [(width_x, width_y)]."""
    import numpy

    labels = _labels(image) > 0
    ox, oy, oz = image.GetOrigin()
    dx, dy, dz = image.GetSpacing()
    z = oz + dz * numpy.arange(labels.shape[0])
    widths = []
    for bottom, top in zip(borders[:-1], borders[1:]):
        wx, wy = [], []
        for k in numpy.nonzero((z >= bottom) & (z < top))[0]:
            cols = numpy.nonzero(labels[k].any(axis=0))[0]
            rows = numpy.nonzero(labels[k].any(axis=1))[0]
            if len(cols):
                wx.append(dx * (cols[-1] - cols[0] + 1))
                wy.append(dy * (rows[-1] - rows[0] + 1))
        if not wx:
            raise ValueError("no body between z = %g and %g mm" % (bottom, top))
        widths.append((float(numpy.mean(wx)), float(numpy.mean(wy))))
    return widths


def scaling_to(reference, reference_landmarks, patient, patient_landmarks):
    """A vtkAnthropometricScaling of `reference` (connected) to `patient`'s part heights and
    widths: the parts PART_NAMES between each body's part_borders, each part's reference height
    scaled to the patient's and its widths by the patient's part_widths over the reference's.
    Returns (the filter, its parts as a list of dicts: name, reference and patient bottom/top,
    width factors)."""
    from .pamtkFilters import vtkAnthropometricScaling

    ref_b, pat_b = part_borders(reference, reference_landmarks), part_borders(patient, patient_landmarks)
    ref_w, pat_w = part_widths(reference, ref_b), part_widths(patient, pat_b)
    scaling = vtkAnthropometricScaling()
    scaling.SetInputData(reference)
    parts = []
    for k, name in enumerate(PART_NAMES):
        fx, fy = pat_w[k][0] / ref_w[k][0], pat_w[k][1] / ref_w[k][1]
        scaling.AddPart(ref_b[k], ref_b[k + 1], pat_b[k + 1] - pat_b[k], fx, fy)
        parts.append({"name": name, "reference": (ref_b[k], ref_b[k + 1]), "patient": (pat_b[k], pat_b[k + 1]),
                      "width_factors": (fx, fy)})
    return scaling, parts


def _slice_regions(labels2d, min_area):
    """Connected regions (8-neighbour) of labels2d > 0 with at least min_area pixels: a list of
    boolean masks, largest first."""
    from scipy import ndimage
    import numpy

    regions, count = ndimage.label(labels2d > 0, structure=numpy.ones((3, 3)))
    sizes = numpy.bincount(regions.ravel())[1:]
    order = [r + 1 for r in numpy.argsort(-sizes) if sizes[r] >= min_area]
    return [regions == r for r in order]


def _region_outline(mask, centre, ox, oy, dx, dy, count):
    """`count` points on a region's outline along rays from `centre` at equal angles (the last
    region pixel before each ray first leaves it). Returns [(x, y)] (a ray that meets nothing
    gives no point)."""
    ny, nx = mask.shape
    cx, cy = centre
    step = 0.25 * min(dx, dy)
    points = []
    for a in range(count):
        angle = 2.0 * math.pi * a / count
        ux, uy = math.cos(angle), math.sin(angle)
        r, last = 0.0, None
        while True:
            i, j = int(round((cx + r * ux - ox) / dx)), int(round((cy + r * uy - oy) / dy))
            if not (0 <= i < nx and 0 <= j < ny):
                break
            if mask[j, i]:
                last = r
            elif last is not None:
                break
            r += step
        points.append(None if last is None else (cx + last * ux, cy + last * uy))
    return points


def _fan_sector(offset, outline, centre, count, inside=0.85):
    """The sector (between rays a and a + 1 of _region_outline) holding the point at `offset`
    from `centre`, or None when a ray of the sector met nothing or the point is not well inside
    (beyond `inside` times the nearer of the two rays' lengths)."""
    angle = math.atan2(offset[1], offset[0]) % (2.0 * math.pi)
    a = int(angle / (2.0 * math.pi / count)) % count
    ends = (outline[a], outline[(a + 1) % count])
    if None in ends:
        return None
    reach = min(math.hypot(e[0] - centre[0], e[1] - centre[1]) for e in ends)
    return a if math.hypot(offset[0], offset[1]) < inside * reach else None


def _regions_of_slice(image, z, min_area, bone_labels):
    """The body regions of the slice of `image` nearest z: [(centroid, area, mask, bones)] with
    bones the centroids and areas of the bone regions inside, and the grid (ox, oy, dx, dy), and
    the slice's z."""
    import numpy

    labels = _labels(image)
    ox, oy, oz = image.GetOrigin()
    dx, dy, dz = image.GetSpacing()
    k = min(max(int(round((z - oz) / dz)), 0), labels.shape[0] - 1)
    slab = labels[k]
    regions = []
    for mask in _slice_regions(slab, min_area / (dx * dy)):
        js, is_ = numpy.nonzero(mask)
        centre = (ox + dx * is_.mean(), oy + dy * js.mean())
        bones = []
        for bone in _slice_regions(numpy.where(mask & numpy.isin(slab, list(bone_labels)), 1, 0), 20.0 / (dx * dy)):
            bj, bi = numpy.nonzero(bone)
            bones.append(((ox + dx * bi.mean(), oy + dy * bj.mean()), bone.sum() * dx * dy))
        regions.append((centre, mask.sum() * dx * dy, mask, bones))
    return regions, (ox, oy, dx, dy), oz + dz * k


def matched_control_planes(reference, patient, planes_z, bone_labels, count=16, min_area=MIN_REGION_AREA,
                           bone_distance=30.0, min_gap=10.0):
    """Control planes for vtkPiecewiseAffineImageWarp found automatically on two labeled bodies
    (the reference, e.g. after vtkAnthropometricScaling, and the patient), one per (reference z,
    patient z) of `planes_z`, each on the two images' slices nearest those z:
    1. the body regions of each slice (8-connected, at least `min_area` mm^2: trunk, arms, legs)
       are paired one to one, nearest centroids first (each slice's centroids taken about the
       slice's body centroid), areas within a factor 2;
    2. per pair of regions: the centroid and `count` outline points along rays from it at the
       same angles (the outline as pamtk.personalization.outline_points finds it, in the region);
    3. per pair of regions: the centroids of the bone regions (labels `bone_labels`, at least
       20 mm^2) that are each other's nearest (about the regions' centroids) within
       `bone_distance` mm, where both lie well inside the same sector of the outline's fan;
    4. outline points nearer than `min_gap` mm to another region's point in either body (where
       regions touch) are dropped.
    Returns (planes as control_points takes them, a summary per plane: z, regions, bones,
    points, dropped)."""
    import numpy

    planes, summary = [], []
    for ref_z, pat_z in planes_z:
        ref_regions, (rox, roy, rdx, rdy), rz = _regions_of_slice(reference, ref_z, min_area, bone_labels)
        pat_regions, (pox, poy, pdx, pdy), pz = _regions_of_slice(patient, pat_z, min_area, bone_labels)
        if not ref_regions or not pat_regions:
            raise ValueError("no body at reference z = %g or patient z = %g mm" % (ref_z, pat_z))

        def about(regions):
            total = sum(r[1] for r in regions)
            c = numpy.array([sum(r[0][d] * r[1] for r in regions) / total for d in range(2)])
            return [numpy.array(r[0]) - c for r in regions]
        rc, pc = about(ref_regions), about(pat_regions)
        candidates = sorted((numpy.linalg.norm(rc[a] - pc[b]), a, b) for a in range(len(rc)) for b in range(len(pc)))
        pairs, used_r, used_p = [], set(), set()
        for d, a, b in candidates:
            if a in used_r or b in used_p:
                continue
            if not 0.5 < ref_regions[a][1] / pat_regions[b][1] < 2.0:
                continue
            pairs.append((a, b))
            used_r.add(a)
            used_p.add(b)
        ref_points, pat_points, owner, bones = [], [], [], 0
        for a, b in pairs:
            ra, pb = ref_regions[a], pat_regions[b]
            ref_out = _region_outline(ra[2], ra[0], rox, roy, rdx, rdy, count)
            pat_out = _region_outline(pb[2], pb[0], pox, poy, pdx, pdy, count)
            ref_points.append(ra[0])
            pat_points.append(pb[0])
            owner.append((a, False))
            for r, p in zip(ref_out, pat_out):
                if r is not None and p is not None:
                    ref_points.append(r)
                    pat_points.append(p)
                    owner.append((a, True))
            # Bones: mutual nearest about the regions' centroids, kept only where both lie in
            # the same sector of the outline's fan (between the same two rays) and well inside
            # it (under 85% of the nearer ray's length), one per sector: then no triangle of
            # centroid, outline and bone points turns over between the bodies (a tibia near the
            # shin's surface otherwise falls outside the outline polygon in one body).
            rb = [numpy.array(c) - numpy.array(ra[0]) for c, _ in ra[3]]
            pbones = [numpy.array(c) - numpy.array(pb[0]) for c, _ in pb[3]]
            taken = set()
            for i, u in enumerate(rb):
                if not pbones:
                    break
                j = int(numpy.argmin([numpy.linalg.norm(u - w) for w in pbones]))
                back = int(numpy.argmin([numpy.linalg.norm(pbones[j] - w) for w in rb]))
                if back != i or numpy.linalg.norm(u - pbones[j]) >= bone_distance:
                    continue
                sectors = [_fan_sector(v, outline, centre, count)
                           for v, outline, centre in ((u, ref_out, ra[0]), (pbones[j], pat_out, pb[0]))]
                if None in sectors or sectors[0] != sectors[1] or sectors[0] in taken:
                    continue
                taken.add(sectors[0])
                ref_points.append(tuple(ra[3][i][0]))
                pat_points.append(tuple(pb[3][j][0]))
                owner.append((a, False))
                bones += 1
        # Where two regions (nearly) touch in either body (legs pressed together, an arm on the
        # trunk), their outline points there have no reliable order: drop the outline points
        # nearer than `min_gap` to another region's point in either body.
        keep = []
        for k, (region, outline) in enumerate(owner):
            near = outline and any(
                owner[m][0] != region and min(math.dist(ref_points[k], ref_points[m]),
                                              math.dist(pat_points[k], pat_points[m])) < min_gap
                for m in range(len(owner)))
            keep.append(not near)
        dropped = keep.count(False)
        ref_points = [q for q, k in zip(ref_points, keep) if k]
        pat_points = [q for q, k in zip(pat_points, keep) if k]
        planes.append({"patient_z": pz, "reference_z": rz, "patient": pat_points, "reference": ref_points})
        summary.append({"reference_z": rz, "patient_z": pz, "regions": (len(ref_regions), len(pat_regions), len(pairs)),
                        "bones": bones, "points": len(pat_points), "dropped": dropped})
    return planes, summary


def resample_labels(image, grid):
    """`image` resampled by nearest neighbour onto the grid (origin, spacing, extent) of `grid`,
    0 outside it; field data passed on."""
    reslice = vtkImageReslice()
    reslice.SetInputData(image)
    reslice.SetInformationInput(grid)
    reslice.SetInterpolationModeToNearestNeighbor()
    reslice.SetBackgroundLevel(0.0)
    reslice.Update()
    out = vtkImageData()
    out.DeepCopy(reslice.GetOutput())
    out.GetFieldData().PassData(image.GetFieldData())
    return out


def dice(a, b, groups):
    """Dice overlap 2 |A n B| / (|A| + |B|) per group of labels of two label arrays of one shape
    (numpy): {name: dice} for groups {name: labels} (None: every non-zero label, the body)."""
    import numpy

    result = {}
    for name, labels in groups.items():
        in_a = a > 0 if labels is None else numpy.isin(a, list(labels))
        in_b = b > 0 if labels is None else numpy.isin(b, list(labels))
        total = in_a.sum() + in_b.sum()
        result[name] = float(2.0 * (in_a & in_b).sum() / total) if total else float("nan")
    return result


# The control planes of personalize_body: (part, fraction of the part's height).
BODY_PLANES = (("Feet", 0.5), ("Shanks", 0.5), ("Thighs", 0.5), ("Trunk", 0.15), ("Trunk", 0.5), ("Trunk", 0.8),
               ("HeadAndNeck", 0.6))


def personalize_body(reference, reference_landmarks, patient, patient_landmarks, bone_labels, planes=BODY_PLANES,
                     margin=20.0):
    """The paper's personalization (Sect. 9.3.2) of one labeled body to another, with every
    control found automatically: vtkAnthropometricScaling of `reference` to `patient`'s parts
    (scaling_to), then vtkPiecewiseAffineImageWarp on control planes at `planes` (each at its
    fraction of the part in both bodies, or the nearest fraction, in steps of 0.05 up to 0.15
    away, where both slices have as many body regions: an arm touching the trunk in one body
    only would pair the arm's outline with the trunk's; a plane with none is left out), the
    points of matched_control_planes, onto `patient`'s grid (the warp runs on that grid grown by
    whole voxels to hold the scaled reference and `margin` mm, since the box's corners map to
    themselves; the result is cropped back). Landmarks: {name: (x, y, z)}. Returns a dict:
    scaled, warped (on patient's grid, the reference's labels; for comparisons with the patient),
    whole (the same on the grown grid, where nothing of the body is cut: to mesh), warp (the filter: output 1 the
    displacement field, 2 the planes' triangulations), parts, planes (part, fraction used),
    summary (per plane, as matched_control_planes), landmarks (the reference's mapped forward
    through both steps)."""
    from .pamtkFilters import vtkPiecewiseAffineImageWarp
    import numpy

    scaling, parts = scaling_to(reference, reference_landmarks, patient, patient_landmarks)
    update(scaling, "the anthropometric scaling")
    scaled = vtkImageData()
    scaled.DeepCopy(scaling.GetOutput())
    fd = scaled.GetFieldData()
    scaled_borders = [fd.GetArray("PatientBorders").GetValue(k) for k in range(len(parts) + 1)]
    patient_borders = [p["patient"][0] for p in parts] + [parts[-1]["patient"][1]]
    index = {p["name"]: k for k, p in enumerate(parts)}
    planes_z, used = [], []
    for part, fraction in planes:
        k = index[part]
        for delta in (0.0, -0.05, 0.05, -0.1, 0.1, -0.15, 0.15):
            f = fraction + delta
            z = (scaled_borders[k] + f * (scaled_borders[k + 1] - scaled_borders[k]),
                 patient_borders[k] + f * (patient_borders[k + 1] - patient_borders[k]))
            if len(_regions_of_slice(scaled, z[0], MIN_REGION_AREA, bone_labels)[0]) == \
                    len(_regions_of_slice(patient, z[1], MIN_REGION_AREA, bone_labels)[0]):
                planes_z.append(z)
                used.append((part, f))
                break
    if len(planes_z) < 2:
        raise ValueError("fewer than two control planes where both bodies have as many regions")
    control, summary = matched_control_planes(scaled, patient, planes_z, bone_labels)
    spacing, origin, dims = patient.GetSpacing(), patient.GetOrigin(), patient.GetDimensions()
    low_grow, high_grow = [0, 0, 0], [0, 0, 0]
    for d in range(2):  # z: the patient's slices (the planes hold z)
        low = min(scaled.GetBounds()[2 * d], patient.GetBounds()[2 * d]) - margin
        high = max(scaled.GetBounds()[2 * d + 1], patient.GetBounds()[2 * d + 1]) + margin
        low_grow[d] = max(0, int(numpy.ceil((origin[d] - low) / spacing[d])))
        high_grow[d] = max(0, int(numpy.ceil((high - patient.GetBounds()[2 * d + 1]) / spacing[d])))
    warp = vtkPiecewiseAffineImageWarp()
    warp.SetInputData(scaled)
    warp.SetInputData(1, control_points(control))
    warp.SetOutputSpacing(spacing)
    warp.SetOutputOrigin(*[origin[d] - low_grow[d] * spacing[d] for d in range(3)])
    warp.SetOutputExtent(0, dims[0] - 1 + low_grow[0] + high_grow[0], 0, dims[1] - 1 + low_grow[1] + high_grow[1],
                         0, dims[2] - 1)
    warp.ProduceDisplacementFieldOn()
    update(warp, "the piecewise affine warp")
    crop = vtkExtractVOI()
    crop.SetInputConnection(warp.GetOutputPort())
    crop.SetVOI(low_grow[0], low_grow[0] + dims[0] - 1, low_grow[1], low_grow[1] + dims[1] - 1, 0, dims[2] - 1)
    crop.Update()
    warped = vtkImageData()
    warped.DeepCopy(crop.GetOutput())
    warped.SetOrigin(origin)
    warped.SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
    mapped = warp_points(scale_points(reference_landmarks, scaled), warp.GetOutputDataObject(1))
    return {"scaled": scaled, "warped": warped, "whole": warp.GetOutput(), "warp": warp, "parts": parts,
            "planes": used, "summary": summary, "landmarks": mapped}
