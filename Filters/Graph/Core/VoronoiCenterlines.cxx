#include "VoronoiCenterlines.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <string>

namespace pamtk
{
namespace centerlines
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

double Distance(const Point& a, const Point& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Undirected edge -> the number of triangles using it.
std::map<std::pair<int, int>, int> EdgeUses(const Surface& s)
{
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : s.Triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  return uses;
}

/// Arc-length resampling of a line at `step`.
Centerline Resample(const Centerline& line, double step)
{
  Centerline out;
  if (line.Points.size() < 2 || !(step > 0.0))
    return line;
  std::vector<double> s(line.Points.size(), 0.0);
  for (std::size_t i = 1; i < s.size(); ++i)
    s[i] = s[i - 1] + Distance(line.Points[i - 1], line.Points[i]);
  const int n = std::max(1, int(std::lround(s.back() / step)));
  std::size_t seg = 0;
  for (int k = 0; k <= n; ++k)
  {
    const double target = s.back() * k / n;
    while (seg + 2 < s.size() && s[seg + 1] < target)
      ++seg;
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0.0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    Point p;
    for (int d = 0; d < 3; ++d)
      p[d] = (1.0 - t) * line.Points[seg][d] + t * line.Points[seg + 1][d];
    out.Points.push_back(p);
    out.Radius.push_back((1.0 - t) * line.Radius[seg] + t * line.Radius[seg + 1]);
  }
  return out;
}
}

std::vector<Profile> BoundaryProfiles(const Surface& surface)
{
  CheckSurface(surface);
  const auto uses = EdgeUses(surface);
  std::map<int, int> next; // directed boundary edges a -> b as the triangles run them
  for (const auto& t : surface.Triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      if (uses.at({ std::min(a, b), std::max(a, b) }) == 1)
      {
        if (next.count(a))
          throw std::invalid_argument("the surface's boundary is not manifold at point " +
            std::to_string(a) + " (two open edges leave it): clean or remesh the surface");
        next[a] = b;
      }
    }
  std::vector<Profile> profiles;
  while (!next.empty())
  {
    Profile p;
    int v = next.begin()->first;
    while (next.count(v))
    {
      p.Loop.push_back(v);
      const int w = next[v];
      next.erase(v);
      v = w;
    }
    if (v != p.Loop.front())
      throw std::invalid_argument("an open boundary of the surface does not close into a loop");
    for (int id : p.Loop)
      for (int d = 0; d < 3; ++d)
        p.Centre[d] += surface.Points[std::size_t(id)][d] / double(p.Loop.size());
    for (int id : p.Loop)
      p.MeanRadius += Distance(surface.Points[std::size_t(id)], p.Centre) / double(p.Loop.size());
    profiles.push_back(p);
  }
  return profiles;
}

Surface CapProfiles(
  const Surface& surface, const std::vector<Profile>& profiles, std::vector<int>& centreIds)
{
  Surface closed = surface;
  centreIds.clear();
  for (const Profile& p : profiles)
  {
    const int c = int(closed.Points.size());
    closed.Points.push_back(p.Centre);
    centreIds.push_back(c);
    for (std::size_t i = 0; i < p.Loop.size(); ++i)
    {
      // The loop runs as the surface's triangles do; the cap runs the other way.
      const int a = p.Loop[i], b = p.Loop[(i + 1) % p.Loop.size()];
      closed.Triangles.push_back({ b, a, c });
      ++closed.CapTriangles;
    }
  }
  return closed;
}

void CheckSurface(const Surface& surface)
{
  for (std::size_t i = 0; i < surface.Points.size(); ++i)
  {
    const Point& p = surface.Points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::invalid_argument("surface point " + std::to_string(i) + " is not finite (" +
        std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
        "): remove or repair it");
  }
  const int n = int(surface.Points.size());
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
    for (int v : surface.Triangles[t])
      if (v < 0 || v >= n)
        throw std::invalid_argument("triangle " + std::to_string(t) + " has point id " +
          std::to_string(v) + ", outside the surface's " + std::to_string(n) + " points");
}

VoronoiDiagram ComputeVoronoiDiagram(const Surface& closed)
{
  CheckSurface(closed); // a NaN point sends CGAL's Delaunay insertion into an endless walk
  if (closed.Points.size() < 4 || closed.Triangles.empty())
    throw std::invalid_argument("the surface has fewer than 4 points or no triangle");
  int open = 0, nonManifold = 0;
  for (const auto& [edge, count] : EdgeUses(closed))
  {
    open += count == 1;
    nonManifold += count > 2;
  }
  if (nonManifold > 0)
    throw std::invalid_argument("the surface is not manifold: " + std::to_string(nonManifold) +
      " edges are shared by more than two triangles; clean or remesh it");
  if (open > 0)
    throw std::invalid_argument(
      "the surface is not closed: " + std::to_string(open) + " open edges (cap its profiles)");

  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertices;
  for (const Point& p : closed.Points)
    vertices.push_back(mesh.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : closed.Triangles)
    if (mesh.add_face(vertices[std::size_t(t[0])], vertices[std::size_t(t[1])],
          vertices[std::size_t(t[2])]) == Mesh::null_face())
      throw std::invalid_argument("the surface's triangles are not consistently oriented or it "
                                  "self-touches (a triangle could not join the mesh); clean it "
                                  "(e.g. vtkPolyDataNormals with consistency on)");
  // Self-intersections among the surface's own triangles (the caps' fans, on profiles that are
  // not flat, may touch the wall near the rim: they are not checked).
  {
    std::vector<Mesh::Face_index> faces;
    for (Mesh::Face_index f : mesh.faces())
      if (std::size_t(f) < closed.Triangles.size() - closed.CapTriangles)
        faces.push_back(f);
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(faces, mesh, std::back_inserter(pairs));
    if (!pairs.empty())
      throw std::invalid_argument("the surface intersects itself (" + std::to_string(pairs.size()) +
        " pairs of triangles): repair it (e.g. remesh) first");
  }
  const CGAL::Side_of_triangle_mesh<Mesh, K> inside(mesh);

  std::vector<std::pair<K::Point_3, int>> input;
  for (std::size_t i = 0; i < closed.Points.size(); ++i)
    input.emplace_back(
      K::Point_3(closed.Points[i][0], closed.Points[i][1], closed.Points[i][2]), int(i));
  Delaunay dt(input.begin(), input.end());

  VoronoiDiagram voronoi;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
  {
    c->info() = -1;
    const K::Point_3 centre = CGAL::circumcenter(
      c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point());
    if (inside(centre) != CGAL::ON_BOUNDED_SIDE)
      continue;
    c->info() = int(voronoi.Vertices.size());
    voronoi.Vertices.push_back({ centre.x(), centre.y(), centre.z() });
    voronoi.Radius.push_back(std::sqrt(CGAL::squared_distance(centre, c->vertex(0)->point())));
  }
  if (voronoi.Vertices.empty())
    throw std::invalid_argument("no Delaunay sphere lies inside the surface");
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    if (c->info() >= 0)
      for (int i = 0; i < 4; ++i)
      {
        const auto n = c->neighbor(i);
        if (!dt.is_infinite(n) && n->info() > c->info())
          voronoi.Edges.push_back({ c->info(), n->info() });
      }
  voronoi.Poles.assign(closed.Points.size(), -1);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
  {
    std::vector<Delaunay::Cell_handle> cells;
    dt.finite_incident_cells(v, std::back_inserter(cells));
    int best = -1;
    for (const auto& c : cells)
      if (c->info() >= 0 &&
        (best < 0 || voronoi.Radius[std::size_t(c->info())] > voronoi.Radius[std::size_t(best)]))
        best = c->info();
    voronoi.Poles[std::size_t(v->info())] = best;
  }
  // Duplicate surface points share the first one's Delaunay vertex: give them its pole.
  std::map<std::array<double, 3>, int> firstAt;
  for (std::size_t i = 0; i < closed.Points.size(); ++i)
  {
    const auto [it, added] = firstAt.emplace(closed.Points[i], int(i));
    if (!added && voronoi.Poles[i] < 0)
      voronoi.Poles[i] = voronoi.Poles[std::size_t(it->second)];
  }
  return voronoi;
}

std::vector<Centerline> ComputeCenterlines(const Surface& closed, const VoronoiDiagram& voronoi,
  int source, const std::vector<int>& targets, const CenterlineOptions& options)
{
  const auto pole = [&](int seed)
  {
    if (seed < 0 || std::size_t(seed) >= voronoi.Poles.size())
      throw std::invalid_argument("seed " + std::to_string(seed) + " is not a surface point id");
    if (voronoi.Poles[std::size_t(seed)] < 0)
      throw std::invalid_argument("seed " + std::to_string(seed) +
        " has no internal Voronoi vertex (is the surface closed around it?)");
    return voronoi.Poles[std::size_t(seed)];
  };
  const int start = pole(source);
  const std::size_t n = voronoi.Vertices.size();
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (const auto& e : voronoi.Edges)
  {
    const double cost =
      Distance(voronoi.Vertices[std::size_t(e[0])], voronoi.Vertices[std::size_t(e[1])]) * 0.5 *
      (1.0 / voronoi.Radius[std::size_t(e[0])] + 1.0 / voronoi.Radius[std::size_t(e[1])]);
    adjacent[std::size_t(e[0])].emplace_back(e[1], cost);
    adjacent[std::size_t(e[1])].emplace_back(e[0], cost);
  }
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> previous(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  cost[std::size_t(start)] = 0.0;
  queue.push({ 0.0, start });
  while (!queue.empty())
  {
    const auto [c, v] = queue.top();
    queue.pop();
    if (c > cost[std::size_t(v)])
      continue;
    for (const auto& [w, edgeCost] : adjacent[std::size_t(v)])
      if (c + edgeCost < cost[std::size_t(w)])
      {
        cost[std::size_t(w)] = c + edgeCost;
        previous[std::size_t(w)] = v;
        queue.push({ cost[std::size_t(w)], w });
      }
  }

  std::vector<Centerline> lines;
  for (int target : targets)
  {
    const int end = pole(target);
    if (!std::isfinite(cost[std::size_t(end)]))
      throw std::invalid_argument("target seed " + std::to_string(target) +
        " cannot be reached from the source seed " + std::to_string(source) +
        " through the inside of the surface (a separate piece?)");
    std::vector<int> path;
    for (int v = end; v >= 0; v = previous[std::size_t(v)])
      path.push_back(v);
    std::reverse(path.begin(), path.end());
    Centerline line;
    if (options.AppendSeedPoints)
    {
      line.Points.push_back(closed.Points[std::size_t(source)]);
      line.Radius.push_back(voronoi.Radius[std::size_t(start)]);
    }
    for (int v : path)
    {
      line.Points.push_back(voronoi.Vertices[std::size_t(v)]);
      line.Radius.push_back(voronoi.Radius[std::size_t(v)]);
    }
    if (options.AppendSeedPoints)
    {
      line.Points.push_back(closed.Points[std::size_t(target)]);
      line.Radius.push_back(voronoi.Radius[std::size_t(end)]);
    }
    // Laplacian smoothing of the interior (the Voronoi path zigzags at the sampling scale).
    for (int it = 0; it < options.SmoothingIterations; ++it)
    {
      const Centerline before = line;
      for (std::size_t i = 1; i + 1 < line.Points.size(); ++i)
      {
        for (int d = 0; d < 3; ++d)
          line.Points[i][d] += options.SmoothingFactor *
            (0.5 * (before.Points[i - 1][d] + before.Points[i + 1][d]) - before.Points[i][d]);
        line.Radius[i] += options.SmoothingFactor *
          (0.5 * (before.Radius[i - 1] + before.Radius[i + 1]) - before.Radius[i]);
      }
    }
    lines.push_back(options.ResamplingStep > 0.0 ? Resample(line, options.ResamplingStep) : line);
  }
  return lines;
}

void ProfileSeeds(const std::vector<Profile>& profiles, const std::vector<int>& centres,
  int sourceProfile, const std::vector<int>& targetProfiles, int& source, std::vector<int>& targets)
{
  if (profiles.size() < 2)
    throw std::invalid_argument("the surface has " + std::to_string(profiles.size()) +
      " open profiles: PROFILES seeding needs at least 2 (open the vessel ends, or use "
      "POINT_IDS with source and target point ids)");
  if (sourceProfile < 0)
    sourceProfile =
      int(std::max_element(profiles.begin(), profiles.end(),
            [](const Profile& a, const Profile& b) { return a.MeanRadius < b.MeanRadius; }) -
        profiles.begin());
  if (sourceProfile >= int(profiles.size()))
    throw std::invalid_argument("source profile " + std::to_string(sourceProfile) +
      " does not exist (the surface has " + std::to_string(profiles.size()) + ")");
  source = centres[std::size_t(sourceProfile)];
  targets.clear();
  if (targetProfiles.empty())
  {
    for (std::size_t p = 0; p < profiles.size(); ++p)
      if (int(p) != sourceProfile)
        targets.push_back(centres[p]);
    return;
  }
  for (int p : targetProfiles)
  {
    if (p < 0 || p >= int(profiles.size()) || p == sourceProfile)
      throw std::invalid_argument(
        "target profile " + std::to_string(p) + " does not exist or is the source");
    targets.push_back(centres[std::size_t(p)]);
  }
}
}
}
