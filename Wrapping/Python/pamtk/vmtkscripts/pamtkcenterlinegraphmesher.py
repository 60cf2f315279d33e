"""pamtkcenterlinegraphmesher: vtkCenterlineGraphMesher, a vascular graph -> its 1D mesh (uniform
nodes along every edge, the graph's nodes kept)."""
from . import _script


class pamtkCenterlineGraphMesher(_script.FilterScript):
    ScriptName = "pamtkcenterlinegraphmesher"
    ScriptDoc = ("mesh a vascular graph in 1D (vtkCenterlineGraphMesher): uniform nodes along every "
                 "edge, at most the given spacing apart, the graph's nodes shared")
    Filter = "vtkCenterlineGraphMesher"
    Inputs = (_script.Data("Network", "i", "vtkPolyData", "the input graph (pamtkcenterlinegraph's)",
                           io="vmtksurfacereader"),)
    Options = (
        _script.Option("MaximumSpacing", "spacing", "float", "largest node spacing along an edge "
                       "(input units)", range="(1e-6,)"),
        _script.Option("MinimumNodesPerEdge", "minimumnodes", "int", "fewest nodes per edge, its two "
                       "graph nodes included", range="(2,)"),
        _script.Option("RadiusArrayName", "radiusarray", "str", "name of the graph's point array of radii"),
    )
    Outputs = (_script.Data("Network", "o", "vtkPolyData", "the 1D mesh: point data radius and "
                            "abscissa, cell data EdgeId and the edge's parameters", io="vmtksurfacewriter"),)
    Passed = ("RadiusArrayName",)
