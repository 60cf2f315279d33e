"""pamtkcenterlinegraph: vtkCenterlineGraphBuilder, VMTK centerlines -> a connected vascular graph
with shared junction points (vmtk#324): coinciding parts merged, split at the branching points,
branches shorter than a factor of the radius merged."""
from . import _script


class pamtkCenterlineGraph(_script.FilterScript):
    ScriptName = "pamtkcenterlinegraph"
    ScriptDoc = ("build the vascular graph of centerlines (vtkCenterlineGraphBuilder): one polyline "
                 "per edge, one shared point per node (inlet, outlet or junction)")
    Filter = "vtkCenterlineGraphBuilder"
    Inputs = (_script.Data("Centerlines", "i", "vtkPolyData",
                           "the input centerlines (one polyline per inlet-outlet path)", io="vmtksurfacereader"),)
    Options = (
        _script.Option("RadiusArrayName", "radiusarray", "str",
                       "name of the array where radius values of maximal inscribed spheres are stored"),
        _script.Option("RootCenterlineId", "rootid", "int",
                       "the root centerline (index among the input lines); -1: the line whose first "
                       "point has the largest radius", range="(-1,)"),
        _script.Option("MinimumBranchLengthFactor", "branchlengthfactor", "float",
                       "branches shorter than this factor x the local radius are merged (the paper: 2 to 4)",
                       range="(0.0,10.0)"),
        _script.Option("PreserveOpenings", "preserveopenings", "bool",
                       "keep short stubs that end at a distinct inlet or outlet"),
        _script.Option("BlankJunctions", "blankjunctions", "bool",
                       "tracts: blank the points within each junction's sphere, as vmtkbranchextractor does"),
        _script.Option("GroupIdsArrayName", "groupidsarray", "str", "tracts: name of the group ids array"),
        _script.Option("CenterlineIdsArrayName", "centerlineidsarray", "str",
                       "tracts: name of the centerline ids array"),
        _script.Option("TractIdsArrayName", "tractidsarray", "str", "tracts: name of the tract ids array"),
        _script.Option("BlankingArrayName", "blankingarray", "str", "tracts: name of the blanking array"),
    )
    Outputs = (
        _script.Data("Network", "o", "vtkPolyData", "the graph: one polyline per edge, cell data EdgeId, "
                     "StartNodeId, EndNodeId, Length, MeanRadius; point data RadiusArrayName",
                     io="vmtksurfacewriter"),
        _script.Data("Nodes", "nodes", "vtkPolyData", "the nodes: one vertex each, point data NodeId, "
                     "Degree, NodeType (0 inlet, 1 outlet, 2 junction)", port=1, io="vmtksurfacewriter"),
        _script.Data("Centerlines", "tracts", "vtkPolyData", "the input centerlines split into tracts, "
                     "with vmtkbranchextractor's arrays", port=2, io="vmtksurfacewriter"),
    )
    Passed = ("RadiusArrayName", "GroupIdsArrayName", "CenterlineIdsArrayName", "TractIdsArrayName",
              "BlankingArrayName")

    def Finish(self, algorithm):
        types = [int(t) for t in _values(self.Nodes, "NodeType")]
        self.PrintLog("Graph: %d edges, %d nodes (%d inlet, %d outlets, %d junctions)."
                      % (self.Network.GetNumberOfCells(), len(types), types.count(0), types.count(1),
                         types.count(2)))


def _values(data, name):
    array = data.GetPointData().GetArray(name)
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())] if array else []
