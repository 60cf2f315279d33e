// Sliver removal in a multi-material tetrahedral mesh (the "mesh cosmetics" of Sect. 9.3.1):
// topological flips and vertex smoothing that keep every material interface, the outer
// boundary and every material's volume exactly. Plain C++, no VTK types.
//
// What it does to a tet whose quality q = min(smallest dihedral, 180 deg - largest dihedral)
// is under the target, worst first, pass after pass until a pass changes nothing:
// - edge removal (Shewchuk 2002, "Two discrete optimization algorithms for the topological
//   improvement of tetrahedral meshes"): the m tets around an edge inside one material replaced
//   by the 2 (m - 2) tets of the best triangulation of their ring (Klincsek's dynamic programme;
//   m = 3 is the 3-2 flip);
// - the 2-3 flip of a face inside one material;
// - smoothing of a vertex inside one material (on no interface and not on the boundary): moved
//   towards its neighbours' centroid or up the worst tet's quality gradient;
// - the split of an edge inside one material at its midpoint, the new (free) vertex smoothed:
//   for a sliver whose four vertices all lie on surfaces (none may move, no flip helps).
// A change is kept only when the worst quality of the tets it touches rises. Faces between two
// materials and boundary faces are never flipped, and their vertices never move, so the
// surfaces Mesh_3 placed on the image's interfaces stay where they are; what a tet with four
// vertices on surfaces and two faces on one (a cap on a flat stretch of surface) needs is a
// surface edge flip, which this step does not do.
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
  bool EdgeRemoval = true;
  bool FaceFlips = true;
  bool Smoothing = true;
  bool EdgeSplits = true;
  /// [deg] surface edge flips where the surface bends by at most this much (0: none): a flat tet
  /// with two faces on one interface (or the boundary) over an edge goes to the other side (or
  /// is removed from the boundary), moving the surface by its thickness; and a one-tet speck
  /// of a material inside another joins it.
  double MaximumSurfaceBend = 20.0;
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
  int Passes = 0;
  double WorstBefore = 0.0; ///< smallest q [deg] of the input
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
