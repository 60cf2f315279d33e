#include "SurfaceLayer.h"

#include "MeshQuality.h"
#include "TetImprovement.h" // TetShapeQuality

#include "Vec3.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace pamtk::meshing
{
namespace
{
using Vec = pamtk::Vec3;

struct KeyHash
{
  std::size_t operator()(const std::array<int, 3>& k) const
  {
    return (std::size_t(k[0]) * 73856093u) ^ (std::size_t(k[1]) * 19349663u) ^
      (std::size_t(k[2]) * 83492791u);
  }
  std::size_t operator()(const std::array<int, 2>& k) const
  {
    return (std::size_t(k[0]) * 73856093u) ^ (std::size_t(k[1]) * 19349663u);
  }
};

double SignedVolume(const Vec& a, const Vec& b, const Vec& c, const Vec& d)
{
  return SixSignedVolume(a, b, c, d) / 6.0;
}

/// Both of the layer measures in one: the dihedral quality [deg] and 50 / radius ratio (a
/// radius ratio of 10 scores as 5 deg), whichever is worse; <= 0 when flat or inverted.
double LayerTetScore(const Vec& a, const Vec& b, const Vec& c, const Vec& d)
{
  const double q = TetShapeQuality(a, b, c, d);
  return q <= 0.0 ? q : std::min(q, 50.0 / TetRadiusRatio(a, b, c, d));
}

/// Union-find over the faces around one vertex.
int Find(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}
}

std::vector<std::array<int, 3>> OuterBoundary(const TetMesh& mesh)
{
  // Outward faces of a positive tet (v0, v1, v2, v3).
  static const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  std::unordered_map<std::array<int, 3>, std::pair<int, std::array<int, 3>>, KeyHash> seen;
  seen.reserve(mesh.Tets.size() * 2);
  for (const auto& t : mesh.Tets)
    for (const auto& f : faces)
    {
      const std::array<int, 3> face = { t[f[0]], t[f[1]], t[f[2]] };
      std::array<int, 3> key = face;
      std::sort(key.begin(), key.end());
      auto [it, added] = seen.emplace(key, std::make_pair(0, face));
      ++it->second.first;
    }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& [key, value] : seen)
    if (value.first == 1)
      boundary.push_back(value.second);
  std::sort(boundary.begin(), boundary.end()); // deterministic order
  return boundary;
}

double TriangleArea(const TetMesh& mesh, const std::array<int, 3>& f)
{
  return 0.5 *
    Norm(Cross((mesh.Points[f[1]] - mesh.Points[f[0]]), (mesh.Points[f[2]] - mesh.Points[f[0]])));
}

std::vector<std::array<int, 3>> SelectPatch(const TetMesh& mesh,
  const std::vector<std::array<int, 3>>& boundary, const std::array<double, 3>& centre,
  double radius)
{
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("an electrode radius must be positive and finite");
  // The boundary point nearest to the centre: the nearest point of the nearest face
  // (approximated by the nearest of its vertices and centroid).
  double best = 1e300;
  Vec foot = centre;
  for (const auto& f : boundary)
  {
    Vec c{ 0.0, 0.0, 0.0 };
    for (int v : f)
    {
      for (int d = 0; d < 3; ++d)
        c[d] += mesh.Points[v][d] / 3.0;
      const double dv = Norm((mesh.Points[v] - centre));
      if (dv < best)
      {
        best = dv;
        foot = mesh.Points[v];
      }
    }
    const double dc = Norm((c - centre));
    if (dc < best)
    {
      best = dc;
      foot = c;
    }
  }
  if (best > radius)
    throw std::invalid_argument("the electrode centre (" + std::to_string(centre[0]) + ", " +
      std::to_string(centre[1]) + ", " + std::to_string(centre[2]) + ") is " +
      std::to_string(best) + " from the surface, more than its radius " + std::to_string(radius) +
      ": put it on the skin");
  std::vector<std::array<int, 3>> patch;
  for (const auto& f : boundary)
  {
    Vec c{ 0.0, 0.0, 0.0 };
    for (int v : f)
      for (int d = 0; d < 3; ++d)
        c[d] += mesh.Points[v][d] / 3.0;
    if (Norm((c - foot)) <= radius)
      patch.push_back(f);
  }
  if (patch.empty())
    throw std::invalid_argument("no surface face lies within the electrode radius " +
      std::to_string(radius) + ": use a larger radius or a finer mesh");
  return patch;
}

std::vector<std::array<int, 3>> SelectPolygonPatch(const TetMesh& mesh,
  const std::vector<std::array<int, 3>>& boundary,
  const std::vector<std::array<double, 3>>& polygon)
{
  if (polygon.size() < 3)
    throw std::invalid_argument("an electrode polygon needs at least 3 points");
  Vec centre{ 0.0, 0.0, 0.0 }, normal{ 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    const Vec& a = polygon[i];
    const Vec& b = polygon[(i + 1) % polygon.size()];
    for (int d = 0; d < 3; ++d)
    {
      if (!std::isfinite(a[d]))
        throw std::invalid_argument("an electrode polygon has a non-finite coordinate");
      centre[d] += a[d] / double(polygon.size());
    }
    // Newell's normal: twice the polygon's vector area.
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  double size = 0.0;
  for (const Vec& p : polygon)
    size = std::max(size, Norm((p - centre)));
  if (!(Norm(normal) > 1e-12 * size * size))
    throw std::invalid_argument("an electrode polygon is degenerate (no area): give its corners "
                                "in order around it");
  normal = Normalized(normal);
  // The face nearest to the centre, and its side.
  auto centroid = [&](const std::array<int, 3>& f)
  {
    Vec c{ 0.0, 0.0, 0.0 };
    for (int v : f)
      for (int d = 0; d < 3; ++d)
        c[d] += mesh.Points[v][d] / 3.0;
    return c;
  };
  auto faceNormal = [&](const std::array<int, 3>& f) {
    return Cross((mesh.Points[f[1]] - mesh.Points[f[0]]), (mesh.Points[f[2]] - mesh.Points[f[0]]));
  };
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t f = 0; f < boundary.size(); ++f)
  {
    const double d = Norm((centroid(boundary[f]) - centre));
    if (d < best)
    {
      best = d;
      nearest = f;
    }
  }
  if (boundary.empty() || best > size)
    throw std::invalid_argument("the electrode polygon around (" + std::to_string(centre[0]) +
      ", " + std::to_string(centre[1]) + ", " + std::to_string(centre[2]) + ") is " +
      std::to_string(best) + " from the surface, more than its size " + std::to_string(size) +
      ": put it on the skin");
  if (Dot(faceNormal(boundary[nearest]), normal) < 0.0)
    normal = { -normal[0], -normal[1], -normal[2] };
  // 2D coordinates in the polygon's plane; even-odd point-in-polygon test.
  const Vec u = Normalized(
    Cross(normal, std::abs(normal[0]) < 0.9 ? Vec{ 1.0, 0.0, 0.0 } : Vec{ 0.0, 1.0, 0.0 }));
  const Vec w = Cross(normal, u);
  std::vector<std::array<double, 2>> ring;
  for (const Vec& p : polygon)
    ring.push_back({ Dot((p - centre), u), Dot((p - centre), w) });
  auto inside = [&](const Vec& p)
  {
    const double x = Dot((p - centre), u), y = Dot((p - centre), w);
    bool in = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if ((ring[i][1] > y) != (ring[j][1] > y) &&
        x < (ring[j][0] - ring[i][0]) * (y - ring[i][1]) / (ring[j][1] - ring[i][1]) + ring[i][0])
        in = !in;
    return in;
  };
  std::vector<bool> candidate(boundary.size(), false);
  for (std::size_t f = 0; f < boundary.size(); ++f)
  {
    const Vec c = centroid(boundary[f]);
    candidate[f] = Dot(faceNormal(boundary[f]), normal) > 0.0 &&
      std::abs(Dot((c - centre), normal)) <= size && inside(c);
  }
  // The candidates connected (through shared edges) to the one nearest the centre.
  std::size_t seed = boundary.size();
  best = 1e300;
  for (std::size_t f = 0; f < boundary.size(); ++f)
    if (candidate[f] && Norm((centroid(boundary[f]) - centre)) < best)
    {
      best = Norm((centroid(boundary[f]) - centre));
      seed = f;
    }
  if (seed == boundary.size())
    throw std::invalid_argument("no surface face lies inside the electrode polygon: make it "
                                "larger or mesh the surface finer");
  std::unordered_map<std::array<int, 2>, std::vector<std::size_t>, KeyHash> facesOfEdge;
  for (std::size_t f = 0; f < boundary.size(); ++f)
    if (candidate[f])
      for (int e = 0; e < 3; ++e)
      {
        const int a = boundary[f][e], b = boundary[f][(e + 1) % 3];
        facesOfEdge[{ std::min(a, b), std::max(a, b) }].push_back(f);
      }
  std::vector<bool> taken(boundary.size(), false);
  std::vector<std::size_t> stack{ seed };
  taken[seed] = true;
  std::vector<std::array<int, 3>> patch;
  while (!stack.empty())
  {
    const std::size_t f = stack.back();
    stack.pop_back();
    patch.push_back(boundary[f]);
    for (int e = 0; e < 3; ++e)
    {
      const int a = boundary[f][e], b = boundary[f][(e + 1) % 3];
      for (std::size_t g : facesOfEdge[{ std::min(a, b), std::max(a, b) }])
        if (!taken[g])
        {
          taken[g] = true;
          stack.push_back(g);
        }
    }
  }
  return patch;
}

namespace
{
/// A prism of the layers: the bottom and top point of each corner, its corners' sheets, its 3
/// tets, and the volume below which a tet counts as inverted (at full thickness).
struct Prism
{
  std::array<std::pair<int, int>, 3> Corners;
  std::array<int, 3> Sheets;
  std::array<std::array<int, 4>, 3> Tets;
  double Scale;
};

/// Dompierre et al.'s split of a prism with its corners ordered by their sheets' rank: the side
/// quad between corners i < j gets the diagonal from i's bottom to j's top.
std::array<std::array<int, 4>, 3> SplitPrism(const Prism& p, const std::vector<double>& rank)
{
  std::array<int, 3> order = { 0, 1, 2 };
  std::sort(order.begin(), order.end(),
    [&](int a, int b) { return rank[std::size_t(p.Sheets[a])] < rank[std::size_t(p.Sheets[b])]; });
  const bool even = (order[0] == 0 && order[1] == 1) || (order[0] == 1 && order[1] == 2) ||
    (order[0] == 2 && order[1] == 0);
  const int s0 = p.Corners[order[0]].first, s1 = p.Corners[order[1]].first,
            s2 = p.Corners[order[2]].first;
  const int t0 = p.Corners[order[0]].second, t1 = p.Corners[order[1]].second,
            t2 = p.Corners[order[2]].second;
  std::array<std::array<int, 4>, 3> tets = { { { s0, s1, s2, t2 }, { s0, t1, s1, t2 },
    { s0, t0, t1, t2 } } };
  if (!even)
    for (auto& t : tets)
      std::swap(t[1], t[2]);
  return tets;
}

/// The split of each prism chosen for its tets' quality (TetShapeQuality): for a sheet with a
/// poor tet around it, its rank raised above or lowered below every neighbour's (which turns
/// the diagonals of all its side quads, in every layer, the same way), kept when the worst
/// tet of its prisms gets better and none falls under its prism's inversion threshold.
/// Returns the number of sheets whose rank changed.
int SplitLayerPrisms(std::vector<Prism>& prisms, std::vector<double>& rank,
  const std::vector<std::array<double, 3>>& points, const std::vector<double>& factor,
  const std::vector<bool>& collapsed, const LayerOptions& options)
{
  std::vector<std::vector<int>> prismsOf(rank.size());
  for (std::size_t q = 0; q < prisms.size(); ++q)
    for (int s : prisms[q].Sheets)
      prismsOf[std::size_t(s)].push_back(int(q));
  auto quality = [&](const std::array<int, 4>& t)
  {
    return LayerTetScore(points[std::size_t(t[0])], points[std::size_t(t[1])],
      points[std::size_t(t[2])], points[std::size_t(t[3])]);
  };
  // The worst quality of sheet s's prisms under `rank`; -1 when a tet is under its threshold.
  auto worst = [&](std::size_t s)
  {
    double q = 180.0;
    for (int i : prismsOf[s])
    {
      const Prism& p = prisms[std::size_t(i)];
      const double scale =
        p.Scale * std::min({ factor[p.Sheets[0]], factor[p.Sheets[1]], factor[p.Sheets[2]] });
      for (const auto& t : SplitPrism(p, rank))
      {
        const auto& P = points;
        if (SignedVolume(P[std::size_t(t[0])], P[std::size_t(t[1])], P[std::size_t(t[2])],
              P[std::size_t(t[3])]) <= scale)
          return -1.0;
        q = std::min(q, quality(t));
      }
    }
    return q;
  };
  std::vector<char> changed(rank.size(), 0);
  for (int sweep = 0; sweep < std::max(1, options.QualitySweeps); ++sweep)
  {
    int moves = 0;
    for (std::size_t s = 0; s < rank.size(); ++s)
    {
      bool collapsedPrism = collapsed[s];
      for (int i : prismsOf[s])
        for (int c : prisms[std::size_t(i)].Sheets)
          collapsedPrism = collapsedPrism || collapsed[std::size_t(c)];
      if (collapsedPrism)
        continue;
      const double now = worst(s);
      if (!(now < options.QualityTarget * 4.0))
        continue;
      double lo = rank[s], hi = rank[s];
      for (int i : prismsOf[s])
        for (int c : prisms[std::size_t(i)].Sheets)
        {
          lo = std::min(lo, rank[std::size_t(c)]);
          hi = std::max(hi, rank[std::size_t(c)]);
        }
      const double keep = rank[s];
      double best = now, bestRank = keep;
      for (double candidate : { hi + 0.5, lo - 0.5 })
      {
        rank[s] = candidate;
        const double q = worst(s);
        if (q > best + 1e-9)
        {
          best = q;
          bestRank = candidate;
        }
      }
      rank[s] = bestRank;
      if (bestRank != keep)
      {
        changed[s] = 1;
        ++moves;
      }
    }
    if (moves == 0)
      break;
  }
  for (Prism& p : prisms)
    p.Tets = SplitPrism(p, rank);
  return int(std::count(changed.begin(), changed.end(), 1));
}
}

LayerResult ExtrudeBoundaryLayers(const TetMesh& mesh, const LayerOptions& options)
{
  if (mesh.Tets.empty() || mesh.Points.empty())
    throw std::invalid_argument("the mesh is empty: give a tetrahedral mesh");
  if (options.Layers.empty())
    throw std::invalid_argument("no layers: give at least one layer thickness");
  for (const Layer& l : options.Layers)
    if (!(l.Thickness > 0.0) || !std::isfinite(l.Thickness))
      throw std::invalid_argument("every layer thickness must be positive and finite");

  LayerResult result;
  result.Mesh = mesh;
  result.LayerOfTet.assign(mesh.Tets.size(), -1);
  result.BaseFaceOfTet.assign(mesh.Tets.size(), -1);
  const std::vector<std::array<int, 3>> boundary =
    options.Faces.empty() ? OuterBoundary(mesh) : options.Faces;
  result.BoundaryFaces = boundary;
  if (boundary.empty())
    throw std::invalid_argument("the mesh has no boundary faces");

  // Boundary edges with their number of boundary faces (2: manifold).
  std::unordered_map<std::array<int, 2>, int, KeyHash> edgeFaces;
  auto edge = [](int a, int b) {
    return a < b ? std::array<int, 2>{ a, b } : std::array<int, 2>{ b, a };
  };
  for (const auto& f : boundary)
    for (int i = 0; i < 3; ++i)
      ++edgeFaces[edge(f[i], f[(i + 1) % 3])];

  // The sheets (fans) of boundary faces around every boundary vertex: faces joined through
  // manifold edges. Each (vertex, sheet) is extruded once.
  std::unordered_map<int, std::vector<int>> facesOf;
  for (std::size_t f = 0; f < boundary.size(); ++f)
    for (int v : boundary[f])
      facesOf[v].push_back(int(f));
  std::vector<std::array<int, 3>> sheetOf(boundary.size()); // per face and corner: sheet id
  std::vector<int> sheetVertex;                             // per sheet: its base vertex
  std::vector<int> vertices;
  for (const auto& [v, fs] : facesOf)
    vertices.push_back(v);
  std::sort(vertices.begin(), vertices.end());
  for (int v : vertices)
  {
    const std::vector<int>& fs = facesOf[v];
    std::vector<int> parent(fs.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t a = 0; a < fs.size(); ++a)
      for (std::size_t b = a + 1; b < fs.size(); ++b)
      {
        // Shared edge (v, w) of faces a and b, if manifold.
        for (int wa : boundary[fs[a]])
          if (wa != v && std::count(boundary[fs[b]].begin(), boundary[fs[b]].end(), wa) &&
            edgeFaces[edge(v, wa)] == 2)
            parent[Find(parent, int(a))] = Find(parent, int(b));
      }
    std::unordered_map<int, int> sheetOfRoot;
    for (std::size_t a = 0; a < fs.size(); ++a)
    {
      const int root = Find(parent, int(a));
      auto [it, added] = sheetOfRoot.emplace(root, int(sheetVertex.size()));
      if (added)
        sheetVertex.push_back(v);
      const auto& face = boundary[fs[a]];
      for (int c = 0; c < 3; ++c)
        if (face[c] == v)
          sheetOf[fs[a]][c] = it->second;
    }
    if (sheetOfRoot.size() > 1)
      ++result.NonManifoldVertices;
  }

  // Robust outward normal per sheet: angle-weighted mean, then pulled towards the faces it
  // sees worst until it sees all of them (dot > 0.1) or gives up.
  const std::size_t sheets = sheetVertex.size();
  std::vector<Vec> normal(sheets, Vec{ 0.0, 0.0, 0.0 });
  std::vector<std::vector<Vec>> faceNormals(sheets);
  for (std::size_t f = 0; f < boundary.size(); ++f)
  {
    const auto& t = boundary[f];
    const Vec n = Normalized(
      Cross((mesh.Points[t[1]] - mesh.Points[t[0]]), (mesh.Points[t[2]] - mesh.Points[t[0]])));
    for (int c = 0; c < 3; ++c)
    {
      const Vec e1 = Normalized((mesh.Points[t[(c + 1) % 3]] - mesh.Points[t[c]]));
      const Vec e2 = Normalized((mesh.Points[t[(c + 2) % 3]] - mesh.Points[t[c]]));
      const double angle = std::acos(std::clamp(Dot(e1, e2), -1.0, 1.0));
      const int s = sheetOf[f][c];
      for (int d = 0; d < 3; ++d)
        normal[s][d] += angle * n[d];
      faceNormals[s].push_back(n);
    }
  }
  std::vector<double> stretch(sheets, 1.0);
  for (std::size_t s = 0; s < sheets; ++s)
  {
    normal[s] = Normalized(normal[s]);
    // Maximise the smallest n . n_f (the axis of the faces' normal cone) by steps towards
    // the worst face with a decreasing step.
    for (int it = 0; it < 200; ++it)
    {
      const Vec* worst = nullptr;
      double lowest = 0.2;
      for (const Vec& n : faceNormals[s])
        if (Dot(n, normal[s]) < lowest)
        {
          lowest = Dot(n, normal[s]);
          worst = &n;
        }
      if (!worst)
        break;
      const double step = 1.0 / (2.0 + 0.1 * it);
      for (int d = 0; d < 3; ++d)
        normal[s][d] += step * (*worst)[d];
      normal[s] = Normalized(normal[s]);
    }
    // Thickness-preserving offset: along a normal that leans by theta from a face, the layer
    // is thinner by cos(theta); lengthen the extrusion by the mean of 1 / cos over the faces.
    double cosines = 0.0;
    for (const Vec& n : faceNormals[s])
      cosines += std::max(0.5, Dot(n, normal[s]));
    stretch[s] = faceNormals[s].empty() ? 1.0 : double(faceNormals[s].size()) / cosines;
  }

  // New points: per layer, per sheet. ids[k][s] = id of sheet s's point on top of layer k.
  const std::size_t nLayers = options.Layers.size();
  std::vector<double> depth(nLayers + 1, 0.0);
  for (std::size_t k = 0; k < nLayers; ++k)
    depth[k + 1] = depth[k] + options.Layers[k].Thickness;
  std::vector<std::vector<int>> ids(nLayers, std::vector<int>(sheets));
  int next = int(mesh.Points.size());
  for (std::size_t k = 0; k < nLayers; ++k)
    for (std::size_t s = 0; s < sheets; ++s)
      ids[k][s] = next++;
  std::vector<double> factor(sheets, 1.0);
  auto place = [&](std::vector<std::array<double, 3>>& points)
  {
    points.resize(std::size_t(next));
    for (std::size_t k = 0; k < nLayers; ++k)
      for (std::size_t s = 0; s < sheets; ++s)
      {
        const Vec& p = mesh.Points[sheetVertex[s]];
        for (int d = 0; d < 3; ++d)
          points[ids[k][s]][d] = p[d] + factor[s] * stretch[s] * depth[k + 1] * normal[s][d];
      }
  };

  // Prisms: per layer and boundary face, the 3 tets of Dompierre's rule, oriented by the base:
  // the corners in order of their sheets' rank (at first the sheet's index, i.e. the base
  // vertex's id), every side quad's diagonal from its lower corner to the higher one's copy, so
  // that neighbouring prisms agree (SplitLayerPrisms then changes ranks where that helps).
  std::vector<Prism> prisms;
  prisms.reserve(nLayers * boundary.size());
  std::vector<double> rank(sheets);
  std::iota(rank.begin(), rank.end(), 0.0);
  for (std::size_t k = 0; k < nLayers; ++k)
    for (std::size_t f = 0; f < boundary.size(); ++f)
    {
      Prism p;
      for (int c = 0; c < 3; ++c)
      {
        const int s = sheetOf[f][c];
        p.Corners[c] = { k == 0 ? boundary[f][c] : ids[k - 1][s], ids[k][s] };
      }
      p.Sheets = sheetOf[f];
      p.Tets = SplitPrism(p, rank);
      const auto& b = boundary[f];
      const double area = 0.5 *
        Norm(
          Cross((mesh.Points[b[1]] - mesh.Points[b[0]]), (mesh.Points[b[2]] - mesh.Points[b[0]])));
      p.Scale = options.InversionTolerance * options.Layers[k].Thickness * area / 3.0;
      prisms.push_back(p);
    }

  // Clamp: reduce the thickness at the corners of prisms with an inverted tet.
  std::vector<std::array<double, 3>> points = mesh.Points;
  for (int iteration = 0;; ++iteration)
  {
    place(points);
    std::vector<bool> shrink(sheets, false);
    int inverted = 0;
    for (const Prism& p : prisms)
    {
      // The threshold follows the (clamped) thickness at the prism.
      const double scale =
        p.Scale * std::min({ factor[p.Sheets[0]], factor[p.Sheets[1]], factor[p.Sheets[2]] });
      for (const auto& t : p.Tets)
        if (SignedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) <= scale)
        {
          ++inverted;
          for (int s : p.Sheets)
            shrink[s] = true;
        }
    }
    if (iteration == 0)
      result.InvertedBeforeClamp = inverted;
    if (inverted == 0)
      break;
    if (iteration >= options.MaximumClampIterations)
      break; // the rest are folds: collapsed below
    for (std::size_t s = 0; s < sheets; ++s)
      if (shrink[s])
        factor[s] *= 0.7;
  }
  // Where the surface folds so that no direction sees all of a vertex's faces, no thickness
  // helps: such vertices (clamped to almost nothing) are not extruded, the layer pinches to
  // zero there and the prisms around them become pyramids or tets (degenerate tets dropped).
  std::vector<bool> collapsed(sheets, false);
  for (std::size_t s = 0; s < sheets; ++s)
    if (factor[s] < 1e-3)
    {
      collapsed[s] = true;
      ++result.CollapsedVertices;
    }
  for (std::size_t s = 0; s < sheets; ++s)
    if (factor[s] < 1.0 && !collapsed[s])
    {
      ++result.ClampedVertices;
      result.SmallestThicknessFraction = std::min(result.SmallestThicknessFraction, factor[s]);
    }
  if (options.ChooseSplits)
    result.ResplitPrisms = SplitLayerPrisms(prisms, rank, points, factor, collapsed, options);
  // Final ids: collapsed copies are their base vertex; the others numbered after the input's.
  const int base = int(mesh.Points.size());
  result.InputPoints = base;
  std::vector<int> finalId(std::size_t(next) - base);
  int count = base;
  result.Mesh.Points.assign(mesh.Points.begin(), mesh.Points.end());
  for (std::size_t k = 0; k < nLayers; ++k)
    for (std::size_t s = 0; s < sheets; ++s)
    {
      const int old = ids[k][s] - base;
      if (collapsed[s])
        finalId[old] = sheetVertex[s];
      else
      {
        finalId[old] = count++;
        result.Mesh.Points.push_back(points[ids[k][s]]);
        result.BaseOfPoint.push_back(k == 0 ? sheetVertex[s] : finalId[ids[k - 1][s] - base]);
      }
    }
  auto remap = [&](int id) { return id < base ? id : finalId[id - base]; };
  int inverted = 0;
  Vec where{ 0.0, 0.0, 0.0 };
  for (std::size_t q = 0; q < prisms.size(); ++q)
  {
    const int layer = int(q / boundary.size());
    for (const auto& t : prisms[q].Tets)
    {
      const std::array<int, 4> tet = { remap(t[0]), remap(t[1]), remap(t[2]), remap(t[3]) };
      std::array<int, 4> sorted = tet;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        continue; // a collapsed corner: degenerate
      const auto& P = result.Mesh.Points;
      if (!(SignedVolume(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]) > 0.0))
      {
        ++inverted;
        where = P[tet[0]];
      }
      result.Mesh.Tets.push_back(tet);
      result.Mesh.Materials.push_back(options.Layers[layer].Material);
      result.LayerOfTet.push_back(layer);
      result.BaseFaceOfTet.push_back(int(q % boundary.size()));
    }
  }
  if (inverted > 0)
    throw std::runtime_error(std::to_string(inverted) + " layer tets are inverted, e.g. at (" +
      std::to_string(where[0]) + ", " + std::to_string(where[1]) + ", " + std::to_string(where[2]) +
      "), where the surface folds: smooth it or mesh it finer");
  ImproveLayerQuality(result, options);
  return result;
}

void ImproveLayerQuality(LayerResult& result, const LayerOptions& options)
{
  TetMesh& mesh = result.Mesh;
  const int first = result.InputPoints;
  const int nPoints = int(mesh.Points.size());
  // The layer tets around each extruded vertex.
  std::vector<std::vector<int>> tetsOf(std::size_t(nPoints - first));
  double smallest = 180.0;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    if (result.LayerOfTet[t] < 0)
      continue;
    smallest = std::min(smallest, TetDihedralRange(mesh, t)[0]);
    for (int v : mesh.Tets[t])
      if (v >= first)
        tetsOf[std::size_t(v - first)].push_back(int(t));
  }
  result.SmallestLayerDihedralBefore = result.SmallestLayerDihedralAfter = smallest;
  if (options.QualitySweeps <= 0 || tetsOf.empty())
    return;
  // The worst LayerTetScore of a vertex's tets (the dihedral quality and the radius ratio);
  // -1 when one is inverted.
  auto quality = [&](int v)
  {
    double q = 180.0;
    for (int t : tetsOf[std::size_t(v - first)])
    {
      const auto& T = mesh.Tets[std::size_t(t)];
      const Vec &a = mesh.Points[T[0]], &b = mesh.Points[T[1]], &c = mesh.Points[T[2]],
                &d = mesh.Points[T[3]];
      if (!(SignedVolume(a, b, c, d) > 0.0))
        return -1.0;
      q = std::min(q, LayerTetScore(a, b, c, d));
    }
    return q;
  };
  // Each extruded vertex's original direction and height above the point below it: moves are
  // tilts of at most 0.3 rad from that direction at the same height.
  std::vector<Vec> direction(tetsOf.size());
  std::vector<double> height(tetsOf.size());
  auto below = [&](int v)
  { return mesh.Points[std::size_t(result.BaseOfPoint[std::size_t(v - first)])]; };
  for (int v = first; v < nPoints; ++v)
  {
    const Vec offset = (mesh.Points[std::size_t(v)] - below(v));
    direction[std::size_t(v - first)] = Normalized(offset);
    height[std::size_t(v - first)] = Norm(offset);
  }
  std::vector<bool> moved(tetsOf.size(), false);
  for (int sweep = 0; sweep < options.QualitySweeps; ++sweep)
  {
    int changes = 0;
    for (int v = first; v < nPoints; ++v)
    {
      const std::size_t i = std::size_t(v - first);
      const double q0 = quality(v);
      if (q0 >= options.QualityTarget || q0 < 0.0 || !(height[i] > 0.0))
        continue;
      const Vec base = below(v);
      const Vec original = mesh.Points[std::size_t(v)];
      const Vec n = direction[i];
      // The neighbours' mean direction (extruded vertices of this vertex's tets at about the
      // same height, i.e. the same layer's top).
      Vec mean{ 0.0, 0.0, 0.0 };
      for (int t : tetsOf[i])
        for (int w : mesh.Tets[std::size_t(t)])
          if (w >= first && w != v &&
            std::abs(height[std::size_t(w - first)] - height[i]) < 0.5 * height[i])
            for (int d = 0; d < 3; ++d)
              mean[d] += direction[std::size_t(w - first)][d];
      Vec e1 =
        Normalized(Cross(n, std::abs(n[0]) < 0.9 ? Vec{ 1.0, 0.0, 0.0 } : Vec{ 0.0, 1.0, 0.0 }));
      const Vec e2 = Cross(n, e1);
      // Candidates: shifts parallel to the surface by up to 0.3 x the height, then corrected
      // along the extrusion direction so that the volume of the vertex's tets stays; towards
      // the neighbours' mean direction first.
      std::vector<Vec> candidates;
      if (Norm(mean) > 0.0 && Dot(Normalized(mean), n) > std::cos(0.3))
      {
        const Vec m = Normalized(mean);
        const double c = Dot(m, n);
        candidates.push_back({ m[0] / c, m[1] / c, m[2] / c });
      }
      const double diagonal = std::sqrt(0.5);
      const Vec d1 = diagonal * (e1 + e2), d2 = diagonal * (e1 - e2);
      for (double step : { 0.3, 0.15, 0.05 })
        for (const Vec& e : { e1, e2, d1, d2 })
          for (double sign : { 1.0, -1.0 })
            candidates.push_back(
              { n[0] + sign * step * e[0], n[1] + sign * step * e[1], n[2] + sign * step * e[2] });
      // The volume of the vertex's tets is affine in its position: its gradient, so that each
      // shift is corrected along the extrusion direction to keep the layer's local volume.
      auto volumeAround = [&]()
      {
        double sum = 0.0;
        for (int t : tetsOf[i])
        {
          const auto& T = mesh.Tets[std::size_t(t)];
          sum += SignedVolume(
            mesh.Points[T[0]], mesh.Points[T[1]], mesh.Points[T[2]], mesh.Points[T[3]]);
        }
        return sum;
      };
      const double v0 = volumeAround();
      Vec gradient;
      for (int d = 0; d < 3; ++d)
      {
        mesh.Points[std::size_t(v)] = original;
        mesh.Points[std::size_t(v)][d] += height[i];
        gradient[d] = (volumeAround() - v0) / height[i];
      }
      const double along = Dot(gradient, n);
      double best = q0;
      Vec bestPoint = original;
      for (std::size_t c = 0; c < candidates.size(); ++c)
      {
        const Vec& dir = candidates[c];
        Vec p = { base[0] + height[i] * dir[0], base[1] + height[i] * dir[1],
          base[2] + height[i] * dir[2] };
        if (!(std::abs(along) > 1e-12))
          continue;
        const double lambda = -Dot(gradient, (p - original)) / along;
        if (Dot((p - base), n) + lambda < 0.5 * height[i])
          continue; // would thin the layer too much
        for (int d = 0; d < 3; ++d)
          p[d] += lambda * n[d];
        mesh.Points[std::size_t(v)] = p;
        const double q = quality(v);
        if (q > best + 1e-3)
        {
          best = q;
          bestPoint = p;
        }
      }
      mesh.Points[std::size_t(v)] = bestPoint;
      if (bestPoint != original)
      {
        ++changes;
        moved[i] = true;
      }
    }
    if (changes == 0)
      break;
  }
  result.ImprovedVertices = int(std::count(moved.begin(), moved.end(), true));
  smallest = 180.0;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    if (result.LayerOfTet[t] >= 0)
      smallest = std::min(smallest, TetDihedralRange(mesh, t)[0]);
  result.SmallestLayerDihedralAfter = smallest;
}

void ExtrudeElectrodes(LayerResult& r, const std::vector<ElectrodeSite>& sites,
  const ElectrodeOptions& options, int firstLayer, std::vector<int>& electrodeOfTet,
  std::vector<double>& areas, const std::function<void(std::size_t, std::size_t)>& progress)
{
  electrodeOfTet.assign(r.Mesh.Tets.size(), -1);
  areas.clear();
  const auto skinSurface = OuterBoundary(r.Mesh);
  std::vector<std::vector<std::array<int, 3>>> patches;
  std::vector<int> owner(r.Mesh.Points.size(), -1);
  for (std::size_t e = 0; e < sites.size(); ++e)
  {
    const ElectrodeSite& site = sites[e];
    patches.push_back(site.Polygon.empty()
        ? SelectPatch(r.Mesh, skinSurface, site.Centre, site.Radius)
        : SelectPolygonPatch(r.Mesh, skinSurface, site.Polygon));
    double area = 0.0;
    for (const auto& f : patches.back())
    {
      area += TriangleArea(r.Mesh, f);
      for (int v : f)
      {
        if (owner[std::size_t(v)] >= 0 && owner[std::size_t(v)] != int(e))
          throw std::invalid_argument("electrodes " + std::to_string(owner[std::size_t(v)]) +
            " and " + std::to_string(e) + " touch: move them apart or make them smaller");
        owner[std::size_t(v)] = int(e);
      }
    }
    areas.push_back(area);
  }
  for (std::size_t e = 0; e < patches.size(); ++e)
  {
    LayerOptions electrode;
    electrode.Faces = patches[e];
    electrode.QualitySweeps = options.QualitySweeps;
    electrode.QualityTarget = options.QualityTarget;
    electrode.ChooseSplits = options.ChooseSplits;
    if (options.GelThickness > 0.0)
      electrode.Layers.push_back({ options.GelThickness, options.GelMaterial });
    if (options.MetalThickness > 0.0)
      electrode.Layers.push_back({ options.MetalThickness, options.MetalMaterial });
    if (electrode.Layers.empty())
      throw std::invalid_argument("an electrode needs a gel or metal thickness > 0");
    const std::size_t before = r.Mesh.Tets.size();
    LayerResult er = ExtrudeBoundaryLayers(r.Mesh, electrode);
    r.Mesh = std::move(er.Mesh);
    r.SmallestLayerDihedralBefore =
      std::min(r.SmallestLayerDihedralBefore, er.SmallestLayerDihedralBefore);
    r.SmallestLayerDihedralAfter =
      std::min(r.SmallestLayerDihedralAfter, er.SmallestLayerDihedralAfter);
    r.ImprovedVertices += er.ImprovedVertices;
    r.ResplitPrisms += er.ResplitPrisms;
    for (std::size_t t = before; t < r.Mesh.Tets.size(); ++t)
    {
      r.LayerOfTet.push_back(firstLayer + er.LayerOfTet[t]);
      electrodeOfTet.push_back(int(e));
    }
    if (progress)
      progress(e + 1, patches.size());
  }
}

LayerLabels ChooseLayerLabels(
  const std::vector<int>& materials, int layer, int gel, int metal, bool electrodes)
{
  const int largest =
    materials.empty() ? 0 : std::max(0, *std::max_element(materials.begin(), materials.end()));
  LayerLabels l;
  l.Layer = layer >= 0 ? layer : largest + 1;
  const int firstFree = std::max(largest, l.Layer) + 1;
  l.Gel = gel >= 0 ? gel : firstFree;
  l.Metal = metal >= 0 ? metal : std::max(firstFree, l.Gel) + 1;
  if (!electrodes)
    return l;
  for (const auto& [label, what] : { std::pair<int, const char*>(l.Gel, "ElectrodeGelMaterial"),
         { l.Metal, "ElectrodeMetalMaterial" } })
  {
    const auto used = std::count(materials.begin(), materials.end(), label);
    if (used > 0 || label == l.Layer || l.Gel == l.Metal)
      throw std::invalid_argument(std::string(what) + " " + std::to_string(label) + " is already " +
        (l.Gel == l.Metal ? "the other electrode material"
            : used > 0    ? "a material of the input mesh"
                          : "the layer's material") +
        (used > 0 ? " (" + std::to_string(used) + " tets)" : std::string()) +
        ": give the electrode gel and metal labels that no tet has (or leave them at -1 for the "
        "first free labels).");
  }
  return l;
}
}
