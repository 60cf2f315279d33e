#include "TetImprovement.h"

#include "MeshQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace pamtk::meshing
{
double TetShapeQuality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const TetMeasure measure = MeasureTet(a, b, c, d);
  if (measure.SixVolume <= 0.0 || measure.Flat())
    return -1.0;
  const auto [lo, hi] = DihedralRange(a, b, c, d);
  return std::min(lo, 180.0 - hi);
}

namespace
{
using Tet = std::array<int, 4>;

class Improver
{
public:
  Improver(TetMesh& mesh, const ImprovementOptions& options)
    : Mesh(mesh)
    , Options(options)
  {
    const int points = int(mesh.Points.size());
    this->Incident.resize(mesh.Points.size());
    for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
      for (int v : mesh.Tets[t])
      {
        if (v < 0 || v >= points)
          throw std::invalid_argument(
            "tet " + std::to_string(t) + " names point " + std::to_string(v) + " out of range");
        this->Incident[std::size_t(v)].push_back(int(t));
      }
    this->Alive.assign(mesh.Tets.size(), 1);
    if (mesh.Materials.empty())
      mesh.Materials.assign(mesh.Tets.size(), 0);
    this->Quality.resize(mesh.Tets.size());
    for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    {
      // A flat tet (to rounding) is the worst there is (-1): any change that removes it is kept.
      // An inverted one means the mesh is not a valid input.
      this->Quality[t] = this->Q(mesh.Tets[t]);
      const auto& p = mesh.Points;
      const auto& v = mesh.Tets[t];
      const TetMeasure m = MeasureTet(
        p[std::size_t(v[0])], p[std::size_t(v[1])], p[std::size_t(v[2])], p[std::size_t(v[3])]);
      if (m.SixVolume < 0.0 && !m.Flat())
        throw std::invalid_argument("tet " + std::to_string(t) +
          " is inverted: the improvement needs positively oriented tets (orient them first)");
    }
    this->MarkFixedVertices();
  }

  ImprovementResult Run(const std::function<void(double)>& progress)
  {
    ImprovementResult result;
    std::tie(result.WorstBefore, result.BadBefore) = this->Worst();
    const int rounds = this->Options.NeighbourhoodMargin > 0.0 ? 3 : 0;
    const double steps = this->Options.MaximumPasses * (1.0 + rounds);
    int step = 0;
    auto passes = [&](const std::function<std::vector<int>()>& candidates, double target)
    {
      long changes = 0;
      for (int pass = 0; pass < this->Options.MaximumPasses; ++pass)
      {
        const long before = changes;
        changes += this->Pass(candidates(), target, result);
        ++result.Passes;
        if (progress)
          progress(std::min(1.0, ++step / steps));
        if (changes == before)
          break;
      }
      return changes;
    };
    const double target = this->Options.TargetAngle;
    auto underTarget = [&]
    {
      std::vector<int> bad;
      for (std::size_t t = 0; t < this->Mesh.Tets.size(); ++t)
        if (this->Alive[t] && this->Quality[t] < target)
          bad.push_back(int(t));
      return bad;
    };
    passes(underTarget, target);
    // The tets left under the target are boxed in by their neighbours: those (sharing a vertex
    // with them) are worked on up to the neighbourhood's target, then the rest again.
    for (int round = 0; round < rounds; ++round)
    {
      std::vector<int> neighbourhood;
      for (int t : underTarget())
        for (int v : this->Mesh.Tets[std::size_t(t)])
          for (int u : this->Incident[std::size_t(v)])
            if (this->Alive[std::size_t(u)])
              neighbourhood.push_back(u);
      std::sort(neighbourhood.begin(), neighbourhood.end());
      neighbourhood.erase(
        std::unique(neighbourhood.begin(), neighbourhood.end()), neighbourhood.end());
      if (neighbourhood.empty())
        break;
      // The neighbourhood and the tets its changes make (appended after `made`).
      const std::size_t made = this->Mesh.Tets.size();
      const long around = passes(
        [&]
        {
          std::vector<int> alive;
          for (int t : neighbourhood)
            if (this->Alive[std::size_t(t)])
              alive.push_back(t);
          for (std::size_t t = made; t < this->Mesh.Tets.size(); ++t)
            if (this->Alive[t])
              alive.push_back(int(t));
          return alive;
        },
        target + this->Options.NeighbourhoodMargin);
      if (around == 0 || passes(underTarget, target) == 0)
        break;
    }
    this->Compact();
    std::tie(result.WorstAfter, result.BadAfter) = this->Worst();
    return result;
  }

private:
  /// One pass over the candidate tets under the target, worst first: the first operation that
  /// raises the worst quality around each. Returns the changes made.
  long Pass(const std::vector<int>& candidates, double target, ImprovementResult& result)
  {
    std::vector<std::pair<double, int>> bad;
    for (int t : candidates)
      if (this->Quality[std::size_t(t)] < target)
        bad.emplace_back(this->Quality[std::size_t(t)], t);
    std::sort(bad.begin(), bad.end());
    long changes = 0;
    for (const auto& [q, t] : bad)
    {
      if (!this->Alive[std::size_t(t)] || this->Quality[std::size_t(t)] != q)
        continue;
      if (this->Options.EdgeRemoval && this->RemoveAnEdge(t))
        ++result.EdgeRemovals;
      else if (this->Options.FaceFlips && this->FlipAFace(t))
        ++result.FaceFlips;
      else if (this->Options.Smoothing && this->SmoothAVertex(t))
        ++result.SmoothedVertices;
      else if (this->Options.EdgeSplits && this->SplitAnEdge(t))
        ++result.EdgeSplits;
      else if (this->Options.MaximumSurfaceBend > 0.0 && this->FlipASurfaceEdge(t))
        ++result.SurfaceEdgeFlips;
      else
        continue;
      ++changes;
    }
    return changes;
  }

  double Q(const Tet& t) const
  {
    const auto& p = this->Mesh.Points;
    return TetShapeQuality(
      p[std::size_t(t[0])], p[std::size_t(t[1])], p[std::size_t(t[2])], p[std::size_t(t[3])]);
  }

  std::pair<double, long> Worst() const
  {
    double worst = std::numeric_limits<double>::infinity();
    long bad = 0;
    for (std::size_t t = 0; t < this->Mesh.Tets.size(); ++t)
      if (this->Alive[t])
      {
        worst = std::min(worst, this->Quality[t]);
        bad += this->Quality[t] < this->Options.TargetAngle;
      }
    return { worst, bad };
  }

  /// Vertices on a boundary face or on a face between two materials: not free (they move only
  /// by slides along their surface or curve).
  void MarkFixedVertices()
  {
    const std::vector<TetFace> faces = SortedTetFaces(this->Mesh);
    this->Fixed.assign(this->Mesh.Points.size(), 0);
    ForEachFace(faces,
      [&](std::size_t i, std::size_t count)
      {
        const auto material = [&](std::size_t k)
        { return this->Mesh.Materials[std::size_t(faces[k].Tet)]; };
        if (count != 2 || material(i) != material(i + 1))
          for (int v : faces[i].Points)
            this->Fixed[std::size_t(v)] = 1;
      });
  }

  /// The alive tets holding all of the given vertices.
  std::vector<int> TetsWith(std::initializer_list<int> vertices) const
  {
    const int first = *vertices.begin();
    std::vector<int> out;
    for (int t : this->Incident[std::size_t(first)])
    {
      if (!this->Alive[std::size_t(t)])
        continue;
      const Tet& tet = this->Mesh.Tets[std::size_t(t)];
      bool all = true;
      for (int v : vertices)
        all = all && std::find(tet.begin(), tet.end(), v) != tet.end();
      if (all)
        out.push_back(t);
    }
    return out;
  }

  /// Replaces tets `old` by `replacement` (all of material `material`, positively oriented).
  void Replace(const std::vector<int>& old, const std::vector<Tet>& replacement, int material)
  {
    for (int t : old)
      this->Alive[std::size_t(t)] = 0;
    for (const Tet& tet : replacement)
    {
      const int id = int(this->Mesh.Tets.size());
      this->Mesh.Tets.push_back(tet);
      this->Mesh.Materials.push_back(material);
      this->Alive.push_back(1);
      this->Quality.push_back(this->Q(tet));
      for (int v : tet)
        this->Incident[std::size_t(v)].push_back(id);
    }
    // Dead entries are dropped from the incidence lists of the vertices involved.
    for (int t : old)
      for (int v : this->Mesh.Tets[std::size_t(t)])
      {
        auto& list = this->Incident[std::size_t(v)];
        list.erase(std::remove_if(
                     list.begin(), list.end(), [&](int u) { return !this->Alive[std::size_t(u)]; }),
          list.end());
      }
  }

  /// [deg] the largest dihedral angle of the tets.
  double LargestDihedral(const std::vector<int>& tets) const
  {
    const auto& p = this->Mesh.Points;
    double largest = 0.0;
    for (int t : tets)
    {
      const Tet& v = this->Mesh.Tets[std::size_t(t)];
      largest = std::max(largest,
        DihedralRange(p[std::size_t(v[0])], p[std::size_t(v[1])], p[std::size_t(v[2])],
          p[std::size_t(v[3])])[1]);
    }
    return largest;
  }

  double WorstOf(const std::vector<int>& tets) const
  {
    double q = std::numeric_limits<double>::infinity();
    for (int t : tets)
      q = std::min(q, this->Quality[std::size_t(t)]);
    return q;
  }

  /// A tet (positively oriented) of the four points, or nothing when they are flat.
  bool Oriented(Tet& tet) const
  {
    const auto& p = this->Mesh.Points;
    const TetMeasure m = MeasureTet(p[std::size_t(tet[0])], p[std::size_t(tet[1])],
      p[std::size_t(tet[2])], p[std::size_t(tet[3])]);
    if (m.Flat())
      return false;
    if (m.SixVolume < 0.0)
      std::swap(tet[2], tet[3]);
    return true;
  }

  /// Edge removal on the edges of tet t: the best ring triangulation of the first edge whose
  /// removal raises the worst quality around it.
  bool RemoveAnEdge(int t)
  {
    const Tet tet = this->Mesh.Tets[std::size_t(t)];
    const int material = this->Mesh.Materials[std::size_t(t)];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const int a = tet[std::size_t(i)], b = tet[std::size_t(j)];
        const std::vector<int> around = this->TetsWith({ a, b });
        if (around.size() < 3 || int(around.size()) > this->Options.MaximumRing)
          continue;
        std::vector<int> ring;
        if (!this->Ring(a, b, around, material, ring))
          continue;
        std::vector<Tet> replacement;
        const double before = this->WorstOf(around);
        if (this->TriangulateRing(a, b, ring, before, replacement))
        {
          this->Replace(around, replacement, material);
          return true;
        }
      }
    return false;
  }

  /// The ring of vertices around edge (a, b) in order, when the edge is inside one material
  /// (its tets all of `material` and closing around it: not on the boundary).
  bool Ring(
    int a, int b, const std::vector<int>& around, int material, std::vector<int>& ring) const
  {
    std::map<int, std::vector<int>> next; // ring vertex -> its two neighbours on the ring
    for (int t : around)
    {
      if (this->Mesh.Materials[std::size_t(t)] != material)
        return false;
      int other[2], m = 0;
      for (int v : this->Mesh.Tets[std::size_t(t)])
        if (v != a && v != b)
          other[m++] = v;
      next[other[0]].push_back(other[1]);
      next[other[1]].push_back(other[0]);
    }
    for (const auto& [v, n] : next)
      if (n.size() != 2)
        return false; // open: the edge is on the boundary
    if (next.size() != around.size())
      return false;
    ring.assign(1, next.begin()->first);
    int previous = -1;
    while (ring.size() < around.size())
    {
      const auto& n = next[ring.back()];
      const int step = n[0] != previous ? n[0] : n[1];
      previous = ring.back();
      ring.push_back(step);
    }
    if (std::find(next[ring.back()].begin(), next[ring.back()].end(), ring.front()) ==
      next[ring.back()].end())
      return false;
    const auto& p = this->Mesh.Points;
    if (SixSignedVolume(p[std::size_t(a)], p[std::size_t(b)], p[std::size_t(ring[0])],
          p[std::size_t(ring[1])]) < 0.0)
      std::reverse(ring.begin(), ring.end());
    return true;
  }

  /// Klincsek's dynamic programme over the triangulations of the ring polygon: each triangle
  /// (r_i, r_k, r_j) makes the tets (a, r_i, r_k, r_j) and (b, r_i, r_k, r_j), which must be
  /// on opposite sides of it. Succeeds when the best one's worst tet beats `before`.
  bool TriangulateRing(
    int a, int b, const std::vector<int>& ring, double before, std::vector<Tet>& out)
  {
    const int m = int(ring.size());
    const double none = -std::numeric_limits<double>::infinity();
    // The ring is ordered so that (a, b, r_i, r_i+1) is positive: a triangle (r_i, r_k, r_j)
    // of the ring polygon (i < k < j) then has a on its negative side and b on its positive one
    // when it lies inside the polygon as the edge sees it; a folded triangle fails the signs.
    const auto& p = this->Mesh.Points;
    auto tets = [&](int i, int k, int j)
    {
      const int ri = ring[std::size_t(i)], rk = ring[std::size_t(k)], rj = ring[std::size_t(j)];
      return std::array<Tet, 2>{ Tet{ a, ri, rk, rj }, Tet{ b, ri, rj, rk } };
    };
    auto triangle = [&](int i, int k, int j)
    {
      double q = std::numeric_limits<double>::infinity();
      for (const Tet& tet : tets(i, k, j))
      {
        const TetMeasure measure = MeasureTet(p[std::size_t(tet[0])], p[std::size_t(tet[1])],
          p[std::size_t(tet[2])], p[std::size_t(tet[3])]);
        if (!(measure.SixVolume > 0.0) || measure.Flat())
          return none;
        q = std::min(q, this->Q(tet));
      }
      return q;
    };
    std::vector<double> best(std::size_t(m * m), std::numeric_limits<double>::infinity());
    std::vector<int> split(std::size_t(m * m), -1);
    for (int length = 2; length < m; ++length)
      for (int i = 0; i + length < m; ++i)
      {
        const int j = i + length;
        double value = none;
        for (int k = i + 1; k < j; ++k)
        {
          const double q = std::min(
            { best[std::size_t(i * m + k)], best[std::size_t(k * m + j)], triangle(i, k, j) });
          if (q > value)
          {
            value = q;
            split[std::size_t(i * m + j)] = k;
          }
        }
        best[std::size_t(i * m + j)] = value;
      }
    if (!(best[std::size_t(m - 1)] > before + 1e-9))
      return false;
    std::vector<std::pair<int, int>> stack{ { 0, m - 1 } };
    while (!stack.empty())
    {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j - i < 2)
        continue;
      const int k = split[std::size_t(i * m + j)];
      for (const Tet& tet : tets(i, k, j))
        out.push_back(tet);
      stack.push_back({ i, k });
      stack.push_back({ k, j });
    }
    return true;
  }

  /// The 2-3 flip of a face of tet t shared with a tet of the same material.
  bool FlipAFace(int t)
  {
    const Tet tet = this->Mesh.Tets[std::size_t(t)];
    const int material = this->Mesh.Materials[std::size_t(t)];
    for (int skip = 0; skip < 4; ++skip)
    {
      int f[3], m = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip)
          f[m++] = tet[std::size_t(i)];
      const std::vector<int> both = this->TetsWith({ f[0], f[1], f[2] });
      if (both.size() != 2)
        continue;
      const int u = both[0] == t ? both[1] : both[0];
      if (this->Mesh.Materials[std::size_t(u)] != material)
        continue;
      const int d = tet[std::size_t(skip)];
      int e = -1;
      for (int v : this->Mesh.Tets[std::size_t(u)])
        if (v != f[0] && v != f[1] && v != f[2])
          e = v;
      std::vector<Tet> replacement;
      double worst = std::numeric_limits<double>::infinity();
      bool valid = true;
      for (int k = 0; k < 3 && valid; ++k)
      {
        Tet n{ f[k], f[(k + 1) % 3], d, e };
        // Each new tet must have d and e on opposite sides of the plane through the edge and
        // the face's third vertex: equivalently the segment d e crosses the face, which holds
        // when all three new tets have the same orientation.
        const auto& p = this->Mesh.Points;
        const double s = SixSignedVolume(
          p[std::size_t(n[0])], p[std::size_t(n[1])], p[std::size_t(n[2])], p[std::size_t(n[3])]);
        if (k == 0)
          worst = s; // remember the sign in `worst` until the qualities are known
        valid = (s > 0.0) == (worst > 0.0) && this->Oriented(n);
        replacement.push_back(n);
      }
      if (!valid)
        continue;
      worst = std::numeric_limits<double>::infinity();
      for (const Tet& n : replacement)
        worst = std::min(worst, this->Q(n));
      if (worst > this->WorstOf(both) + 1e-9)
      {
        this->Replace(both, replacement, material);
        return true;
      }
    }
    return false;
  }

  /// Splits an edge of tet t (longest first) at its midpoint, each tet around it into two
  /// halves of its own material, and moves the new vertex where its tets are better: kept when
  /// the worst quality around the edge rises, else undone. Inside one material the new vertex
  /// is free and smoothed: what a sliver whose four vertices lie on surfaces needs (no flip
  /// improves it, none of them may move). On a surface or a feature curve (with
  /// MaximumSurfaceBend > 0) the midpoint lies on it, so the surface and every material's volume
  /// stay exactly; it then slides along its surface where the slides allow: what a tet filling
  /// a fold of a surface needs (two faces on the surface over an edge too long for the fold).
  bool SplitAnEdge(int t)
  {
    const Tet tet = this->Mesh.Tets[std::size_t(t)];
    const int material = this->Mesh.Materials[std::size_t(t)];
    std::vector<std::pair<double, std::array<int, 2>>> edges;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const int a = tet[std::size_t(i)], b = tet[std::size_t(j)];
        edges.push_back(
          { -Distance(this->Mesh.Points[std::size_t(a)], this->Mesh.Points[std::size_t(b)]),
            { a, b } });
      }
    std::sort(edges.begin(), edges.end());
    for (const auto& [length, edge] : edges)
    {
      const int a = edge[0], b = edge[1];
      const std::vector<int> around = this->TetsWith({ a, b });
      // The edge is inside `material` when every tet around it is of it and they close around
      // it (each other vertex in two of them).
      std::map<int, int> others;
      bool inside = true;
      for (int u : around)
      {
        inside = inside && this->Mesh.Materials[std::size_t(u)] == material;
        for (int v : this->Mesh.Tets[std::size_t(u)])
          if (v != a && v != b)
            ++others[v];
      }
      for (const auto& [v, count] : others)
        inside = inside && count == 2;
      if (!inside && !this->FoldCapEdge(t, a, b))
        continue;
      const double before = this->WorstOf(around);
      // A fold cap's smallest dihedral angles are at edges through a or b, which the split
      // keeps (the halves' faces there lie in its faces' planes): there a split that keeps the
      // worst quality and lowers the largest dihedral angle around the edge is kept too.
      const double largestBefore = inside ? 0.0 : this->LargestDihedral(around);
      const int m = int(this->Mesh.Points.size());
      this->Mesh.Points.push_back(
        0.5 * (this->Mesh.Points[std::size_t(a)] + this->Mesh.Points[std::size_t(b)]));
      this->Incident.emplace_back();
      this->Fixed.push_back(inside ? 0 : 1);
      const std::size_t first = this->Mesh.Tets.size();
      for (int u : around)
      {
        std::vector<Tet> halves;
        for (int end : { a, b })
        {
          Tet half = this->Mesh.Tets[std::size_t(u)];
          std::replace(half.begin(), half.end(), end, m); // the same orientation
          halves.push_back(half);
        }
        this->Replace({ u }, halves, this->Mesh.Materials[std::size_t(u)]);
      }
      if (inside)
        this->Smooth(m);
      else if (this->Options.SurfaceSmoothing || this->Options.CurveSmoothing)
      {
        SurfaceFan fan;
        if (this->FanOf(m, fan))
          this->Smooth(m, &fan);
      }
      double after = std::numeric_limits<double>::infinity();
      for (std::size_t u = first; u < this->Mesh.Tets.size(); ++u)
        after = std::min(after, this->Quality[u]);
      std::vector<int> added;
      for (std::size_t u = first; u < this->Mesh.Tets.size(); ++u)
        added.push_back(int(u));
      if (after > before + 1e-9 ||
        (!inside && after > before - 1e-9 && this->LargestDihedral(added) < largestBefore - 1e-6))
        return true;
      // Undo: the halves out, the old tets back, the point removed (it is the last one).
      for (int u : added)
        this->Alive[std::size_t(u)] = 0;
      for (int u : around)
      {
        this->Alive[std::size_t(u)] = 1;
        for (int v : this->Mesh.Tets[std::size_t(u)])
          this->Incident[std::size_t(v)].push_back(u);
      }
      for (int v : { a, b })
        this->DropDead(v);
      for (const auto& [v, count] : others)
        this->DropDead(v);
      this->Mesh.Points.pop_back();
      this->Incident.pop_back();
      this->Fixed.pop_back();
      this->Mesh.Tets.resize(first);
      this->Mesh.Materials.resize(first);
      this->Alive.resize(first);
      this->Quality.resize(first);
    }
    return false;
  }

  /// Whether edge (a, b) of tet t is where t fills a fold of one surface (MaximumSurfaceBend >
  /// 0): both of t's faces holding it on that surface (one material beyond both, or the
  /// outside), bent there by more than MaximumSurfaceBend (less, and the surface edge flip takes
  /// t), and t's largest dihedral, at least 180 deg - TargetAngle, at the opposite edge (c, d).
  /// Only there are surface edges split (splitting them wherever a split raised the worst tet
  /// around was measured cascading: 15,709 splits and 75 s on the paper-density body, more tets
  /// left bad).
  bool FoldCapEdge(int t, int a, int b) const
  {
    if (!(this->Options.MaximumSurfaceBend > 0.0))
      return false;
    const Tet& tet = this->Mesh.Tets[std::size_t(t)];
    const int material = this->Mesh.Materials[std::size_t(t)];
    int other[2], beyond[2], n = 0;
    for (int k = 0; k < 4; ++k)
      if (tet[std::size_t(k)] != a && tet[std::size_t(k)] != b)
      {
        // The face opposite tet[k] holds (a, b).
        const int u = this->Across(t, k);
        beyond[n] = u < 0 ? -1 : this->Mesh.Materials[std::size_t(u)];
        if (beyond[n] == material)
          return false;
        other[n++] = tet[std::size_t(k)];
      }
    return beyond[0] == beyond[1] &&
      this->DihedralAt(a, b, other[0], other[1]) < 180.0 - this->Options.MaximumSurfaceBend &&
      this->DihedralAt(other[0], other[1], a, b) >= 180.0 - this->Options.TargetAngle;
  }

  void DropDead(int v)
  {
    auto& list = this->Incident[std::size_t(v)];
    list.erase(
      std::remove_if(list.begin(), list.end(),
        [&](int u) { return u >= int(this->Alive.size()) || !this->Alive[std::size_t(u)]; }),
      list.end());
  }

  /// [deg] the dihedral angle at edge (a, b) between the faces (a, b, c) and (a, b, d).
  double DihedralAt(int a, int b, int c, int d) const
  {
    const auto& p = this->Mesh.Points;
    const Vec3 axis = Normalized(p[std::size_t(b)] - p[std::size_t(a)]);
    auto acrossAxis = [&](int v)
    {
      const Vec3 w = p[std::size_t(v)] - p[std::size_t(a)];
      return Normalized(w - Dot(w, axis) * axis);
    };
    return std::acos(std::clamp(Dot(acrossAxis(c), acrossAxis(d)), -1.0, 1.0)) * 180.0 / M_PI;
  }

  /// The tet across face `skip` of tet t (the face without its vertex `skip`), or -1 on the
  /// boundary.
  int Across(int t, int skip) const
  {
    const Tet& tet = this->Mesh.Tets[std::size_t(t)];
    int f[3], m = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip)
        f[m++] = tet[std::size_t(i)];
    for (int u : this->TetsWith({ f[0], f[1], f[2] }))
      if (u != t)
        return u;
    return -1;
  }

  /// A flat tet t of material A with two faces (a, b, c), (a, b, d) on one surface (the other
  /// side of both of material B, or both outside) over edge (a, b) where the surface bends by at
  /// most MaximumSurfaceBend: the surface's edge (a, b) flipped to (c, d). Inside, t goes over
  /// to B and the edge (a, b), now inside B, is removed; on the outer boundary t is removed. The
  /// surface moves by at most t's thickness and A's volume by t's volume. Kept when the worst
  /// quality around the edge rises, else undone.
  bool FlipASurfaceEdge(int t)
  {
    const int material = this->Mesh.Materials[std::size_t(t)];
    int across[4], constrained[4], count = 0;
    for (int k = 0; k < 4; ++k)
    {
      across[k] = this->Across(t, k);
      const bool fixed = across[k] < 0 || this->Mesh.Materials[std::size_t(across[k])] != material;
      if (fixed)
        constrained[count++] = k;
    }
    if (count == 4 && this->AbsorbASpeck(t, across))
      return true;
    // Two surface faces over an edge (a, b) with one material B (or the outside) beyond both;
    // with three or four surface faces (a tet pinched in a layer thinner than the mesh), each
    // such pair is tried.
    for (int i = 0; i < count; ++i)
      for (int j = i + 1; j < count; ++j)
        if (this->FlipSurfaceEdge(t, constrained[i], constrained[j], across))
          return true;
    return false;
  }

  /// The flip of FlipASurfaceEdge over the faces opposite tet t's vertices k0 and k1.
  bool FlipSurfaceEdge(int t, int k0, int k1, const int across[4])
  {
    const Tet tet = this->Mesh.Tets[std::size_t(t)];
    const int material = this->Mesh.Materials[std::size_t(t)];
    const int u0 = across[k0], u1 = across[k1];
    const bool outside = u0 < 0 && u1 < 0;
    if (!outside &&
      (u0 < 0 || u1 < 0 ||
        this->Mesh.Materials[std::size_t(u0)] != this->Mesh.Materials[std::size_t(u1)]))
      return false;
    // Faces opposite c = tet[k0] and d = tet[k1] are (a, b, d) and (a, b, c).
    const int c = tet[std::size_t(k0)], d = tet[std::size_t(k1)];
    int ab[2], m = 0;
    for (int v : tet)
      if (v != c && v != d)
        ab[m++] = v;
    const int a = ab[0], b = ab[1];
    // The tet's dihedral angle at (a, b) is 180 deg less the surface's bend there.
    if (this->DihedralAt(a, b, c, d) < 180.0 - this->Options.MaximumSurfaceBend)
      return false;
    if (outside)
    {
      // Removed, unless that would leave one of its vertices without a tet.
      for (int v : tet)
        if (this->TetsWith({ v }).size() < 2)
          return false;
      this->Replace({ t }, {}, material);
      return true;
    }
    const int other = this->Mesh.Materials[std::size_t(u0)];
    const std::vector<int> around = this->TetsWith({ a, b });
    const double before = this->WorstOf(around);
    this->Mesh.Materials[std::size_t(t)] = other;
    std::vector<int> ring;
    std::vector<Tet> replacement;
    if (int(around.size()) <= this->Options.MaximumRing && this->Ring(a, b, around, other, ring) &&
      this->TriangulateRing(a, b, ring, before, replacement))
    {
      this->Replace(around, replacement, other);
      return true;
    }
    this->Mesh.Materials[std::size_t(t)] = material;
    return false;
  }

  /// A tet whose four neighbours are all of one other material (a one-tet speck of its own):
  /// goes over to that material.
  bool AbsorbASpeck(int t, const int across[4])
  {
    if (across[0] < 0)
      return false;
    const int other = this->Mesh.Materials[std::size_t(across[0])];
    for (int k = 1; k < 4; ++k)
      if (across[k] < 0 || this->Mesh.Materials[std::size_t(across[k])] != other)
        return false;
    this->Mesh.Materials[std::size_t(t)] = other;
    return true;
  }

  /// Moves a vertex of tet t where its tets' worst quality is higher: a free one (inside one
  /// material) anywhere, one on a surface along it (SurfaceFan).
  bool SmoothAVertex(int t)
  {
    const Tet tet = this->Mesh.Tets[std::size_t(t)];
    bool moved = false;
    for (int v : tet)
      if (!this->Fixed[std::size_t(v)])
        moved = this->Smooth(v) || moved;
      else if ((this->Options.SurfaceSmoothing || this->Options.CurveSmoothing) &&
        this->Options.MaximumSurfaceBend > 0.0)
      {
        SurfaceFan fan;
        if (this->FanOf(v, fan))
          moved = this->Smooth(v, &fan) || moved;
      }
    return moved;
  }

  /// The surface around a vertex that may slide along it, or the feature curve it lies on.
  /// On one surface (between one pair of materials, or one material and the outside): its faces
  /// closing once around v, within MaximumSurfaceBend of their mean normal, and the volume of the
  /// tets on the side the normal points away from, whose gradient in v's position keeps that
  /// volume (and so both materials') as v moves. On a feature curve, where three sheets meet
  /// (three materials, or two and the outside): each sheet's faces around v within the bend of
  /// that sheet's mean normal, the curve through v straight within the bend, and the one
  /// direction that keeps every material's volume (the cross product of two materials' volume
  /// gradients: the volumes are affine in v's position, so exactly).
  struct SurfaceFan
  {
    std::vector<std::array<int, 2>> Edges; ///< the faces (v, u, w), normal out of Side
    /// On one surface: its mean normal (the only sheet's).
    const Vec3& Normal() const { return this->Normals[0]; }
    std::vector<int> Sheets;              ///< each face's sheet (0 on one surface)
    std::vector<Vec3> Normals;            ///< each sheet's mean normal at the start, unit
    int Side = 0;                         ///< the material the normal points away from
    Vec3 VolumeGradient{ 0.0, 0.0, 0.0 }; ///< of 6 x the volume of Side's tets around v
    Vec3 Start{ 0.0, 0.0, 0.0 };
    bool OnCurve = false;
    Vec3 Tangent{ 0.0, 0.0, 0.0 };     ///< on a curve: the direction keeping all volumes, unit
    std::array<int, 2> Ends{ -1, -1 }; ///< on a curve: its neighbours along it
  };

  /// 6 x the volume of material's tets around v, with v at `at`.
  double SixVolumeAround(int v, int material, const Vec3& at) const
  {
    double sum = 0.0;
    for (int t : this->Incident[std::size_t(v)])
      if (this->Alive[std::size_t(t)] && this->Mesh.Materials[std::size_t(t)] == material)
      {
        std::array<Vec3, 4> corner;
        for (std::size_t i = 0; i < 4; ++i)
        {
          const int w = this->Mesh.Tets[std::size_t(t)][i];
          corner[i] = w == v ? at : this->Mesh.Points[std::size_t(w)];
        }
        sum += SixSignedVolume(corner[0], corner[1], corner[2], corner[3]);
      }
    return sum;
  }

  /// Its gradient in v's position (affine: differences are exact to rounding).
  Vec3 SixVolumeGradient(int v, int material) const
  {
    const Vec3 start = this->Mesh.Points[std::size_t(v)];
    const double base = this->SixVolumeAround(v, material, start);
    Vec3 gradient{ 0.0, 0.0, 0.0 };
    for (std::size_t d = 0; d < 3; ++d)
    {
      Vec3 at = start;
      at[d] += 1.0;
      gradient[d] = this->SixVolumeAround(v, material, at) - base;
    }
    return gradient;
  }

  bool FanOf(int v, SurfaceFan& fan) const
  {
    const auto& p = this->Mesh.Points;
    // The faces holding v, by their two other points: each in one tet of v's star (on the
    // boundary) or two (the tet beyond a face holding v holds v too), so no search outside it.
    struct StarFace
    {
      std::array<int, 2> Others;
      int Tet, Opposite; // the tet and its vertex off the face
      bool operator<(const StarFace& o) const { return this->Others < o.Others; }
    };
    std::vector<StarFace> faces;
    for (int t : this->Incident[std::size_t(v)])
    {
      if (!this->Alive[std::size_t(t)])
        continue;
      const Tet& tet = this->Mesh.Tets[std::size_t(t)];
      for (std::size_t k = 0; k < 4; ++k)
        if (tet[k] != v)
        {
          std::array<int, 2> others{ -1, -1 };
          for (std::size_t i = 0; i < 4; ++i)
            if (i != k && tet[i] != v)
              (others[0] < 0 ? others[0] : others[1]) = tet[i];
          if (others[0] > others[1])
            std::swap(others[0], others[1]);
          faces.push_back({ others, t, tet[k] });
        }
    }
    std::sort(faces.begin(), faces.end());
    // The surface faces, each with its sheet: the pair of materials on its sides (-1 outside).
    std::vector<std::array<int, 2>> keys;
    for (std::size_t i = 0; i < faces.size();)
    {
      std::size_t j = i + 1;
      while (j < faces.size() && faces[j].Others == faces[i].Others)
        ++j;
      if (j - i > 2)
        return false; // a face in three tets: not a valid mesh around v
      const int material = this->Mesh.Materials[std::size_t(faces[i].Tet)];
      const int beyond = j - i == 1 ? -1 : this->Mesh.Materials[std::size_t(faces[i + 1].Tet)];
      if (beyond != material)
      {
        const std::array<int, 2> key{ std::min(material, beyond), std::max(material, beyond) };
        const auto found = std::find(keys.begin(), keys.end(), key);
        fan.Sheets.push_back(int(found - keys.begin()));
        if (found == keys.end())
          keys.push_back(key);
        if (keys.size() > 3)
          return false; // a corner: four or more sheets meet at v
        // The face (v, x, y) oriented with its normal away from its tet of the larger material
        // (outwards on the boundary).
        const StarFace& f = material == key[1] ? faces[i] : faces[i + 1];
        int x = f.Others[0], y = f.Others[1];
        const Vec3 n =
          Cross(p[std::size_t(x)] - p[std::size_t(v)], p[std::size_t(y)] - p[std::size_t(v)]);
        if (Dot(n, p[std::size_t(f.Opposite)] - p[std::size_t(v)]) > 0.0)
          std::swap(x, y);
        fan.Edges.push_back({ x, y });
      }
      i = j;
    }
    if (fan.Edges.size() < 3)
      return false;
    fan.Start = p[std::size_t(v)];
    fan.Normals.assign(keys.size(), Vec3{ 0.0, 0.0, 0.0 });
    for (std::size_t f = 0; f < fan.Edges.size(); ++f)
    {
      const auto& e = fan.Edges[f];
      Vec3& n = fan.Normals[std::size_t(fan.Sheets[f])];
      n = n + Cross(p[std::size_t(e[0])] - fan.Start, p[std::size_t(e[1])] - fan.Start);
    }
    for (Vec3& n : fan.Normals)
      n = Normalized(n);
    if (keys.size() == 1 && this->Options.SurfaceSmoothing)
      return this->SurfaceFanOf(v, keys[0][1], fan);
    if (keys.size() == 3 && this->Options.CurveSmoothing)
      return this->CurveFanOf(v, keys, fan);
    return false; // two sheets only: not a manifold curve (or a surface with a fold)
  }

  /// FanOf on one surface, Side its larger material.
  bool SurfaceFanOf(int v, int side, SurfaceFan& fan) const
  {
    // One cycle through every face (a disc around v, not two sheets touching at it nor an open
    // fan): each face's first point starts exactly one face, and the walk returns after all.
    std::map<int, int> next;
    for (const auto& e : fan.Edges)
      next[e[0]] = e[1];
    if (next.size() != fan.Edges.size())
      return false;
    int w = fan.Edges[0][0];
    for (std::size_t step = 0; step < fan.Edges.size(); ++step)
    {
      const auto it = next.find(w);
      if (it == next.end() || (step + 1 < fan.Edges.size()) == (it->second == fan.Edges[0][0]))
        return false;
      w = it->second;
    }
    fan.Side = side;
    if (!this->FanWithinBend(fan, fan.Start))
      return false;
    fan.VolumeGradient = this->SixVolumeGradient(v, fan.Side);
    // Side's volume grows as v moves along the normal (out of Side); a fan whose volume hardly
    // changes along its normal cannot keep it by a normal correction.
    return Dot(fan.VolumeGradient, fan.Normal()) > 0.5 * Norm(fan.VolumeGradient);
  }

  /// FanOf on a feature curve: three sheets (keys), each an open fan between the curve's two
  /// neighbours of v.
  bool CurveFanOf(int v, const std::vector<std::array<int, 2>>& keys, SurfaceFan& fan) const
  {
    // Three materials (-1: the outside) whose sheets pair them all: A|B, A|C, B|C.
    std::vector<int> materials;
    for (const auto& key : keys)
      for (int m : key)
        if (std::find(materials.begin(), materials.end(), m) == materials.end())
          materials.push_back(m);
    if (materials.size() != 3)
      return false;
    // Each point around v in two faces of one sheet, but the curve's two, in one face of each.
    std::map<int, std::array<int, 3>> uses;
    for (std::size_t f = 0; f < fan.Edges.size(); ++f)
      for (int u : fan.Edges[f])
        ++uses[u][std::size_t(fan.Sheets[f])];
    int ends = 0;
    for (const auto& [u, count] : uses)
    {
      const bool end = count[0] == 1 && count[1] == 1 && count[2] == 1;
      const int sheets = (count[0] > 0) + (count[1] > 0) + (count[2] > 0);
      if (end && ends < 2)
        fan.Ends[std::size_t(ends++)] = u;
      else if (end || sheets != 1 || count[0] + count[1] + count[2] != 2)
        return false;
    }
    if (ends != 2)
      return false;
    fan.OnCurve = true;
    if (!this->FanWithinBend(fan, fan.Start))
      return false;
    // The two materials inside the mesh whose volumes fix the third's (or the outside's).
    std::vector<int> inside;
    for (int m : materials)
      if (m >= 0)
        inside.push_back(m);
    const Vec3 ga = this->SixVolumeGradient(v, inside[0]);
    const Vec3 gb = this->SixVolumeGradient(v, inside[1]);
    const Vec3 along = Cross(ga, gb);
    if (!(Norm(along) > 0.1 * Norm(ga) * Norm(gb)))
      return false; // the sheets nearly coplanar: the direction is ill-defined
    fan.Tangent = Normalized(along);
    // It must run along the curve.
    const Vec3 chord = Normalized(
      this->Mesh.Points[std::size_t(fan.Ends[1])] - this->Mesh.Points[std::size_t(fan.Ends[0])]);
    return std::abs(Dot(fan.Tangent, chord)) >=
      std::cos(this->Options.MaximumSurfaceBend * M_PI / 180.0);
  }

  /// Every face of the fan, with v at `at`, within MaximumSurfaceBend of its sheet's normal; on
  /// a curve, the curve's turn at v within it too.
  bool FanWithinBend(const SurfaceFan& fan, const Vec3& at) const
  {
    const auto& p = this->Mesh.Points;
    const double cosBend = std::cos(this->Options.MaximumSurfaceBend * M_PI / 180.0);
    for (std::size_t f = 0; f < fan.Edges.size(); ++f)
    {
      const auto& e = fan.Edges[f];
      const Vec3 n = Normalized(Cross(p[std::size_t(e[0])] - at, p[std::size_t(e[1])] - at));
      if (!(Dot(n, fan.Normals[std::size_t(fan.Sheets[f])]) >= cosBend))
        return false;
    }
    if (fan.OnCurve)
    {
      const Vec3 in = Normalized(at - p[std::size_t(fan.Ends[0])]);
      const Vec3 out = Normalized(p[std::size_t(fan.Ends[1])] - at);
      if (!(Dot(in, out) >= cosBend))
        return false;
    }
    return true;
  }

  /// A position on the fan's surface: `at` moved along the normal so that Side's volume is
  /// that at the start (6 V is affine in the position).
  static Vec3 OnFan(const SurfaceFan& fan, const Vec3& at)
  {
    const Vec3 shift = at - fan.Start;
    if (fan.OnCurve)
      return fan.Start + Dot(shift, fan.Tangent) * fan.Tangent;
    const Vec3& normal = fan.Normal();
    const Vec3 tangential = shift - Dot(shift, normal) * normal;
    const double correction =
      -Dot(fan.VolumeGradient, tangential) / Dot(fan.VolumeGradient, normal);
    return fan.Start + tangential + correction * normal;
  }

  double StarQuality(int v, const Vec3& at)
  {
    Vec3& p = this->Mesh.Points[std::size_t(v)];
    const Vec3 saved = p;
    p = at;
    double q = std::numeric_limits<double>::infinity();
    for (int t : this->Incident[std::size_t(v)])
      if (this->Alive[std::size_t(t)])
        q = std::min(q, this->Q(this->Mesh.Tets[std::size_t(t)]));
    p = saved;
    return q;
  }

  /// Moves vertex v where its tets' worst quality is higher: towards its neighbours' centroid,
  /// then up the worst tet's quality gradient. With a fan, along the surface (each position
  /// tangential to it, corrected to keep the volumes, its faces within the bend).
  bool Smooth(int v, const SurfaceFan* fan = nullptr)
  {
    const std::vector<int>& star = this->Incident[std::size_t(v)];
    Vec3 centroid{ 0.0, 0.0, 0.0 };
    double length = 0.0;
    int count = 0;
    int worstTet = -1;
    double worst = std::numeric_limits<double>::infinity();
    for (int t : star)
    {
      if (!this->Alive[std::size_t(t)])
        continue;
      if (this->Quality[std::size_t(t)] < worst)
      {
        worst = this->Quality[std::size_t(t)];
        worstTet = t;
      }
      for (int u : this->Mesh.Tets[std::size_t(t)])
        if (u != v)
        {
          centroid = centroid + this->Mesh.Points[std::size_t(u)];
          length += Distance(this->Mesh.Points[std::size_t(u)], this->Mesh.Points[std::size_t(v)]);
          ++count;
        }
    }
    if (count == 0 || worstTet < 0)
      return false;
    centroid = (1.0 / count) * centroid;
    length /= count;
    auto place = [&](const Vec3& at) { return fan ? OnFan(*fan, at) : at; };
    auto score = [&](const Vec3& at)
    {
      if (fan && !this->FanWithinBend(*fan, at))
        return -std::numeric_limits<double>::infinity();
      return this->StarQuality(v, at);
    };
    const Vec3 start = this->Mesh.Points[std::size_t(v)];
    Vec3 bestAt = start;
    double best = worst;
    // Towards the centroid.
    for (double s : { 1.0, 0.5, 0.25 })
    {
      const Vec3 at = place(Lerp(start, centroid, s));
      const double q = score(at);
      if (q > best)
      {
        best = q;
        bestAt = at;
      }
    }
    // Up the gradient of the worst tet's quality (central differences), a few steps.
    for (int iteration = 0; iteration < 3; ++iteration)
    {
      const double h = 1e-3 * length;
      Vec3 gradient{ 0.0, 0.0, 0.0 };
      Vec3& p = this->Mesh.Points[std::size_t(v)];
      const Vec3 saved = p;
      p = bestAt;
      // The worst tet at the current best position.
      int w = worstTet;
      double wq = std::numeric_limits<double>::infinity();
      for (int t : star)
        if (this->Alive[std::size_t(t)])
        {
          const double q = this->Q(this->Mesh.Tets[std::size_t(t)]);
          if (q < wq)
          {
            wq = q;
            w = t;
          }
        }
      for (std::size_t d = 0; d < 3; ++d)
      {
        p = bestAt;
        p[d] += h;
        const double plus = this->Q(this->Mesh.Tets[std::size_t(w)]);
        p = bestAt;
        p[d] -= h;
        const double minus = this->Q(this->Mesh.Tets[std::size_t(w)]);
        gradient[d] = (plus - minus) / (2.0 * h);
      }
      p = saved;
      if (fan && fan->OnCurve)
        gradient = Dot(gradient, fan->Tangent) * fan->Tangent;
      else if (fan)
        gradient = gradient - Dot(gradient, fan->Normal()) * fan->Normal();
      const double norm = Norm(gradient);
      if (!(norm > 0.0))
        break;
      bool improved = false;
      for (double s : { 0.2, 0.1, 0.05, 0.02 })
      {
        const Vec3 at = place(bestAt + (s * length / norm) * gradient);
        const double q = score(at);
        if (q > best + 1e-9)
        {
          best = q;
          bestAt = at;
          improved = true;
          break;
        }
      }
      if (!improved)
        break;
    }
    if (!(best > worst + 1e-9))
      return false;
    this->Mesh.Points[std::size_t(v)] = bestAt;
    for (int t : star)
      if (this->Alive[std::size_t(t)])
        this->Quality[std::size_t(t)] = this->Q(this->Mesh.Tets[std::size_t(t)]);
    return true;
  }

  void Compact()
  {
    std::size_t kept = 0;
    for (std::size_t t = 0; t < this->Mesh.Tets.size(); ++t)
      if (this->Alive[t])
      {
        this->Mesh.Tets[kept] = this->Mesh.Tets[t];
        this->Mesh.Materials[kept] = this->Mesh.Materials[t];
        this->Quality[kept] = this->Quality[t];
        this->Alive[kept] = 1;
        ++kept;
      }
    this->Mesh.Tets.resize(kept);
    this->Mesh.Materials.resize(kept);
    this->Quality.resize(kept);
    this->Alive.resize(kept);
  }

  TetMesh& Mesh;
  const ImprovementOptions& Options;
  std::vector<std::vector<int>> Incident;
  std::vector<char> Alive;
  std::vector<double> Quality;
  std::vector<char> Fixed;
};
}

ImprovementResult ImproveTetMesh(
  TetMesh& mesh, const ImprovementOptions& options, const std::function<void(double)>& progress)
{
  if (!(options.TargetAngle > 0.0 && options.TargetAngle < 70.5))
    throw std::invalid_argument("the target angle must be in (0, 70.5) degrees");
  if (!mesh.Materials.empty() && mesh.Materials.size() != mesh.Tets.size())
    throw std::invalid_argument("the mesh has " + std::to_string(mesh.Materials.size()) +
      " materials for " + std::to_string(mesh.Tets.size()) + " tets");
  const bool noMaterials = mesh.Materials.empty();
  Improver improver(mesh, options);
  ImprovementResult result = improver.Run(progress);
  if (noMaterials)
    mesh.Materials.clear();
  return result;
}
}
