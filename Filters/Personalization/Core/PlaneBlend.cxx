#include "PlaneBlend.h"
#include "Untangle.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace pamtk
{
namespace personalization
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
/// Which vertex of each plane map an overlay vertex is (-1: a crossing of two edges).
struct Origin
{
  int A = -1, B = -1;
};
template <class Info>
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K,
  CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_with_info_2<Info, K>,
    CGAL::Constrained_triangulation_face_base_2<K>>,
  CGAL::Exact_predicates_tag>;

/// The edges of a triangulation, each once.
std::set<std::pair<int, int>> Edges(const std::vector<std::array<int, 3>>& triangles)
{
  std::set<std::pair<int, int>> edges;
  for (const auto& tri : triangles)
    for (int k = 0; k < 3; ++k)
      edges.insert({ std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3]) });
  return edges;
}

/// A plane map's triangulation for point location: its points, every edge a constraint (so the
/// CDT is exactly the map's triangulation).
class Locator
{
public:
  explicit Locator(const PlaneMap& map)
    : Map(map)
  {
    std::vector<Cdt<int>::Vertex_handle> handles;
    for (std::size_t v = 0; v < map.Patient.size(); ++v)
    {
      handles.push_back(
        this->Triangulation.insert(K::Point_2(map.Patient[v][0], map.Patient[v][1])));
      handles.back()->info() = int(v);
    }
    for (const auto& e : Edges(map.Triangles))
      this->Triangulation.insert_constraint(
        handles[std::size_t(e.first)], handles[std::size_t(e.second)]);
  }

  /// The affine map (reference = R + J (p - P)) of the triangle holding p: P, R, J.
  void Affine(const Point2& p, Point2& P, Point2& R, std::array<double, 4>& J) const
  {
    auto f = this->Triangulation.locate(K::Point_2(p[0], p[1]));
    if (this->Triangulation.is_infinite(f)) // off the frame by rounding: the finite neighbour
      f = f->neighbor(f->index(this->Triangulation.infinite_vertex()));
    const int i0 = f->vertex(0)->info(), i1 = f->vertex(1)->info(), i2 = f->vertex(2)->info();
    const Point2 &a = this->Map.Patient[i0], &ra = this->Map.Reference[i0];
    J = AffineJacobian(a, this->Map.Patient[i1], this->Map.Patient[i2], ra, this->Map.Reference[i1],
      this->Map.Reference[i2]);
    P = a;
    R = ra;
  }

private:
  const PlaneMap& Map;
  Cdt<int> Triangulation;
};

Point2 Apply(const Point2& P, const Point2& R, const std::array<double, 4>& J, const Point2& p)
{
  return { R[0] + J[0] * (p[0] - P[0]) + J[1] * (p[1] - P[1]),
    R[1] + J[2] * (p[0] - P[0]) + J[3] * (p[1] - P[1]) };
}

/// Converged well past untangling, so that the repaired map changes continuously with t.
constexpr double BlendTolerance = 1e-8;

double Det(const std::array<double, 4>& A, const std::array<double, 4>& B, double t)
{
  const double u = 1.0 - t;
  const double j0 = u * A[0] + t * B[0], j1 = u * A[1] + t * B[1], j2 = u * A[2] + t * B[2],
               j3 = u * A[3] + t * B[3];
  return j0 * j3 - j1 * j2;
}
}

PlaneOverlay OverlayPlaneMaps(
  const PlaneMap& a, const PlaneMap& b, const std::array<double, 4>& frame)
{
  Cdt<Origin> cdt;
  std::vector<Cdt<Origin>::Vertex_handle> ha, hb;
  for (std::size_t v = 0; v < a.Patient.size(); ++v)
  {
    ha.push_back(cdt.insert(K::Point_2(a.Patient[v][0], a.Patient[v][1])));
    ha.back()->info().A = int(v);
  }
  for (std::size_t v = 0; v < b.Patient.size(); ++v)
  {
    hb.push_back(cdt.insert(K::Point_2(b.Patient[v][0], b.Patient[v][1])));
    hb.back()->info().B = int(v);
  }
  for (const auto& e : Edges(a.Triangles))
    cdt.insert_constraint(ha[std::size_t(e.first)], ha[std::size_t(e.second)]);
  for (const auto& e : Edges(b.Triangles))
    cdt.insert_constraint(hb[std::size_t(e.first)], hb[std::size_t(e.second)]);

  PlaneOverlay overlay;
  std::map<Cdt<Origin>::Vertex_handle, int> index;
  const double size = std::max(frame[1] - frame[0], frame[3] - frame[2]);
  const double tolerance = 1e-9 * size;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
  {
    index[v] = int(overlay.Patient.size());
    const Point2 p{ v->point().x(), v->point().y() };
    overlay.Patient.push_back(p);
    overlay.OnFrame.push_back(std::abs(p[0] - frame[0]) <= tolerance ||
      std::abs(p[0] - frame[1]) <= tolerance || std::abs(p[1] - frame[2]) <= tolerance ||
      std::abs(p[1] - frame[3]) <= tolerance);
  }
  const std::size_t n = overlay.Patient.size();
  overlay.ReferenceA.assign(n, { 0.0, 0.0 });
  overlay.ReferenceB.assign(n, { 0.0, 0.0 });
  std::vector<char> done(n, 0);
  const Locator locateA(a), locateB(b);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    const std::array<int, 3> tri{ index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)] };
    overlay.Triangles.push_back(tri);
    const Point2 &p0 = overlay.Patient[tri[0]], &p1 = overlay.Patient[tri[1]],
                 &p2 = overlay.Patient[tri[2]];
    overlay.Flat.push_back(IsFlat(p0, p1, p2));
    // The face lies in one triangle of each map: the one holding its centroid.
    const Point2 centroid{ (p0[0] + p1[0] + p2[0]) / 3.0, (p0[1] + p1[1] + p2[1]) / 3.0 };
    Point2 PA, RA, PB, RB;
    std::array<double, 4> JA, JB;
    locateA.Affine(centroid, PA, RA, JA);
    locateB.Affine(centroid, PB, RB, JB);
    overlay.JacobianA.push_back(JA);
    overlay.JacobianB.push_back(JB);
    for (int k = 0; k < 3; ++k)
    {
      const int v = tri[k];
      if (done[std::size_t(v)])
        continue;
      done[std::size_t(v)] = 1;
      const Origin& o = f->vertex(k)->info();
      // A map's own vertex takes its own value; any other point the face's affine map.
      overlay.ReferenceA[std::size_t(v)] =
        o.A >= 0 ? a.Reference[std::size_t(o.A)] : Apply(PA, RA, JA, overlay.Patient[v]);
      overlay.ReferenceB[std::size_t(v)] =
        o.B >= 0 ? b.Reference[std::size_t(o.B)] : Apply(PB, RB, JB, overlay.Patient[v]);
    }
  }
  return overlay;
}

double MinBlendDetJ(const PlaneOverlay& overlay, double t, int* folded)
{
  double m = std::numeric_limits<double>::infinity();
  int count = 0;
  for (std::size_t f = 0; f < overlay.Triangles.size(); ++f)
  {
    if (overlay.Flat[f])
      continue;
    const double d = Det(overlay.JacobianA[f], overlay.JacobianB[f], t);
    m = std::min(m, d);
    count += d <= 0.0;
  }
  if (folded)
    *folded = count;
  return m;
}

std::vector<char> FoldingTriangles(const PlaneOverlay& overlay)
{
  std::vector<char> folds(overlay.Triangles.size(), 0);
  for (std::size_t f = 0; f < overlay.Triangles.size(); ++f)
  {
    if (overlay.Flat[f])
      continue;
    // det(M + t N) = det M + t (M00 N11 + M11 N00 - M01 N10 - M10 N01) + t^2 det N.
    const auto &M = overlay.JacobianA[f], &B = overlay.JacobianB[f];
    const std::array<double, 4> N{ B[0] - M[0], B[1] - M[1], B[2] - M[2], B[3] - M[3] };
    const double c0 = M[0] * M[3] - M[1] * M[2];
    const double c1 = M[0] * N[3] + M[3] * N[0] - M[1] * N[2] - M[2] * N[1];
    const double c2 = N[0] * N[3] - N[1] * N[2];
    double m = std::min(c0, c0 + c1 + c2);
    if (c2 > 0.0)
    {
      const double t = -c1 / (2.0 * c2);
      if (t > 0.0 && t < 1.0)
        m = std::min(m, c0 + t * (c1 + t * c2));
    }
    folds[f] = m <= 0.0;
  }
  return folds;
}

std::vector<std::array<double, 4>> BlendTargets(const PlaneOverlay& overlay, double t)
{
  // J = R(theta) S: theta = atan2(J10 - J01, J00 + J11), S = R^T J.
  const auto polar = [](const std::array<double, 4>& J, double& theta, std::array<double, 4>& S)
  {
    theta = std::atan2(J[2] - J[1], J[0] + J[3]);
    const double c = std::cos(theta), s = std::sin(theta);
    S = { c * J[0] + s * J[2], c * J[1] + s * J[3], -s * J[0] + c * J[2], -s * J[1] + c * J[3] };
    const double offDiagonal = 0.5 * (S[1] + S[2]); // symmetric up to rounding
    S[1] = S[2] = offDiagonal;
  };
  std::vector<std::array<double, 4>> targets(overlay.Triangles.size());
  for (std::size_t f = 0; f < overlay.Triangles.size(); ++f)
  {
    double ta = 0.0, tb = 0.0;
    std::array<double, 4> Sa, Sb;
    polar(overlay.JacobianA[f], ta, Sa);
    polar(overlay.JacobianB[f], tb, Sb);
    double turn = std::remainder(tb - ta, 2.0 * M_PI); // the shorter arc, in [-pi, pi]
    const double theta = ta + t * turn, c = std::cos(theta), s = std::sin(theta);
    std::array<double, 4> S;
    for (int i = 0; i < 4; ++i)
      S[std::size_t(i)] = (1.0 - t) * Sa[std::size_t(i)] + t * Sb[std::size_t(i)];
    targets[f] = { c * S[0] - s * S[2], c * S[1] - s * S[3], s * S[0] + c * S[2],
      s * S[1] + c * S[3] };
  }
  return targets;
}

std::vector<char> RepairRegion(
  const PlaneOverlay& overlay, const std::vector<char>& seeds, int rings)
{
  std::vector<char> region = Neighbourhood(overlay.Patient.size(), overlay.Triangles, seeds, rings);
  for (std::size_t v = 0; v < region.size(); ++v)
    region[v] = region[v] && !overlay.OnFrame[v];
  return region;
}

PlaneMap RepairedBlend(const PlaneOverlay& overlay, double t, const std::vector<char>& free,
  int maxRounds, const std::vector<Point2>* start)
{
  const std::size_t n = overlay.Patient.size();
  PlaneMap map;
  map.Patient = overlay.Patient;
  map.Triangles = overlay.Triangles;
  map.Reference.resize(n);
  map.Kinds.resize(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    for (int d = 0; d < 2; ++d)
      map.Reference[v][d] = (1.0 - t) * overlay.ReferenceA[v][d] + t * overlay.ReferenceB[v][d];
    map.Kinds[v] = overlay.OnFrame[v] ? VertexKind::FrameAnchor : VertexKind::Auxiliary;
  }
  MinBlendDetJ(overlay, t, &map.InvertedBefore);
  if (start)
    for (std::size_t v = 0; v < n; ++v)
      if (free[v])
        map.Reference[v] = (*start)[v];
  const std::vector<std::array<double, 4>> targets = BlendTargets(overlay, t);
  UntangleFreeVertices(
    map.Patient, map.Reference, map.Triangles, free, maxRounds, &targets, BlendTolerance);
  map.MinDetJ = std::numeric_limits<double>::infinity();
  map.InvertedAfter = 0;
  for (std::size_t f = 0; f < map.Triangles.size(); ++f)
    if (!overlay.Flat[f])
    {
      map.MinDetJ = std::min(map.MinDetJ, map.DetJ(f));
      map.InvertedAfter += map.DetJ(f) <= 0.0;
    }
  return map;
}
}
}
