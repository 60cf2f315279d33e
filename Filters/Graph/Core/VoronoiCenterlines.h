// Centerlines of a vessel surface by Antiga's method (as VMTK's vtkvmtkPolyDataCenterlines):
// the Voronoi diagram of the surface points from their 3D Delaunay tetrahedralization (CGAL),
// its internal vertices with the maximum inscribed sphere radius, and minimal paths on it from a
// source to each target with the cost 1/R. Plain C++, no VTK types.
#ifndef pamtk_VoronoiCenterlines_h
#define pamtk_VoronoiCenterlines_h

#include <array>
#include <cstddef>
#include <vector>

namespace pamtk
{
namespace centerlines
{
using Point = std::array<double, 3>;

/// A closed triangulated surface (outward or inward: orientation is not used).
struct Surface
{
  std::vector<Point> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::size_t CapTriangles = 0; ///< the last triangles, added by CapProfiles
};

/// The open boundary loops of a surface (point ids in order), each with its centre and mean
/// radius (mean distance of the loop's points to the centre).
struct Profile
{
  std::vector<int> Loop;
  Point Centre{ 0.0, 0.0, 0.0 };
  double MeanRadius = 0.0;
};
/// Throws std::invalid_argument naming the first point with a NaN or infinite coordinate, or a
/// triangle with a point id outside the surface. BoundaryProfiles and ComputeVoronoiDiagram
/// call it first.
void CheckSurface(const Surface& surface);

/// Throws as CheckSurface, or for a non-manifold boundary.
std::vector<Profile> BoundaryProfiles(const Surface& surface);

/// Closes every open profile by a fan of triangles around a new point at its centre (appended
/// to the points; `centreIds` receives their ids in the order of `profiles`).
Surface CapProfiles(
  const Surface& surface, const std::vector<Profile>& profiles, std::vector<int>& centreIds);

/// The seeds of PROFILES seeding (vmtkcenterlines' -seedselector openprofiles): the capped
/// profiles' centres (`centreIds`, CapProfiles'); the source is the profile `sourceProfile`
/// (< 0: the widest), the targets the profiles `targetProfiles` (empty: every other). Throws
/// std::invalid_argument for fewer than 2 profiles, a profile that does not exist, or a target
/// that is the source.
void ProfileSeeds(const std::vector<Profile>& profiles, const std::vector<int>& centreIds,
  int sourceProfile, const std::vector<int>& targetProfiles, int& source,
  std::vector<int>& targets);

/// The internal Voronoi diagram: the circumcentres of the Delaunay tets whose circumcentre lies
/// inside the surface, each with its radius (the distance to its tet's vertices: the maximum
/// inscribed sphere), and the Voronoi edges between tets sharing a facet.
struct VoronoiDiagram
{
  std::vector<Point> Vertices;
  std::vector<double> Radius;
  std::vector<std::array<int, 2>> Edges;
  /// Per surface point, its pole: the internal Voronoi vertex of largest radius among the tets
  /// incident to the point (-1 when none is internal).
  std::vector<int> Poles;
};
/// Throws std::invalid_argument as CheckSurface, for fewer than 4 points, a surface that is not
/// closed, not manifold, inconsistently oriented or self-intersecting, or no internal Voronoi
/// vertex.
VoronoiDiagram ComputeVoronoiDiagram(const Surface& closed);

struct CenterlineOptions
{
  /// Laplacian smoothing passes over each path's interior points (0: the raw Voronoi path).
  int SmoothingIterations = 10;
  double SmoothingFactor = 0.5;
  /// Uniform resampling step along each line (0: none).
  double ResamplingStep = 0.0;
  /// Start and end each line at the seed points themselves (VMTK appends its cap centres);
  /// false: at their poles (VMTK's lines between surface point seeds).
  bool AppendSeedPoints = true;
};

/// One centerline: points from the source seed to a target seed and their radii.
struct Centerline
{
  std::vector<Point> Points;
  std::vector<double> Radius;
};

/// Minimal paths (Dijkstra, each Voronoi edge costing its length times the mean of 1/R at its
/// ends, the discrete form of VMTK's integral of 1/R) from the source seed's pole to each
/// target seed's pole; with AppendSeedPoints each line starts at the source seed and ends at the
/// target seed (as VMTK appends its cap centres, with their poles' radii). Throws
/// std::invalid_argument naming a seed without a pole or a target unreachable from the source.
std::vector<Centerline> ComputeCenterlines(const Surface& closed, const VoronoiDiagram& voronoi,
  int source, const std::vector<int>& targets, const CenterlineOptions& options);
}
}

#endif
