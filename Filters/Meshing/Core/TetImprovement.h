// Sliver removal in a multi-material tetrahedral mesh (the "mesh cosmetics" of Sect. 9.3.1):
// topological flips and vertex smoothing that keep every material and its volume: interfaces
// and the outer boundary stay exactly where they are with MaximumSurfaceBend = 0; otherwise
// vertices slide along them (volumes kept exactly) and surface edge flips move them by a
// sliver's thickness where they bend little. Plain C++, no VTK types.
//
// What it does to a tet whose quality q = min(smallest dihedral, 180 deg - largest dihedral)
// is under the target, worst first, pass after pass until a pass changes nothing (then the same
// on the neighbourhoods of the tets left, up to a higher target, and again on all):
// - edge removal (Shewchuk 2002, "Two discrete optimization algorithms for the topological
//   improvement of tetrahedral meshes"): the m tets around an edge inside one material replaced
//   by the 2 (m - 2) tets of the best triangulation of their ring (Klincsek's dynamic programme;
//   m = 3 is the 3-2 flip);
// - the 2-3 flip of a face inside one material;
// - smoothing of a vertex inside one material (on no interface and not on the boundary): moved
//   towards its neighbours' centroid or up the worst tet's quality gradient;
// - the split of an edge inside one material at its midpoint, the new (free) vertex smoothed:
//   for a sliver whose four vertices all lie on surfaces (no flip helps);
// and, where a surface bends by at most MaximumSurfaceBend (0 keeps every surface as it is):
// - sliding a vertex on one surface (between two materials, or on the outer boundary) along it,
//   the same search in its tangent plane, each position corrected along the surface's normal so
//   that both materials' volumes stay exactly the same;
// - sliding a vertex on a feature curve (where three materials meet, or two and the outside)
//   along it: the search on the line that keeps all three volumes exactly;
// - surface edge flips: a flat tet with two faces on one surface over an edge goes to the
//   material on their other side (or is removed from the boundary), and a one-tet speck of a
//   material joins the material around it;
// - the split of an edge on a surface or feature curve at its midpoint (each tet around it into
//   two of its own material: the surface and every volume stay exactly, only its triangles
//   change), the new vertex sliding along its surface where it may: for a tet filling a fold
//   of a surface bent by more than MaximumSurfaceBend, two of its faces on the surface over an
//   edge too long for the fold.
// A change is kept only when the worst quality of the tets it touches rises. Faces between two
// materials and boundary faces are flipped only by the surface edge flips; vertices where four
// or more sheets meet (corners) never move.
#ifndef pamtk_TetImprovement_h
#define pamtk_TetImprovement_h

#include "TetMesh.h"

#include <functional>

namespace pamtk::meshing
{
struct ImprovementOptions
{
  /// [deg] tets with q = min(smallest dihedral, 180 - largest dihedral) under it are worked on.
  double TargetAngle = 15.0;
  int MaximumPasses = 30;
  /// [deg] when tets are left under the target, the tets sharing a vertex with them are worked
  /// on up to the target plus this margin (making room), then the rest again; up to three
  /// rounds (0: none).
  double NeighbourhoodMargin = 10.0;
  bool EdgeRemoval = true;
  bool FaceFlips = true;
  bool Smoothing = true;
  bool EdgeSplits = true;
  /// [deg] surface edge flips where the surface bends by at most this much (0: none): a flat tet
  /// with two faces on one interface (or the boundary) over an edge goes to the other side (or
  /// is removed from the boundary), moving the surface by its thickness; and a one-tet speck
  /// of a material inside another joins it.
  double MaximumSurfaceBend = 20.0;
  /// Vertices on one surface (not on a feature curve, where surfaces meet) slide along it where
  /// its faces around them lie within MaximumSurfaceBend of their mean normal, each move
  /// corrected along that normal so that both materials' volumes stay the same.
  bool SurfaceSmoothing = true;
  /// Vertices on a feature curve where three sheets meet (three materials, or two and the
  /// outside; not at a corner) slide along it where it turns by at most MaximumSurfaceBend and
  /// each sheet's faces around them lie within it of the sheet's mean normal, along the one
  /// direction that keeps every material's volume exactly.
  bool CurveSmoothing = true;
  /// Largest ring of an edge removal (tets around the edge).
  int MaximumRing = 7;
};

struct ImprovementResult
{
  long EdgeRemovals = 0;
  long FaceFlips = 0;
  long SmoothedVertices = 0;
  long EdgeSplits = 0;
  long SurfaceEdgeFlips = 0; ///< and specks absorbed
  int Passes = 0;            ///< over all tets and over neighbourhoods
  double WorstBefore = 0.0;  ///< smallest q [deg] of the input
  double WorstAfter = 0.0;
  long BadBefore = 0; ///< tets with q under the target
  long BadAfter = 0;
};

/// Improves mesh in place (its tets positively oriented; Materials empty for one material).
/// The number of tets may change; points are only added (edge splits' midpoints, after the input's
/// points). Flat tets (to rounding) are accepted as the worst (q = -1). Throws
/// std::invalid_argument for a tet naming a point out of range or an inverted tet.
ImprovementResult ImproveTetMesh(TetMesh& mesh, const ImprovementOptions& options = {},
  const std::function<void(double)>& progress = {});

/// q of a tet = min(smallest dihedral angle, 180 - largest) [deg]; 0 or less when flat or
/// inverted.
double TetShapeQuality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
}

#endif
