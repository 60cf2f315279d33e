// The piecewise affine map of one control plane (the paper's Sect. 9.3.2): the Delaunay
// triangulation of the patient points plus frame anchors, the same topology on the reference
// points, one affine map per triangle; auxiliary points placed by variational untangling
// (Garanzha et al. 2021, Untangle.h) where the reference triangulation folds, those away from
// the folds left on the plain map. Plain C++, no VTK types.
#ifndef pamtk_personalization_PlaneMap_h
#define pamtk_personalization_PlaneMap_h

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace pamtk
{
namespace personalization
{
using Point2 = std::array<double, 2>;

/// One control plane: the plane's position along the body axis in the patient (output) and
/// reference (input) images, and paired in-plane points (x, y), same count and order.
struct ControlPlane
{
  double PatientPosition = 0.0;
  double ReferencePosition = 0.0;
  std::vector<Point2> Patient;
  std::vector<Point2> Reference;
};

/// The in-plane domain: the output image's box [x0, x1] x [y0, y1] (pixel centres). Its corners
/// and edge midpoints are frame anchors mapped to themselves, so every pixel is covered.
struct PlaneMapOptions
{
  std::array<double, 4> Frame{ 0.0, 1.0, 0.0, 1.0 }; ///< x0, x1, y0, y1
  /// Auxiliary points for untangling: the midpoint of every edge joining two control points,
  /// plus a grid of this spacing (0: a twentieth of the frame's larger side) kept half a
  /// spacing away from the control points.
  double AuxiliaryGridSpacing = 0.0;
  int MaxUntangleRounds = 200; ///< rounds of the eps schedule
};

/// The Jacobian (J00, J01, J10, J11) of the affine map taking triangle (a, b, c) to (ra, rb, rc):
/// J = [rb - ra, rc - ra] [b - a, c - a]^-1, so r = ra + J (p - a).
std::array<double, 4> AffineJacobian(const Point2& a, const Point2& b, const Point2& c,
  const Point2& ra, const Point2& rb, const Point2& rc);

/// A triangle flat to rounding: |twice its area| <= FlatTriangleTolerance x its longest edge^2
/// (e.g. where the overlay of two triangulations crosses an edge next to a vertex). Its det J
/// is rounding noise: it carries no pixel and no energy.
constexpr double FlatTriangleTolerance = 1e-12;
bool IsFlat(const Point2& a, const Point2& b, const Point2& c);

/// Vertex kinds, in the order of PlaneMap's vertices.
enum class VertexKind : int
{
  Control = 0,
  FrameAnchor = 1,
  Auxiliary = 2
};

struct PlaneMap
{
  std::vector<Point2> Patient;   ///< vertex positions in the patient plane
  std::vector<Point2> Reference; ///< their images in the reference plane
  std::vector<VertexKind> Kinds;
  std::vector<std::array<int, 3>> Triangles; ///< counter-clockwise in patient coordinates
  int InvertedBefore = 0;  ///< reference triangles (not flat) with det J <= 0 before untangling
  int InvertedAfter = 0;   ///< and after (0 unless an error was thrown)
  int AuxiliaryPoints = 0; ///< added by untangling
  double MinDetJ = 0.0;    ///< smallest det J (reference area / patient area), flat ones skipped

  /// det J of triangle t: its reference area over its patient area (signed).
  double DetJ(std::size_t t) const;
  /// Whether triangle t is flat to rounding in the patient plane (IsFlat).
  bool IsFlat(std::size_t t) const;
};

/// Builds the map of one plane. Throws std::invalid_argument naming the problem: unequal point
/// counts, fewer than 3 points, collinear points, duplicate patient points (two control points
/// at one patient position cannot map to two reference positions), a control point outside the
/// frame, non-finite values, or a fold that untangling cannot remove (naming the points).
PlaneMap BuildPlaneMap(const ControlPlane& plane, const PlaneMapOptions& options);

/// A regular in-plane grid of pixel centres x0 + i dx, y0 + j dy.
struct PlaneGrid
{
  double X0 = 0.0, Y0 = 0.0, Dx = 1.0, Dy = 1.0;
  int Nx = 0, Ny = 0;
};

/// The map sampled at every pixel of the grid (row-major, i fastest): the reference position and
/// the map's Jacobian (J00, J01, J10, J11) of the triangle holding the pixel (flat triangles
/// skipped: their neighbours hold the pixel). Pixels outside every triangle (outside the frame)
/// take the nearest triangle's affine map.
struct SampledPlaneMap
{
  std::vector<Point2> Reference;
  std::vector<std::array<double, 4>> Jacobian;
};
SampledPlaneMap SampleOnGrid(const PlaneMap& map, const PlaneGrid& grid);

/// The pixels inside the map's triangles (not flat) only, each passed to `set` with its
/// row-major index, reference position and Jacobian; the others are left alone.
using PixelSink = std::function<void(std::size_t, const Point2&, const std::array<double, 4>&)>;
void SampleInside(const PlaneMap& map, const PlaneGrid& grid, const PixelSink& set);
}
}

#endif
