"""Pictures of pamtk results, rendered off-screen with matplotlib (no display needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import cm  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection  # noqa: E402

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
