"""The vascular-graph pipeline in Python: read centerlines, build the graph and its 1D mesh."""
import os

from .io import read_polydata, write_polydata  # noqa: F401 - pamtk.graphs' readers, as before
from .pipeline import update

from .pamtkFilters import vtkCenterlineGraphBuilder, vtkCenterlineGraphMesher

DATA_DIR = os.path.join(os.path.dirname(__file__), "data")
DEFAULT_CENTERLINES = os.path.join(DATA_DIR, "carotid_centerlines.vtp")
# VMTK's carotid image and seeds in its common, internal and external carotid, in the frame VTK's
# MetaImage reader gives it (its direction diag(-1, -1, 1) ignored).
CAROTID_IMAGE = os.path.join(DATA_DIR, "carotid.mha")
CAROTID_SEEDS = ((-90.79, 126.68, 21.7), (-78.49, 52.08, 29.0), (-102.69, 53.78, 31.7))


def image_to_hemodynamics(image, seeds):
    """The vascular chain from an image without VMTK: vtkVesselSegmentation (seeds: the first is
    the inlet) -> vtkVoronoiCenterlines (the same seed points) -> vtkCenterlineGraphBuilder ->
    vtkCenterlineGraphMesher -> vtkNetworkHemodynamics, all at their defaults. `image` is a
    vtkImageData or an algorithm producing one. Returns the updated filters by name; raises
    pamtk.pipeline.PipelineError (a RuntimeError carrying VTK's message) when one fails."""
    from .pamtkFilters import vtkNetworkHemodynamics, vtkVesselSegmentation, vtkVoronoiCenterlines

    segmentation = vtkVesselSegmentation()
    if hasattr(image, "GetOutputPort"):
        segmentation.SetInputConnection(image.GetOutputPort())
    else:
        segmentation.SetInputData(image)
    for seed in seeds:
        segmentation.AddSeed(*seed)
    centerlines = vtkVoronoiCenterlines()
    centerlines.SetInputConnection(segmentation.GetOutputPort())
    centerlines.SetSeedSelection(vtkVoronoiCenterlines.SEED_POINTS)
    centerlines.SetSourceSeedPoint(*seeds[0])
    for seed in seeds[1:]:
        centerlines.AddTargetSeedPoint(*seed)
    centerlines.SetResamplingStepLength(0.5)
    graph = vtkCenterlineGraphBuilder()
    graph.SetInputConnection(centerlines.GetOutputPort())
    mesher = vtkCenterlineGraphMesher()
    mesher.SetInputConnection(graph.GetOutputPort(0))
    flow = vtkNetworkHemodynamics()
    flow.SetInputConnection(mesher.GetOutputPort())
    update(flow, "the image-to-hemodynamics chain")
    return {"segmentation": segmentation, "centerlines": centerlines, "graph": graph, "mesh": mesher, "flow": flow}


def build_graph(centerlines, radius_array="MaximumInscribedSphereRadius", branch_length_factor=3.0,
                maximum_spacing=1.0, minimum_nodes_per_edge=3):
    """Runs vtkCenterlineGraphBuilder and vtkCenterlineGraphMesher on centerlines (vtkPolyData).

    Returns a dict of vtkPolyData: graph, nodes, tracts, mesh. Raises RuntimeError if a filter
    fails (its error message is printed by VTK).
    """
    builder = vtkCenterlineGraphBuilder()
    builder.SetInputData(centerlines)
    builder.SetRadiusArrayName(radius_array)
    builder.SetMinimumBranchLengthFactor(branch_length_factor)
    mesher = vtkCenterlineGraphMesher()
    mesher.SetInputConnection(builder.GetOutputPort(0))
    mesher.SetRadiusArrayName(radius_array)
    mesher.SetMaximumSpacing(maximum_spacing)
    mesher.SetMinimumNodesPerEdge(minimum_nodes_per_edge)
    update(mesher, "building the vascular graph")
    return {
        "graph": builder.GetOutput(0),
        "nodes": builder.GetOutput(1),
        "tracts": builder.GetOutput(2),
        "mesh": mesher.GetOutput(),
    }


def edge_table(graph):
    """The graph's edges as a list of dicts (EdgeId, StartNodeId, EndNodeId, Length, MeanRadius)."""
    cd = graph.GetCellData()
    names = ("EdgeId", "StartNodeId", "EndNodeId", "Length", "MeanRadius")
    return [{n: cd.GetArray(n).GetValue(e) for n in names} for e in range(graph.GetNumberOfCells())]


def node_table(nodes):
    """The graph's nodes as a list of dicts (NodeId, Degree, NodeType, position)."""
    pd = nodes.GetPointData()
    return [{"NodeId": pd.GetArray("NodeId").GetValue(i), "Degree": pd.GetArray("Degree").GetValue(i),
             "NodeType": ("inlet", "outlet", "junction")[pd.GetArray("NodeType").GetValue(i)],
             "Position": list(nodes.GetPoint(i))} for i in range(nodes.GetNumberOfPoints())]
