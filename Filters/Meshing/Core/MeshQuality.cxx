#include "MeshQuality.h"

#include "Vec3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pamtk::meshing
{
namespace
{
std::array<Vec3, 4> Corners(const TetMesh& mesh, std::size_t t)
{
  std::array<Vec3, 4> p;
  for (int i = 0; i < 4; ++i)
    p[std::size_t(i)] = mesh.Points[std::size_t(mesh.Tets[t][std::size_t(i)])];
  return p;
}

/// Circumradius / (3 inradius) of a tet of the given 6 V (its sign ignored).
double RadiusRatio(const std::array<Vec3, 4>& p, double sixVolume)
{
  const double v6 = std::abs(sixVolume);
  // The circumcentre relative to p0: (|a|^2 (b x c) + |b|^2 (c x a) + |c|^2 (a x b)) / (2 a.(b x
  // c)).
  const Vec3 a = p[1] - p[0], b = p[2] - p[0], c = p[3] - p[0];
  const Vec3 num = Dot(a, a) * Cross(b, c) + Dot(b, b) * Cross(c, a) + Dot(c, c) * Cross(a, b);
  const double faces = 0.5 *
    (Norm(Cross(a, b)) + Norm(Cross(b, c)) + Norm(Cross(c, a)) +
      Norm(Cross(p[2] - p[1], p[3] - p[1])));
  if (!(v6 > 0.0) || !(faces > 0.0))
    return std::numeric_limits<double>::infinity();
  const double circumradius = Norm(num) / (2.0 * v6);
  const double inradius = 0.5 * v6 / faces; // 3 V / area
  return circumradius / (3.0 * inradius);
}

void Count(MaterialQuality& s, DihedralHistogram& h, const TetQuality& q)
{
  ++s.Tets;
  s.Inverted += q.Volume <= 0.0;
  s.MinDihedral = std::min(s.MinDihedral, q.MinDihedral);
  s.MaxDihedral = std::max(s.MaxDihedral, q.MaxDihedral);
  s.MeanRadiusRatio += q.RadiusRatio; // summed here, divided at the end
  s.MaxRadiusRatio = std::max(s.MaxRadiusRatio, q.RadiusRatio);
  s.Volume += q.Volume;
  for (std::size_t i = 0; i < SmallDihedralThresholds.size(); ++i)
    s.UnderSmall[i] += q.MinDihedral < SmallDihedralThresholds[i];
  s.OverLarge += q.MaxDihedral > LargeDihedralThreshold;
  const long bins = long(h.Smallest.size());
  auto bin = [&](double angle)
  { return std::size_t(std::clamp(long(angle / h.BinWidth), 0L, bins - 1)); };
  ++h.Smallest[bin(q.MinDihedral)];
  ++h.Largest[bin(q.MaxDihedral)];
}

DihedralHistogram EmptyHistogram(double binWidth)
{
  DihedralHistogram h;
  h.BinWidth = binWidth;
  const std::size_t bins = std::size_t(std::ceil(180.0 / binWidth - 1e-9));
  h.Smallest.assign(bins, 0);
  h.Largest.assign(bins, 0);
  return h;
}

/// Boundary vertices lying on a boundary face (or its edge) that they are not a corner of, within
/// 1e-9 of the face's size: the faces of one tet against two of another. A uniform grid of the
/// faces' bounding boxes, so that each vertex is tested against the faces near it.
long CountHangingVertices(const TetMesh& mesh, const std::vector<std::array<int, 3>>& faces)
{
  if (faces.empty())
    return 0;
  Vec3 lo = mesh.Points[std::size_t(faces[0][0])], hi = lo;
  double size = 0.0;
  for (const auto& f : faces)
    for (int i = 0; i < 3; ++i)
    {
      const Vec3& p = mesh.Points[std::size_t(f[std::size_t(i)])];
      for (int d = 0; d < 3; ++d)
      {
        lo[std::size_t(d)] = std::min(lo[std::size_t(d)], p[std::size_t(d)]);
        hi[std::size_t(d)] = std::max(hi[std::size_t(d)], p[std::size_t(d)]);
      }
      size += Distance(p, mesh.Points[std::size_t(f[std::size_t((i + 1) % 3)])]);
    }
  const double cell = std::max(2.0 * size / (3.0 * double(faces.size())), 1e-300);
  std::array<long, 3> n;
  for (std::size_t d = 0; d < 3; ++d)
    n[d] = std::clamp(long((hi[d] - lo[d]) / cell) + 1, 1L, 1024L);
  auto index = [&](const Vec3& p, std::size_t d)
  {
    return std::clamp(long((p[d] - lo[d]) / (hi[d] - lo[d] + 1e-300) * double(n[d])), 0L, n[d] - 1);
  };
  std::unordered_map<long, std::vector<int>> grid; // boundary vertices per grid cell
  std::vector<int> vertices;
  for (const auto& f : faces)
    vertices.insert(vertices.end(), f.begin(), f.end());
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  for (int v : vertices)
  {
    const Vec3& p = mesh.Points[std::size_t(v)];
    grid[(index(p, 0) * n[1] + index(p, 1)) * n[2] + index(p, 2)].push_back(v);
  }
  std::vector<char> hanging(mesh.Points.size(), 0);
  for (const auto& f : faces)
  {
    const Vec3 &a = mesh.Points[std::size_t(f[0])], &b = mesh.Points[std::size_t(f[1])],
               &c = mesh.Points[std::size_t(f[2])];
    const Vec3 normal = Cross(b - a, c - a);
    const double area2 = Norm(normal);
    const double scale = std::max({ Distance(a, b), Distance(b, c), Distance(c, a) });
    if (!(area2 > 0.0))
      continue;
    std::array<long, 3> from, to;
    for (std::size_t d = 0; d < 3; ++d)
    {
      from[d] = std::min({ index(a, d), index(b, d), index(c, d) });
      to[d] = std::max({ index(a, d), index(b, d), index(c, d) });
    }
    for (long i = from[0]; i <= to[0]; ++i)
      for (long j = from[1]; j <= to[1]; ++j)
        for (long k = from[2]; k <= to[2]; ++k)
        {
          auto it = grid.find((i * n[1] + j) * n[2] + k);
          if (it == grid.end())
            continue;
          for (int v : it->second)
          {
            if (v == f[0] || v == f[1] || v == f[2] || hanging[std::size_t(v)])
              continue;
            const Vec3& p = mesh.Points[std::size_t(v)];
            if (std::abs(Dot(normal, p - a)) > 1e-9 * scale * area2)
              continue; // off the face's plane
            // Inside or on the triangle: the three sub-areas add up to the whole.
            const double sum =
              Norm(Cross(b - p, c - p)) + Norm(Cross(c - p, a - p)) + Norm(Cross(a - p, b - p));
            if (sum <= area2 * (1.0 + 1e-9))
              hanging[std::size_t(v)] = 1;
          }
        }
  }
  return long(std::count(hanging.begin(), hanging.end(), 1));
}
}

double TetRadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return RadiusRatio({ a, b, c, d }, SixSignedVolume(a, b, c, d));
}

double TetVolume(const TetMesh& mesh, std::size_t t)
{
  const auto p = Corners(mesh, t);
  return SixSignedVolume(p[0], p[1], p[2], p[3]) / 6.0;
}

std::array<double, 2> TetDihedralRange(const TetMesh& mesh, std::size_t t)
{
  const auto p = Corners(mesh, t);
  return DihedralRange(p[0], p[1], p[2], p[3]);
}

std::array<double, 2> DihedralRange(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  // The dihedral angle at edge (i, j) is pi minus the angle between the outward normals of the
  // two faces containing the edge, i.e. the faces opposite the other two vertices k, l.
  const std::array<const Vec3*, 4> p{ &a, &b, &c, &d };
  std::array<Vec3, 4> n;
  for (int opposite = 0; opposite < 4; ++opposite)
  {
    int f[3], m = 0;
    for (int i = 0; i < 4; ++i)
      if (i != opposite)
        f[m++] = i;
    Vec3 normal = Cross(
      *p[std::size_t(f[1])] - *p[std::size_t(f[0])], *p[std::size_t(f[2])] - *p[std::size_t(f[0])]);
    if (Dot(normal, *p[std::size_t(opposite)] - *p[std::size_t(f[0])]) > 0.0)
      normal = -1.0 * normal;
    n[std::size_t(opposite)] = Normalized(normal);
  }
  // The angle grows with the cosine of the normals: two acos for the extremes, not six.
  double lo = 1.0, hi = -1.0;
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t l = k + 1; l < 4; ++l)
    {
      const double cosine = std::clamp(Dot(n[k], n[l]), -1.0, 1.0);
      lo = std::min(lo, cosine);
      hi = std::max(hi, cosine);
    }
  return { 180.0 - std::acos(lo) * 180.0 / M_PI, 180.0 - std::acos(hi) * 180.0 / M_PI };
}

TetQuality MeasureTetQuality(const TetMesh& mesh, std::size_t t)
{
  const auto p = Corners(mesh, t);
  TetQuality q;
  const double v6 = SixSignedVolume(p[0], p[1], p[2], p[3]);
  q.Volume = v6 / 6.0;
  const auto range = TetDihedralRange(mesh, t);
  q.MinDihedral = range[0];
  q.MaxDihedral = range[1];
  q.RadiusRatio = RadiusRatio(p, v6);
  return q;
}

QualityReport ReportQuality(const TetMesh& mesh, double binWidth)
{
  if (!(binWidth > 0.0 && binWidth <= 180.0))
    throw std::invalid_argument("the histogram's bin width must be in (0, 180] degrees");
  const long points = long(mesh.Points.size());
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    for (int v : mesh.Tets[t])
      if (v < 0 || v >= points)
        throw std::invalid_argument("tet " + std::to_string(t) + " names point " +
          std::to_string(v) + " of " + std::to_string(points));
  if (!mesh.Materials.empty() && mesh.Materials.size() != mesh.Tets.size())
    throw std::invalid_argument("the mesh has " + std::to_string(mesh.Materials.size()) +
      " materials for " + std::to_string(mesh.Tets.size()) + " tets");
  QualityReport report;
  report.Tets.resize(mesh.Tets.size());
  report.All.Material = -1;
  report.AllHistogram = EmptyHistogram(binWidth);
  std::map<int, std::pair<MaterialQuality, DihedralHistogram>> perMaterial;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    const TetQuality q = MeasureTetQuality(mesh, t);
    report.Tets[t] = q;
    const int m = mesh.Materials.empty() ? 0 : mesh.Materials[t];
    auto [it, added] = perMaterial.try_emplace(m);
    if (added)
    {
      it->second.first.Material = m;
      it->second.second = EmptyHistogram(binWidth);
    }
    Count(it->second.first, it->second.second, q);
    Count(report.All, report.AllHistogram, q);
  }
  auto mean = [](MaterialQuality& s)
  {
    if (s.Tets > 0)
      s.MeanRadiusRatio /= double(s.Tets);
  };
  mean(report.All);
  for (auto& [m, entry] : perMaterial)
  {
    mean(entry.first);
    report.Materials.push_back(entry.first);
    report.Histograms.push_back(entry.second);
  }
  return report;
}

std::vector<TetFace> SortedTetFaces(const TetMesh& mesh)
{
  // A counting sort by the smallest point, then a sort of each point's few faces (tens), not
  // one sort of all of them.
  const std::size_t points = mesh.Points.size();
  std::vector<std::size_t> start(points + 1, 0);
  auto sorted = [&](std::size_t t)
  {
    std::array<int, 4> v = mesh.Tets[t];
    std::sort(v.begin(), v.end());
    if (v[0] < 0 || std::size_t(v[3]) >= points)
      throw std::invalid_argument("tet " + std::to_string(t) + " names a point out of range");
    return v;
  };
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    const std::array<int, 4> v = sorted(t);
    start[std::size_t(v[0]) + 1] += 3; // the faces without v[1], v[2], v[3] start at v[0]
    start[std::size_t(v[1]) + 1] += 1; // the face without v[0]
  }
  for (std::size_t i = 0; i < points; ++i)
    start[i + 1] += start[i];
  std::vector<TetFace> faces(4 * mesh.Tets.size());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    const std::array<int, 4> v = sorted(t);
    const int tet = int(t);
    faces[next[std::size_t(v[1])]++] = { { v[1], v[2], v[3] }, tet };
    faces[next[std::size_t(v[0])]++] = { { v[0], v[2], v[3] }, tet };
    faces[next[std::size_t(v[0])]++] = { { v[0], v[1], v[3] }, tet };
    faces[next[std::size_t(v[0])]++] = { { v[0], v[1], v[2] }, tet };
  }
  for (std::size_t i = 0; i < points; ++i)
    std::sort(
      faces.begin() + std::ptrdiff_t(start[i]), faces.begin() + std::ptrdiff_t(start[i + 1]));
  return faces;
}

Conformity CheckConformity(const TetMesh& mesh)
{
  Conformity c;
  std::vector<std::array<int, 4>> sortedTets(mesh.Tets);
  for (auto& t : sortedTets)
    std::sort(t.begin(), t.end());
  std::sort(sortedTets.begin(), sortedTets.end());
  for (std::size_t t = 1; t < sortedTets.size(); ++t)
    c.DuplicateTets += sortedTets[t] == sortedTets[t - 1];
  auto material = [&](const TetFace& f)
  { return mesh.Materials.empty() ? 0 : mesh.Materials[std::size_t(f.Tet)]; };
  const std::vector<TetFace> faces = SortedTetFaces(mesh);
  std::vector<std::array<int, 2>> boundaryEdges;
  std::vector<std::array<int, 3>> boundary;
  ForEachFace(faces,
    [&](std::size_t i, std::size_t count)
    {
      const auto& f = faces[i].Points;
      if (count == 1)
      {
        ++c.BoundaryFaces;
        boundary.push_back(f);
        boundaryEdges.push_back({ f[0], f[1] });
        boundaryEdges.push_back({ f[0], f[2] });
        boundaryEdges.push_back({ f[1], f[2] });
      }
      else if (count == 2)
      {
        ++c.InteriorFaces;
        c.InterfaceFaces += material(faces[i]) != material(faces[i + 1]);
      }
      else
        ++c.OverSharedFaces;
    });
  c.HangingVertices = CountHangingVertices(mesh, boundary);
  std::sort(boundaryEdges.begin(), boundaryEdges.end());
  for (std::size_t i = 0; i < boundaryEdges.size();)
  {
    std::size_t j = i + 1;
    while (j < boundaryEdges.size() && boundaryEdges[j] == boundaryEdges[i])
      ++j;
    c.OpenBoundaryEdges += (j - i) % 2;
    i = j;
  }
  return c;
}
}
