// The vascular graph of Sect. 9.4.1 of the paper, built from centerlines: plain C++, no VTK.
#ifndef pamtk_CenterlineGraph_h
#define pamtk_CenterlineGraph_h

#include "Geometry.h"

#include <string>
#include <vector>

namespace pamtk
{
/// One centerline: an ordered set of points a_i with maximum inscribed sphere radii r_i,
/// running from an inlet to an outlet (VMTK's convention).
struct Centerline
{
  std::vector<Vec3> Points;
  std::vector<double> Radii;
};

enum class NodeType : int
{
  Inlet = 0,
  Outlet = 1,
  Junction = 2
};

struct GraphNode
{
  Vec3 Position{ 0.0, 0.0, 0.0 };
  double Radius = 0.0;
  int Degree = 0;
  NodeType Type = NodeType::Junction;
};

/// An edge: the merged centerline geometry between two nodes, oriented in the direction of
/// the centerline that created it (inlet to outlet). Points.front() and Points.back() are the
/// positions of StartNode and EndNode.
struct GraphEdge
{
  int StartNode = -1;
  int EndNode = -1;
  std::vector<Vec3> Points;
  std::vector<double> Radii;
  double Length() const { return PolylineLength(this->Points); }
  double MeanRadius() const { return LengthWeightedMean(this->Points, this->Radii); }
};

/// A run of consecutive points of one input centerline lying on one graph edge, or inside the
/// sphere of one junction (VMTK's "tract", blanked at bifurcations). Point indices refer to
/// the input centerline as given (before repeated points were dropped); FirstPoint..LastPoint
/// inclusive; neighbouring tracts share their boundary point.
struct CenterlineTract
{
  int CenterlineId = -1;
  int TractId = -1;
  int EdgeId = -1;     // the edge, or -1 for a blanked tract
  int JunctionId = -1; // the junction node of a blanked tract, else -1
  int FirstPoint = 0;
  int LastPoint = 0;
};

struct VascularGraph
{
  std::vector<GraphNode> Nodes;
  std::vector<GraphEdge> Edges;
  std::vector<CenterlineTract> Tracts;
  /// Input centerlines that were ignored because they have fewer than 2 distinct points.
  std::vector<int> IgnoredCenterlines;
  /// Number of connected components of the graph.
  int NumberOfComponents = 0;
};

struct CenterlineGraphOptions
{
  /// Root centerline; -1 picks the line whose first point has the largest radius.
  int RootCenterlineId = -1;
  /// Delta = MinimumBranchLengthFactor x R(x): the minimal branch length (paper: 2 to 4).
  double MinimumBranchLengthFactor = 3.0;
  /// The short-branch rule removes every stub (a terminal edge) shorter than Delta. Real
  /// outlets can be that short (Aneurisk C0015: a 2.1 mm branch of radius 1.3 mm), and an
  /// outlet lost is a boundary condition lost, so by default a short stub is removed only
  /// when its tip lies within Delta of another inlet or outlet (one opening reached twice);
  /// false applies the rule to every stub.
  bool PreserveOpenings = true;
  /// Tracts: the points of a centerline within a junction's sphere (radius of the node) form a
  /// blanked tract of their own, as vmtkbranchextractor does; false: one tract per edge.
  bool BlankJunctions = true;
};

/// Builds the graph. Throws std::invalid_argument with a message that names the problem (and
/// the centerline and point) for empty input, NaN coordinates, non-positive or NaN radii,
/// mismatched sizes or an invalid option.
VascularGraph BuildCenterlineGraph(
  const std::vector<Centerline>& centerlines, const CenterlineGraphOptions& options);
}

#endif
