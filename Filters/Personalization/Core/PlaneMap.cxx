#include "PlaneMap.h"
#include "Untangle.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pamtk
{
namespace personalization
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CVb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using CFb = CGAL::Constrained_triangulation_face_base_2<K>;
using CTds = CGAL::Triangulation_data_structure_2<CVb, CFb>;
using ConstrainedDelaunay =
  CGAL::Constrained_Delaunay_triangulation_2<K, CTds, CGAL::Exact_predicates_tag>;

double Cross(const Point2& a, const Point2& b, const Point2& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// The convex hull of the first `count` points (indices, counter-clockwise; Andrew's monotone
/// chain on CGAL's exact orientation predicate).
std::vector<int> ConvexHull(const std::vector<Point2>& points, int count)
{
  std::vector<int> order(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    order[std::size_t(i)] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return points[a] < points[b]; });
  const auto turn = [&](int a, int b, int c)
  {
    return CGAL::orientation(K::Point_2(points[a][0], points[a][1]),
      K::Point_2(points[b][0], points[b][1]), K::Point_2(points[c][0], points[c][1]));
  };
  std::vector<int> hull;
  for (int pass = 0; pass < 2; ++pass)
  {
    const std::size_t start = hull.size();
    for (int i : order)
    {
      while (hull.size() >= start + 2 &&
        turn(hull[hull.size() - 2], hull[hull.size() - 1], i) != CGAL::LEFT_TURN)
        hull.pop_back();
      hull.push_back(i);
    }
    hull.pop_back();
    std::reverse(order.begin(), order.end());
  }
  return hull;
}

/// The triangles (indices, counter-clockwise) of the points: the Delaunay triangulation of the
/// first `controls` points (the paper's, and scikit-image's), completed outside their convex hull
/// by the other points (frame anchors), the hull's edges kept as constraints so that the
/// anchors do not change the triangles inside. Auxiliary points inside the hull refine it.
std::vector<std::array<int, 3>> Triangulate(const std::vector<Point2>& points, int controls)
{
  ConstrainedDelaunay cdt;
  std::vector<ConstrainedDelaunay::Vertex_handle> handles(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    handles[i] = cdt.insert(K::Point_2(points[i][0], points[i][1]));
    handles[i]->info() = int(i);
  }
  const std::vector<int> hull = ConvexHull(points, controls);
  for (std::size_t h = 0; h < hull.size(); ++h)
    cdt.insert_constraint(
      handles[std::size_t(hull[h])], handles[std::size_t(hull[(h + 1) % hull.size()])]);
  std::vector<std::array<int, 3>> triangles;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    triangles.push_back({ f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() });
  return triangles;
}

int CountInverted(const PlaneMap& map, double& minDet)
{
  int inverted = 0;
  minDet = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < map.Triangles.size(); ++t)
  {
    if (map.IsFlat(t))
      continue;
    const double d = map.DetJ(t);
    minDet = std::min(minDet, d);
    inverted += d <= 0.0;
  }
  return inverted;
}

/// The piecewise affine map of `map` (before auxiliary points) at point p: the reference image
/// of p through the triangle holding it (a start for the auxiliary points' positions).
Point2 Evaluate(const PlaneMap& map, const Point2& p)
{
  double best = -std::numeric_limits<double>::infinity();
  Point2 result = p;
  for (const auto& tri : map.Triangles)
  {
    const Point2 &a = map.Patient[tri[0]], &b = map.Patient[tri[1]], &c = map.Patient[tri[2]];
    const double area = Cross(a, b, c);
    const double l1 = Cross(a, p, c) / area, l2 = Cross(a, b, p) / area, l0 = 1.0 - l1 - l2;
    const double worst = std::min({ l0, l1, l2 });
    if (worst > best)
    {
      best = worst;
      for (int d = 0; d < 2; ++d)
        result[d] = l0 * map.Reference[tri[0]][d] + l1 * map.Reference[tri[1]][d] +
          l2 * map.Reference[tri[2]][d];
    }
  }
  return result;
}

std::string Name(const PlaneMap& map, int v)
{
  std::ostringstream s;
  if (map.Kinds[v] == VertexKind::Control)
    s << "control point " << v;
  else
    s << (map.Kinds[v] == VertexKind::FrameAnchor ? "frame anchor at (" : "auxiliary point at (")
      << map.Patient[v][0] << ", " << map.Patient[v][1] << ")";
  return s.str();
}

/// Inserts the auxiliary points at the plain map's positions and moves those near the folds
/// (control points, anchors and the other auxiliary points fixed) until every det J > 0.
void Untangle(PlaneMap& map, int controls, const PlaneMapOptions& options)
{
  const auto& frame = options.Frame;
  std::vector<Point2> extra;
  std::map<std::pair<int, int>, bool> seen;
  for (const auto& tri : map.Triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = std::min(tri[k], tri[(k + 1) % 3]), b = std::max(tri[k], tri[(k + 1) % 3]);
      if (a < controls && b < controls && !seen[{ a, b }])
      {
        seen[{ a, b }] = true;
        extra.push_back({ 0.5 * (map.Patient[a][0] + map.Patient[b][0]),
          0.5 * (map.Patient[a][1] + map.Patient[b][1]) });
      }
    }
  const double h = options.AuxiliaryGridSpacing > 0.0
    ? options.AuxiliaryGridSpacing
    : std::max(frame[1] - frame[0], frame[3] - frame[2]) / 20.0;
  for (double y = frame[2] + h; y < frame[3] - 0.5 * h; y += h)
    for (double x = frame[0] + h; x < frame[1] - 0.5 * h; x += h)
    {
      bool far = true;
      for (const Point2& p : map.Patient)
        far = far && std::hypot(p[0] - x, p[1] - y) > 0.5 * h;
      for (const Point2& p : extra)
        far = far && std::hypot(p[0] - x, p[1] - y) > 0.5 * h;
      if (far)
        extra.push_back({ x, y });
    }
  // Start positions: the plain (folded) map itself (any start works; the barrier does the rest).
  const PlaneMap plain = map;
  for (const Point2& p : extra)
  {
    map.Patient.push_back(p);
    map.Reference.push_back(Evaluate(plain, p));
    map.Kinds.push_back(VertexKind::Auxiliary);
  }
  map.AuxiliaryPoints = int(extra.size());
  map.Triangles = Triangulate(map.Patient, controls);

  // Rings around the folded triangles (2, doubled while a fold stays, up to all of them): the
  // map away from the folds stays the plain one.
  std::vector<char> folds(map.Triangles.size(), 0);
  for (std::size_t t = 0; t < map.Triangles.size(); ++t)
    folds[t] = !map.IsFlat(t) && map.DetJ(t) <= 0.0;
  const std::vector<Point2> start = map.Reference;
  for (int rings = 2, previous = -1;; rings *= 2)
  {
    std::vector<char> free = Neighbourhood(map.Patient.size(), map.Triangles, folds, rings);
    int count = 0;
    for (std::size_t v = 0; v < map.Patient.size(); ++v)
    {
      free[v] = free[v] && map.Kinds[v] == VertexKind::Auxiliary;
      count += free[v];
    }
    if (count == previous)
      return; // every auxiliary point near the folds moved: BuildPlaneMap reports what stays
    previous = count;
    map.Reference = start;
    if (UntangleFreeVertices(
          map.Patient, map.Reference, map.Triangles, free, options.MaxUntangleRounds) > 0.0)
      return;
  }
}
}

std::array<double, 4> AffineJacobian(const Point2& a, const Point2& b, const Point2& c,
  const Point2& ra, const Point2& rb, const Point2& rc)
{
  const double area = Cross(a, b, c);
  const double p00 = b[0] - a[0], p01 = c[0] - a[0], p10 = b[1] - a[1], p11 = c[1] - a[1];
  const double q[4] = { p11 / area, -p01 / area, -p10 / area, p00 / area };
  const double e00 = rb[0] - ra[0], e01 = rc[0] - ra[0], e10 = rb[1] - ra[1], e11 = rc[1] - ra[1];
  return { e00 * q[0] + e01 * q[2], e00 * q[1] + e01 * q[3], e10 * q[0] + e11 * q[2],
    e10 * q[1] + e11 * q[3] };
}

bool IsFlat(const Point2& a, const Point2& b, const Point2& c)
{
  const auto squared = [](const Point2& p, const Point2& q)
  { return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]); };
  const double longest = std::max({ squared(a, b), squared(b, c), squared(c, a) });
  return !(std::abs(Cross(a, b, c)) > FlatTriangleTolerance * longest);
}

bool PlaneMap::IsFlat(std::size_t t) const
{
  const auto& tri = this->Triangles[t];
  return personalization::IsFlat(
    this->Patient[tri[0]], this->Patient[tri[1]], this->Patient[tri[2]]);
}

double PlaneMap::DetJ(std::size_t t) const
{
  const auto& tri = this->Triangles[t];
  const double patient = Cross(this->Patient[tri[0]], this->Patient[tri[1]], this->Patient[tri[2]]);
  return Cross(this->Reference[tri[0]], this->Reference[tri[1]], this->Reference[tri[2]]) / patient;
}

PlaneMap BuildPlaneMap(const ControlPlane& plane, const PlaneMapOptions& options)
{
  const std::size_t n = plane.Patient.size();
  if (plane.Reference.size() != n)
    throw std::invalid_argument("the plane has " + std::to_string(n) + " patient points and " +
      std::to_string(plane.Reference.size()) +
      " reference points: give both sets with the same count and order");
  if (n < 3)
    throw std::invalid_argument(
      "the plane has " + std::to_string(n) + " control points: give at least 3");
  const auto& frame = options.Frame;
  if (!(frame[1] > frame[0] && frame[3] > frame[2]))
    throw std::invalid_argument("the plane's frame (the output image box) is empty");
  const double size = std::max(frame[1] - frame[0], frame[3] - frame[2]);
  const double tolerance = 1e-9 * size;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int d = 0; d < 2; ++d)
      if (!std::isfinite(plane.Patient[i][d]) || !std::isfinite(plane.Reference[i][d]))
        throw std::invalid_argument("control point " + std::to_string(i) + " is not finite");
    const Point2& p = plane.Patient[i];
    if (p[0] <= frame[0] || p[0] >= frame[1] || p[1] <= frame[2] || p[1] >= frame[3])
      throw std::invalid_argument("control point " + std::to_string(i) + " (" +
        std::to_string(p[0]) + ", " + std::to_string(p[1]) +
        ") lies on or outside the output image's box: move it inside or enlarge the output");
    for (std::size_t j = 0; j < i; ++j)
      if (std::hypot(p[0] - plane.Patient[j][0], p[1] - plane.Patient[j][1]) <= tolerance)
        throw std::invalid_argument("control points " + std::to_string(j) + " and " +
          std::to_string(i) + " have the same patient position" +
          (std::hypot(plane.Reference[i][0] - plane.Reference[j][0],
             plane.Reference[i][1] - plane.Reference[j][1]) > tolerance
              ? " but different reference positions: no one-to-one map can do that; remove one"
              : ": remove the duplicate"));
  }
  bool collinear = true;
  for (std::size_t i = 2; i < n && collinear; ++i)
    collinear =
      std::abs(Cross(plane.Patient[0], plane.Patient[1], plane.Patient[i])) <= tolerance * size;
  if (collinear)
    throw std::invalid_argument(
      "the plane's patient control points are collinear: give points spanning the plane");

  PlaneMap map;
  map.Patient = plane.Patient;
  map.Reference = plane.Reference;
  map.Kinds.assign(n, VertexKind::Control);
  const double xm = 0.5 * (frame[0] + frame[1]), ym = 0.5 * (frame[2] + frame[3]);
  for (const Point2& a : { Point2{ frame[0], frame[2] }, Point2{ xm, frame[2] },
         Point2{ frame[1], frame[2] }, Point2{ frame[1], ym }, Point2{ frame[1], frame[3] },
         Point2{ xm, frame[3] }, Point2{ frame[0], frame[3] }, Point2{ frame[0], ym } })
  {
    map.Patient.push_back(a);
    map.Reference.push_back(a);
    map.Kinds.push_back(VertexKind::FrameAnchor);
  }
  map.Triangles = Triangulate(map.Patient, int(n));
  map.InvertedBefore = CountInverted(map, map.MinDetJ);
  if (map.InvertedBefore > 0)
  {
    Untangle(map, int(n), options);
    map.InvertedAfter = CountInverted(map, map.MinDetJ);
    if (map.InvertedAfter > 0)
    {
      std::ostringstream s;
      s << map.InvertedAfter << " triangles stay folded after untangling (min det J " << map.MinDetJ
        << "); the first joins ";
      for (std::size_t t = 0; t < map.Triangles.size(); ++t)
        if (!map.IsFlat(t) && map.DetJ(t) <= 0.0)
        {
          const auto& tri = map.Triangles[t];
          s << Name(map, tri[0]) << ", " << Name(map, tri[1]) << " and " << Name(map, tri[2]);
          break;
        }
      s << ": check those points' pairing (the reference points must keep the patient points' "
           "order around each other)";
      throw std::invalid_argument(s.str());
    }
  }
  return map;
}

namespace
{
std::array<double, 4> TriangleJacobian(const PlaneMap& map, std::size_t t)
{
  const auto& tri = map.Triangles[t];
  return AffineJacobian(map.Patient[tri[0]], map.Patient[tri[1]], map.Patient[tri[2]],
    map.Reference[tri[0]], map.Reference[tri[1]], map.Reference[tri[2]]);
}

/// The smallest barycentric coordinate of p in triangle t (>= 0 inside).
double Barycentric(const PlaneMap& map, std::size_t t, const Point2& p)
{
  const auto& tri = map.Triangles[t];
  const Point2 &a = map.Patient[tri[0]], &b = map.Patient[tri[1]], &c = map.Patient[tri[2]];
  const double area = Cross(a, b, c);
  const double l1 = Cross(a, p, c) / area, l2 = Cross(a, b, p) / area;
  return std::min({ 1.0 - l1 - l2, l1, l2 });
}

Point2 ApplyTriangle(
  const PlaneMap& map, std::size_t t, const std::array<double, 4>& J, const Point2& p)
{
  const Point2& a = map.Patient[map.Triangles[t][0]];
  const Point2& ra = map.Reference[map.Triangles[t][0]];
  return { ra[0] + J[0] * (p[0] - a[0]) + J[1] * (p[1] - a[1]),
    ra[1] + J[2] * (p[0] - a[0]) + J[3] * (p[1] - a[1]) };
}
}

void SampleInside(const PlaneMap& map, const PlaneGrid& grid, const PixelSink& set)
{
  const double tolerance = 1e-9;
  // Scan each triangle's bounding box (pixels on shared edges get either side's equal value).
  for (std::size_t t = 0; t < map.Triangles.size(); ++t)
  {
    const auto& tri = map.Triangles[t];
    const Point2 &a = map.Patient[tri[0]], &b = map.Patient[tri[1]], &c = map.Patient[tri[2]];
    if (IsFlat(a, b, c))
      continue;
    const std::array<double, 4> J = TriangleJacobian(map, t);
    const double xmin = std::min({ a[0], b[0], c[0] }), xmax = std::max({ a[0], b[0], c[0] });
    const double ymin = std::min({ a[1], b[1], c[1] }), ymax = std::max({ a[1], b[1], c[1] });
    const int i0 = std::max(0, int(std::floor((xmin - grid.X0) / grid.Dx)));
    const int i1 = std::min(grid.Nx - 1, int(std::ceil((xmax - grid.X0) / grid.Dx)));
    const int j0 = std::max(0, int(std::floor((ymin - grid.Y0) / grid.Dy)));
    const int j1 = std::min(grid.Ny - 1, int(std::ceil((ymax - grid.Y0) / grid.Dy)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
      {
        const Point2 p{ grid.X0 + i * grid.Dx, grid.Y0 + j * grid.Dy };
        if (Barycentric(map, t, p) >= -tolerance)
          set(std::size_t(j) * grid.Nx + i, ApplyTriangle(map, t, J, p), J);
      }
  }
}

SampledPlaneMap SampleOnGrid(const PlaneMap& map, const PlaneGrid& grid)
{
  SampledPlaneMap out;
  const std::size_t count = std::size_t(grid.Nx) * std::size_t(grid.Ny);
  out.Reference.assign(count, { 0.0, 0.0 });
  out.Jacobian.assign(count, { 0.0, 0.0, 0.0, 0.0 });
  std::vector<char> covered(count, 0);
  SampleInside(map, grid,
    [&](std::size_t k, const Point2& r, const std::array<double, 4>& J)
    {
      out.Reference[k] = r;
      out.Jacobian[k] = J;
      covered[k] = 1;
    });
  for (int j = 0; j < grid.Ny; ++j)
    for (int i = 0; i < grid.Nx; ++i)
    {
      const std::size_t k = std::size_t(j) * grid.Nx + i;
      if (covered[k])
        continue;
      // Outside the frame: the least-outside triangle's affine map, extended.
      const Point2 p{ grid.X0 + i * grid.Dx, grid.Y0 + j * grid.Dy };
      std::size_t best = 0;
      double bestValue = -std::numeric_limits<double>::infinity();
      for (std::size_t t = 0; t < map.Triangles.size(); ++t)
      {
        const auto& tri = map.Triangles[t];
        if (IsFlat(map.Patient[tri[0]], map.Patient[tri[1]], map.Patient[tri[2]]))
          continue;
        const double value = Barycentric(map, t, p);
        if (value > bestValue)
          bestValue = value, best = t;
      }
      out.Jacobian[k] = TriangleJacobian(map, best);
      out.Reference[k] = ApplyTriangle(map, best, out.Jacobian[k], p);
    }
  return out;
}
}
}
