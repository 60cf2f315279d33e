// Uniform 1D mesh nodes on the edges of a vascular graph (the paper: "mesh nodes are added
// uniformly on each graph edge"): plain C++, no VTK.
#ifndef pamtk_GraphMesher_h
#define pamtk_GraphMesher_h

#include "Geometry.h"

#include <vector>

namespace pamtk
{
/// An edge resampled with n + 1 equally spaced nodes (n segments of length Length / n) along
/// its arc length; the first and last nodes are the edge's end points.
struct ResampledEdge
{
  std::vector<Vec3> Points;
  std::vector<double> Radii;     // interpolated linearly in arc length
  std::vector<double> Abscissas; // arc length from the edge's start
  /// Where each node lies on the input polyline: segment [k, k+1] and weight t in [0, 1].
  std::vector<int> Segments;
  std::vector<double> Weights;
  double Length = 0.0;
  double Spacing = 0.0;
};

/// The most segments one edge may have (1e8 nodes are gigabytes of arrays).
constexpr double MaximumSegmentsPerEdge = 1e8;

/// Number of segments: the smallest n with Length / n <= maximumSpacing and n + 1 >=
/// minimumNodes. Throws std::invalid_argument if maximumSpacing <= 0 or minimumNodes < 2, or
/// if n would exceed MaximumSegmentsPerEdge.
int NumberOfSegments(double length, double maximumSpacing, int minimumNodes);

/// Resamples a polyline (at least 2 points) with a radius per point.
ResampledEdge ResampleEdge(const std::vector<Vec3>& points, const std::vector<double>& radii,
  double maximumSpacing, int minimumNodes);
}

#endif
