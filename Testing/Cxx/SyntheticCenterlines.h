// Synthetic centerlines with a known graph, for tests and benchmarks: binary trees in which
// every root-to-leaf path is one centerline (as VMTK writes them), sampled independently per
// centerline with small noise, so that shared parts coincide only approximately.
#ifndef pamtk_SyntheticCenterlines_h
#define pamtk_SyntheticCenterlines_h

#include "CenterlineGraph.h"

#include <vector>

namespace pamtk::testing
{
struct SyntheticTree
{
  std::vector<Centerline> Centerlines;
  std::vector<Vec3> Bifurcations;        // the true junctions
  std::vector<double> BifurcationRadius; // the parent's radius at each junction
  double TotalLength = 0.0;              // sum of the true segment lengths
  int Outlets = 0;
};

struct SyntheticTreeOptions
{
  int Levels = 3;                 // bifurcation levels: 2^Levels outlets
  double RootLength = 40.0;       // mm
  double RootRadius = 3.0;        // mm
  double LengthRatio = 0.8;       // daughter / parent
  double RadiusRatio = 0.8;       // daughter / parent
  double HalfAngleDegrees = 35.0; // between each daughter and the parent's axis
  double SpacingOverRadius = 0.3; // point spacing along a centerline / local radius
  double NoiseOverRadius = 0.03;  // standard deviation of the lateral noise / local radius
  int PointsPerCenterline = 0;    // > 0: exactly this many points per centerline, uniform
  int MaximumCenterlines = 0;     // > 0: keep only the first paths (for benchmarks)
  unsigned Seed = 1;
};

SyntheticTree MakeSyntheticTree(const SyntheticTreeOptions& options);

/// A straight polyline from a to b, radius r, about `spacing` between points.
Centerline MakeStraightLine(const Vec3& a, const Vec3& b, double r, double spacing);

/// Appends the points of `tail` to `head` (dropping tail's first point if it repeats).
void AppendLine(Centerline& head, const Centerline& tail);
}

#endif
