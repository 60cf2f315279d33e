// The blend between two control planes' maps, kept fold-free. Between planes A and B the paper's
// map is the linear combination (1 - t) A + t B by the voxel's z (Sect. 9.3.2). Both maps are
// fold-free, yet their blend can fold: on a region where A and B are affine with Jacobians
// J_A, J_B, det((1 - t) J_A + t J_B) = det J_A det((1 - t) I + t J_A^-1 J_B) vanishes at
// t = 1 / (1 - lambda) for every real negative eigenvalue lambda of J_A^-1 J_B (a local
// rotation between the planes beyond 90 deg with stretch, or a swapped pair of points untangled
// differently in the two planes). No choice of t avoids that, so the blend is repaired: on the
// common refinement of the two planes' triangulations (the overlay: CGAL's constrained
// Delaunay triangulation of both planes' edges, their crossings inserted) both maps are affine,
// hence the blend too, and its det J per triangle is exact. Where it folds for some t, the
// triangles that fold and rings of their neighbours are placed, for every t, by the barrier
// method (Untangle.h) against targets that cannot fold (the planes' Jacobians interpolated by
// rotation angle and stretch); everything else keeps the linear blend. A fold-free solution
// always exists: with every vertex off the frame free, the overlay is a triangulated disc whose
// boundary (the frame, the same in every plane) is fixed and convex, and Tutte's embedding of it
// is fold-free (Tutte 1963; Floater 2003). Plain C++.
#ifndef pamtk_personalization_PlaneBlend_h
#define pamtk_personalization_PlaneBlend_h

#include "PlaneMap.h"

#include <array>
#include <vector>

namespace pamtk
{
namespace personalization
{
/// The common refinement of two plane maps' triangulations of one frame.
struct PlaneOverlay
{
  std::vector<Point2> Patient;                ///< vertex positions (patient plane)
  std::vector<Point2> ReferenceA, ReferenceB; ///< their images under map A and map B
  std::vector<char> OnFrame;                  ///< on the frame's boundary (kept fixed)
  std::vector<std::array<int, 3>> Triangles;  ///< counter-clockwise in patient coordinates
  std::vector<char> Flat; ///< flat to rounding (IsFlat: where an edge crosses near a vertex)
  std::vector<std::array<double, 4>> JacobianA; ///< map A's Jacobian on each triangle
  std::vector<std::array<double, 4>> JacobianB; ///< map B's
};

/// The overlay of maps a and b, whose triangulations both cover `frame` (x0, x1, y0, y1), as
/// BuildPlaneMap makes them.
PlaneOverlay OverlayPlaneMaps(
  const PlaneMap& a, const PlaneMap& b, const std::array<double, 4>& frame);

/// The smallest det J of the blend (1 - t) A + t B over the overlay's triangles that are not
/// flat (from the maps' Jacobians, exact up to rounding), and how many of them fold (det J <= 0) if
/// `folded` is given.
double MinBlendDetJ(const PlaneOverlay& overlay, double t, int* folded = nullptr);

/// The triangles (not flat) whose linear blend folds for some t in (0, 1): det((1 - t) J_A + t
/// J_B), a quadratic in t, reaches <= 0 on [0, 1].
std::vector<char> FoldingTriangles(const PlaneOverlay& overlay);

/// Each triangle's target Jacobian at t: the polar decompositions J = R(theta) S of J_A and J_B
/// interpolated, theta along the shorter arc and S (symmetric positive definite) linearly, as
/// in as-rigid-as-possible shape interpolation (Alexa, Cohen-Or and Levin 2000); its det is
/// positive for every t, and it is J_A at t = 0 and J_B at t = 1.
std::vector<std::array<double, 4>> BlendTargets(const PlaneOverlay& overlay, double t);

/// The vertices of the `seeds` triangles and `rings` rings of their neighbours, off the frame.
std::vector<char> RepairRegion(
  const PlaneOverlay& overlay, const std::vector<char>& seeds, int rings);

/// The blend at t as a triangle map on the overlay: the linear blend, except the `free`
/// vertices, placed by the barrier method (Untangle.h) against BlendTargets, from `start` (the
/// free vertices' positions, e.g. the solution at a neighbouring t; null: the linear blend), at
/// most maxRounds rounds. Kinds: FrameAnchor on the frame, Auxiliary elsewhere; InvertedBefore
/// is the linear blend's folded triangles at t, MinDetJ the result's smallest det J (> 0:
/// fold-free). At t = 0 and 1 the targets are compatible, and map A or B itself is the minimum.
PlaneMap RepairedBlend(const PlaneOverlay& overlay, double t, const std::vector<char>& free,
  int maxRounds, const std::vector<Point2>* start = nullptr);
}
}

#endif
