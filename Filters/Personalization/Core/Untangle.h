// Foldover-free 2D triangle maps by the barrier method of Garanzha et al. 2021 ("Foldover-free
// maps in 50 lines of code", ACM TOG 40(4)): the plane maps' auxiliary points and the repair of
// a folding blend between planes use it. Plain C++, no VTK types.
#ifndef pamtk_personalization_Untangle_h
#define pamtk_personalization_Untangle_h

#include "PlaneMap.h"

#include <array>
#include <cstddef>
#include <vector>

namespace pamtk
{
namespace personalization
{
/// Moves the reference positions of the vertices with free[v] != 0 (the others stay) to minimise
/// the regularized barrier energy sum_t A_t f_eps(J_t),
/// f = (1 - theta) tr(J^T J) / chi(det J, eps) + theta (det J^2 + 1) / chi(det J, eps),
/// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, theta = 1/128, J_t the map of triangle t (patient
/// -> reference), A_t its patient area, over the triangles that have a free vertex (flat ones,
/// IsFlat, skipped); eps follows
/// the paper's schedule (their Listing 1) for at most maxRounds rounds of L-BFGS (LBFGS++), and
/// stops once every det J > 0 and a round changes the energy by less than `tolerance`
/// (relative; the paper's 1e-3 suffices to untangle, a smaller one converges further). Triangles
/// counter-clockwise in patient coordinates. Returns the smallest det J over those triangles at the
/// end (> 0: untangled; a fold-free map with the fixed vertices must exist for that, e.g. fixed
/// vertices on a convex boundary, Tutte's theorem). With `targets` (one 2x2 matrix per triangle,
/// row-major, det > 0), J is measured against the target shape instead of the patient triangle: J_t
/// = (reference edges) (targets_t patient edges)^-1, so the energy is least where each triangle's
/// map equals its target.
double UntangleFreeVertices(const std::vector<Point2>& patient, std::vector<Point2>& reference,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<char>& free, int maxRounds,
  const std::vector<std::array<double, 4>>* targets = nullptr, double tolerance = 1e-3);

/// The vertices of the triangles flagged in `seeds` and `rings` rings of their neighbours (the
/// region a local untangling moves).
std::vector<char> Neighbourhood(std::size_t vertices,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<char>& seeds, int rings);
}
}

#endif
