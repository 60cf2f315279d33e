"""Pictures of pamtk results, rendered off-screen with matplotlib (no display needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import cm  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection  # noqa: E402

from vtkmodules.vtkCommonCore import vtkMinimalStandardRandomSequence
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPlane
from vtkmodules.vtkFiltersCore import vtkCellDataToPointData, vtkCutter, vtkTriangleFilter
from vtkmodules.vtkFiltersFlowPaths import vtkStreamTracer
from vtkmodules.vtkFiltersSources import vtkPointSource

NODE_STYLE = {0: ("inlet", "tab:blue", "^"), 1: ("outlet", "tab:red", "v"), 2: ("junction", "black", "o")}


def plot_graph(graph, nodes, path, radius_array="MaximumInscribedSphereRadius", title="Vascular graph"):
    """Writes a PNG of the graph: edges coloured by radius, nodes marked by type."""
    points = graph.GetPoints()
    radius = graph.GetPointData().GetArray(radius_array)
    segments, values = [], []
    for e in range(graph.GetNumberOfCells()):
        ids = graph.GetCell(e).GetPointIds()
        for i in range(1, ids.GetNumberOfIds()):
            a, b = ids.GetId(i - 1), ids.GetId(i)
            segments.append([points.GetPoint(a), points.GetPoint(b)])
            values.append(0.5 * (radius.GetValue(a) + radius.GetValue(b)))
    fig = plt.figure(figsize=(7, 7), dpi=110)
    ax = fig.add_subplot(projection="3d")
    norm = Normalize(min(values), max(values))
    lines = Line3DCollection(segments, cmap=cm.viridis, norm=norm, linewidths=3)
    lines.set_array(values)
    ax.add_collection3d(lines)
    types = nodes.GetPointData().GetArray("NodeType")
    for t, (label, colour, marker) in NODE_STYLE.items():
        xyz = [nodes.GetPoint(i) for i in range(nodes.GetNumberOfPoints()) if types.GetValue(i) == t]
        if xyz:
            ax.scatter(*zip(*xyz), c=colour, marker=marker, s=60, label="%s (%d)" % (label, len(xyz)),
                       depthshade=False)
    bounds = graph.GetBounds()
    centre = [0.5 * (bounds[2 * d] + bounds[2 * d + 1]) for d in range(3)]
    half = 0.5 * max(bounds[2 * d + 1] - bounds[2 * d] for d in range(3))
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_zlabel("z [mm]")
    ax.legend(loc="upper left")
    fig.colorbar(lines, ax=ax, shrink=0.6, label="radius [mm]")
    ax.set_title(title)
    fig.savefig(path)
    plt.close(fig)
    return path


def label_colour(label):
    """The RGB colour of a label in pamtk's pictures: matplotlib's tab20, tab20b and tab20c in
    turn (60 distinct colours: an ICRP phantom has 33 tissue labels), then again."""
    k = int(label) % 60
    return plt.get_cmap(("tab20", "tab20b", "tab20c")[k // 20], 20)(k % 20)[:3]


def plot_label_slices(image, path, title="Reference body", through=None):
    """Writes a PNG of a labeled vtkImageData: a coronal and a sagittal slice through the point
    `through` (x, y) [mm] (default: x = y = 0 where the image holds it, else the image's centre),
    tissues in colour with a legend from field data TissueNames (LPS: x left, y posterior, z up)."""
    import numpy as np
    from matplotlib.patches import Patch
    from vtkmodules.util.numpy_support import vtk_to_numpy

    nx, ny, nz = image.GetDimensions()
    labels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
    names = image.GetFieldData().GetAbstractArray("TissueNames")
    sx, sy, sz = image.GetSpacing()
    ox, oy, oz = image.GetOrigin()
    present = sorted(int(v) for v in np.unique(labels) if v > 0)
    rgb = np.ones(labels.shape + (3,))
    for value in present:
        rgb[labels == value] = label_colour(value)
    fig, axes = plt.subplots(1, 2, figsize=(10, 9), dpi=100)
    # Coronal and sagittal through `through`; viewed from the front, so the subject's right
    # (smaller x) is on the left of the picture.
    if through is None:
        inside = ox <= 0.0 <= ox + (nx - 1) * sx and oy <= 0.0 <= oy + (ny - 1) * sy
        through = (0.0, 0.0) if inside else (ox + 0.5 * (nx - 1) * sx, oy + 0.5 * (ny - 1) * sy)
    j = min(max(int(round((through[1] - oy) / sy)), 0), ny - 1)
    i = min(max(int(round((through[0] - ox) / sx)), 0), nx - 1)
    axes[0].imshow(rgb[:, j, :], origin="lower", extent=(ox, ox + (nx - 1) * sx, oz, oz + (nz - 1) * sz))
    axes[0].set_title("coronal, y = %.0f mm" % (oy + j * sy))
    axes[0].set_xlabel("x [mm] (subject's left)")
    axes[1].imshow(rgb[:, :, i], origin="lower", extent=(oy, oy + (ny - 1) * sy, oz, oz + (nz - 1) * sz))
    axes[1].set_title("sagittal, x = %.0f mm" % (ox + i * sx))
    axes[1].set_xlabel("y [mm] (posterior)")
    for ax in axes:
        ax.set_ylabel("z [mm]")
    handles = [Patch(color=label_colour(v), label=names.GetValue(v) if names else str(v)) for v in present]
    fig.legend(handles=handles, loc="center right", fontsize=8)
    fig.suptitle(title)
    fig.subplots_adjust(right=0.75)
    fig.savefig(path)
    plt.close(fig)
    return path


def _cut(grid, normal, origin, triangles=False):
    """The cut of a mesh by a plane (as triangles if asked), the index of the plane's normal
    axis and the two in-plane axes (for a y-normal cut x and z)."""
    plane = vtkPlane()
    plane.SetOrigin(origin)
    plane.SetNormal(normal)
    cutter = vtkCutter()
    cutter.SetInputData(grid)
    cutter.SetCutFunction(plane)
    last = cutter
    if triangles:
        last = vtkTriangleFilter()
        last.SetInputConnection(cutter.GetOutputPort())
    last.Update()
    axis = max(range(3), key=lambda d: abs(normal[d]))
    return last.GetOutput(), axis, [d for d in range(3) if d != axis]


def plot_mesh_cut(grid, path, names=None, normal=(0.0, 1.0, 0.0), origin=(0.0, 0.0, 0.0), title="Tetrahedral mesh"):
    """Writes a PNG of a tetrahedral mesh cut by a plane (default: coronal, y = 0): each cut tet
    a polygon coloured by its Material, edges drawn (the paper's Fig. 9.2 view), with a legend
    from the names (a vtkStringArray indexed by material) when given."""
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Patch

    cut, axis, (u, v) = _cut(grid, normal, origin)
    material = cut.GetCellData().GetArray("Material")
    polygons, values = [], []
    for c in range(cut.GetNumberOfCells()):
        ids = cut.GetCell(c).GetPointIds()
        pts = [cut.GetPoint(ids.GetId(i)) for i in range(ids.GetNumberOfIds())]
        polygons.append([(p[u], p[v]) for p in pts])
        values.append(int(material.GetValue(c)) if material else 0)
    fig, ax = plt.subplots(figsize=(7, 9), dpi=110)
    ax.add_collection(PolyCollection(polygons, facecolors=[label_colour(m) for m in values],
                                     edgecolors="k", linewidths=0.1))
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[u] + " [mm]")
    ax.set_ylabel("xyz"[v] + " [mm]")
    present = sorted(set(values))
    handles = [Patch(color=label_colour(m), label=names.GetValue(m) if names else str(m)) for m in present]
    ax.legend(handles=handles, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=7)
    ax.set_title("%s: %d tets, cut %s = %g mm" % (title, grid.GetNumberOfCells(), "xyz"[axis], origin[axis]))
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def electrode_centre(grid, electrode):
    """The mean position of the points of the cells with ElectrodeId `electrode`."""
    ids = grid.GetCellData().GetArray("ElectrodeId")
    total, count = [0.0, 0.0, 0.0], 0
    for c in range(grid.GetNumberOfCells()):
        if int(ids.GetValue(c)) == electrode:
            points = grid.GetCell(c).GetPoints()
            for i in range(points.GetNumberOfPoints()):
                p = points.GetPoint(i)
                total = [t + x for t, x in zip(total, p)]
                count += 1
    if not count:
        raise ValueError("no cell has ElectrodeId %d" % electrode)
    return tuple(t / count for t in total)


def plot_potential_cut(solved, path, source=0, normal=(0.0, 1.0, 0.0), origin=(0.0, 0.0, 0.0), seeds=60,
                       title="Bioimpedance"):
    """Writes a PNG like the paper's Fig. 9.1 of a vtkBioimpedanceSolver output: the in-phase
    potential (Re U) on a cut plane (default coronal, y = 0) and streamlines of the in-phase
    current density from the source electrode (traced in 3D, drawn projected on the plane)."""
    import numpy as np
    from matplotlib.tri import Triangulation

    cut, axis, (u, v) = _cut(solved, normal, origin, triangles=True)
    xy = np.array([cut.GetPoint(i) for i in range(cut.GetNumberOfPoints())])
    potential = cut.GetPointData().GetArray("Potential")
    values = np.array([potential.GetComponent(i, 0) for i in range(cut.GetNumberOfPoints())])
    cells = np.array([[cut.GetCell(c).GetPointId(k) for k in range(3)] for c in range(cut.GetNumberOfCells())])

    # Streamlines of Re J from seeds in a ball around the source electrode.
    to_points = vtkCellDataToPointData()
    to_points.SetInputData(solved)
    seed = vtkPointSource()
    seed.SetCenter(electrode_centre(solved, source))
    seed.SetRadius(12.0)
    seed.SetNumberOfPoints(seeds)
    seed.SetRandomSequence(vtkMinimalStandardRandomSequence())
    tracer = vtkStreamTracer()
    tracer.SetInputConnection(to_points.GetOutputPort())
    tracer.SetSourceConnection(seed.GetOutputPort())
    tracer.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "CurrentDensity")
    tracer.SetIntegrationDirectionToForward()
    tracer.SetIntegratorTypeToRungeKutta45()
    tracer.SetIntegrationStepUnit(vtkStreamTracer.LENGTH_UNIT)
    tracer.SetInitialIntegrationStep(1.0)
    tracer.SetMinimumIntegrationStep(0.1)
    tracer.SetMaximumIntegrationStep(5.0)
    tracer.SetMaximumPropagation(4000.0)
    tracer.SetMaximumNumberOfSteps(20000)
    tracer.SetTerminalSpeed(1e-9)
    tracer.Update()
    lines = tracer.GetOutput()

    fig, ax = plt.subplots(figsize=(7, 9), dpi=110)
    low, high = np.percentile(values, [2, 98]) if len(values) else (0.0, 1.0)
    shaded = ax.tripcolor(Triangulation(xy[:, u], xy[:, v], cells), values, shading="gouraud", cmap="coolwarm",
                          vmin=low, vmax=high)
    fig.colorbar(shaded, ax=ax, shrink=0.6, label="Re U [V] (2-98% range)")
    line_points = lines.GetPoints()
    for c in range(lines.GetNumberOfCells()):
        ids = lines.GetCell(c).GetPointIds()
        if ids.GetNumberOfIds() < 2:
            continue
        p = np.array([line_points.GetPoint(ids.GetId(i)) for i in range(ids.GetNumberOfIds())])
        ax.plot(p[:, u], p[:, v], color="k", linewidth=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[u] + " [mm]")
    ax.set_ylabel("xyz"[v] + " [mm]")
    ax.set_title("%s: Re U on %s = %g mm,\nstreamlines of Re J from electrode %d" % (title, "xyz"[axis], origin[axis],
                                                                                  source))
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return lines.GetNumberOfCells()


def plot_control_planes(triangulations, path):
    """The control planes of vtkPiecewiseAffineImageWarp (its output 2): per plane, the
    triangulation on the reference points (left) and on the patient points (right), control
    points dotted, triangles coloured by det J."""
    from vtkmodules.util import numpy_support
    import numpy

    points = numpy_support.vtk_to_numpy(triangulations.GetPoints().GetData())
    reference = numpy_support.vtk_to_numpy(triangulations.GetPointData().GetArray("ReferencePosition"))
    kind = numpy_support.vtk_to_numpy(triangulations.GetPointData().GetArray("VertexKind"))
    plane = numpy_support.vtk_to_numpy(triangulations.GetCellData().GetArray("PlaneId"))
    det = numpy_support.vtk_to_numpy(triangulations.GetCellData().GetArray("DetJ"))
    cells = numpy_support.vtk_to_numpy(triangulations.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    planes = sorted(set(plane.tolist()))
    fig, axes = plt.subplots(len(planes), 2, figsize=(9, 3.6 * len(planes)), squeeze=False)
    for row, k in enumerate(planes):
        tris = cells[plane == k]
        used = numpy.unique(tris)
        control = used[kind[used] == 0]
        for col, (xy, title) in enumerate(((reference, "reference"), (points, "patient"))):
            ax = axes[row][col]
            shown = ax.tripcolor(xy[:, 0], xy[:, 1], tris, facecolors=det[plane == k], cmap="coolwarm",
                                 vmin=0.5, vmax=1.5, edgecolors="k", linewidth=0.2)
            ax.plot(xy[control, 0], xy[control, 1], "k.", markersize=4)
            x0, x1 = xy[control, 0].min(), xy[control, 0].max()
            y0, y1 = xy[control, 1].min(), xy[control, 1].max()
            pad = 0.15 * max(x1 - x0, y1 - y0)
            ax.set_xlim(x0 - pad, x1 + pad)
            ax.set_ylim(y0 - pad, y1 + pad)
            ax.set_aspect("equal")
            ax.set_title("plane %d (z %.0f mm): %s" % (k, (reference if col == 0 else points)[control[0], 2], title),
                         fontsize=9)
        fig.colorbar(shown, ax=axes[row][1], label="det J")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_dihedral_histogram(histogram, summary, path, title="Dihedral angles", worst=4):
    """Writes a PNG of vtkTetrahedralMeshQuality's histograms (output 2): the counts of every
    tet's smallest and largest dihedral angle per bin (log scale), over all tets as bars and, as
    lines, for the `worst` materials with the most tets under 15 deg (summary: output 1, whose
    Tissue column names them when present), with the report's thresholds (5, 10, 15 and 165
    deg) marked."""
    start = histogram.GetColumnByName("BinStart")
    bins = [start.GetValue(b) for b in range(start.GetNumberOfTuples())]
    width = bins[1] - bins[0] if len(bins) > 1 else 180.0
    rows = range(summary.GetNumberOfRows())
    tissue = summary.GetColumnByName("Tissue")
    under = summary.GetColumnByName("TetsUnder15Deg")
    material = summary.GetColumnByName("Material")
    ranked = sorted(rows, key=lambda r: -under.GetValue(r))[:worst]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), dpi=110)
    colours = plt.get_cmap("tab10")
    for ax, prefix, label, marks, span in ((axes[0], "", "smallest", (5, 10, 15), (0.0, 90.0)),
                                           (axes[1], "MaxDihedral_", "largest", (165,), (60.0, 180.0))):
        counts = histogram.GetColumnByName(prefix + "All")
        values = [counts.GetValue(b) for b in range(counts.GetNumberOfTuples())]
        ax.bar(bins, values, width=width, align="edge", color="0.75", edgecolor="0.4", linewidth=0.3, label="all tets")
        for i, r in enumerate(ranked):
            if under.GetValue(r) == 0:
                continue
            m = material.GetValue(r)
            column = histogram.GetColumnByName("%sMaterial_%d" % (prefix, m))
            name = tissue.GetValue(r) if tissue else "material %d" % m
            ax.stairs([column.GetValue(b) for b in range(column.GetNumberOfTuples())], bins + [bins[-1] + width],
                      color=colours(i), linewidth=1.2, label="%s (%d under 15 deg)" % (name, under.GetValue(r)))
        for x in marks:
            ax.axvline(x, color="tab:red", linewidth=0.8, linestyle=":")
        ax.set_yscale("log")
        ax.set_ylim(bottom=0.8)
        ax.set_xlim(*span)
        ax.set_xlabel("%s dihedral angle of a tet [deg]" % label)
        ax.set_ylabel("tets per %g deg" % width)
    axes[0].legend(fontsize=7, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
