// The tetrahedral mesh every pamtk core exchanges (plain C++, no VTK types).
// Filters/Common/pamtkTetMeshConversion.h converts vtkUnstructuredGrid.
#ifndef pamtk_TetMesh_h
#define pamtk_TetMesh_h

#include "Vec3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace pamtk
{
struct TetMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<int, 4>> Tets; ///< positively oriented (right-handed b-a, c-a, d-a)
  std::vector<int> Materials;           ///< the label of each tet (empty: none)
};

/// A tet is flat (degenerate to rounding) when |6 V| <= FlatTetTolerance x (its longest edge)^3:
/// a relative test, independent of the mesh's unit. A regular tet has 6 V / L^3 = 0.71 and a
/// sliver of 0.1 deg dihedral angles about 1e-3; a tet flat to rounding (its det from
/// differences of coordinates of size x) about 1e-16 x / L, flipped by orientation as easily
/// as kept, so a test of V > 0 alone passes it half the time.
constexpr double FlatTetTolerance = 1e-10;

/// 6 V of a tet (positive when right-handed) and its longest edge.
struct TetMeasure
{
  double SixVolume = 0.0;
  double LongestEdge = 0.0;
  bool Flat() const
  {
    return !(std::abs(this->SixVolume) >
      FlatTetTolerance * this->LongestEdge * this->LongestEdge * this->LongestEdge);
  }
};

inline TetMeasure MeasureTet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  TetMeasure m;
  m.SixVolume = SixSignedVolume(a, b, c, d);
  // One square root (the largest of the squares: the same double as the largest distance).
  const auto square = [](const Vec3& e) { return Dot(e, e); };
  m.LongestEdge = std::sqrt(std::max(
    { square(a - b), square(a - c), square(a - d), square(b - c), square(b - d), square(c - d) }));
  return m;
}

/// The measure of tet t of a mesh.
inline TetMeasure MeasureTet(const TetMesh& mesh, std::size_t t)
{
  const auto& v = mesh.Tets[t];
  return MeasureTet(mesh.Points[std::size_t(v[0])], mesh.Points[std::size_t(v[1])],
    mesh.Points[std::size_t(v[2])], mesh.Points[std::size_t(v[3])]);
}
}

#endif
