"""The vascular-graph pipeline in Python: read centerlines, build the graph and its 1D mesh."""
import os

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from .pamtkFilters import vtkCenterlineGraphBuilder, vtkCenterlineGraphMesher

DATA_DIR = os.path.join(os.path.dirname(__file__), "data")
DEFAULT_CENTERLINES = os.path.join(DATA_DIR, "carotid_centerlines.vtp")


def read_polydata(path):
    """Reads a .vtp file; raises FileNotFoundError or ValueError with the reason."""
    if not os.path.exists(path):
        raise FileNotFoundError("no such file: %s" % path)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() == 0:
        raise ValueError("%s holds no points (is it a VTK XML PolyData file?)" % path)
    return data


def write_polydata(data, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    if not writer.Write():
        raise OSError("cannot write %s" % path)
    return path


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
    if not mesher.GetExecutive().Update():
        raise RuntimeError("the vascular graph could not be built (see the VTK error above)")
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
