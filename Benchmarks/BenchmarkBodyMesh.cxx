// Speed and memory of the body-meshing chain on pamtk's reference body: wall time per stage
// (labeled image, CGAL Mesh_3 refinement and optimizers), tets and vertices, peak resident
// memory, and each material's volume against its voxels. A harness that prints figures.
//   pamtkBenchmarkBodyMesh [SPACING_MM] [CELL_SIZE_MM] [FACET_DISTANCE_MM] [VESSEL_FACET_MM]
//   [parallel] [unlimited] [improve] [target=DEG] [bend=DEG] [margin=DEG] [nocurves] [noexude]
// VESSEL_FACET_MM: facet size and distance/4 on the blood vessels' surfaces (0: global).
// parallel: CGAL's TBB mode; unlimited: perturb and exude without their 30 s wall-clock limits
// (they stop on their own criteria); improve: then pamtk's sliver removal (ImproveTetMesh), the
// quality, conformity and volumes reported before and after, with where the worst tets are;
// target=, bend= and margin=: its ImprovementOptions TargetAngle, MaximumSurfaceBend and
// NeighbourhoodMargin; nocurves: CurveSmoothing off (feature-curve vertices kept where they are);
// noexude: Mesh_3's exuder not run.
#include "LabelImageMesher.h"
#include "MeshQuality.h"
#include "ReferenceBody.h"
#include "TetImprovement.h"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
/// Where the tets are that miss the figures (smallest dihedral under 10 deg or largest
/// over 165 deg): their material, how many of their faces lie on a surface (an interface or the
/// boundary) and whether a vertex is on a feature curve (in tets of three materials or more, or
/// of two and on the boundary); each of the first 40 on a line.
void WorstTets(const pamtk::meshing::TetMesh& m)
{
  const std::vector<pamtk::meshing::TetFace> faces = pamtk::meshing::SortedTetFaces(m);
  std::vector<int> surfaceFaces(m.Tets.size(), 0), surfaceMask(m.Tets.size(), 0);
  std::vector<char> boundary(m.Points.size(), 0);
  pamtk::meshing::ForEachFace(faces,
    [&](std::size_t i, std::size_t count)
    {
      const bool surface = count == 1 ||
        m.Materials[std::size_t(faces[i].Tet)] != m.Materials[std::size_t(faces[i + 1].Tet)];
      for (std::size_t k = i; k < i + count && surface; ++k)
      {
        const std::size_t t = std::size_t(faces[k].Tet);
        ++surfaceFaces[t];
        for (std::size_t c = 0; c < 4; ++c) // the face is the one opposite vertex c
          if (std::find(faces[k].Points.begin(), faces[k].Points.end(), m.Tets[t][c]) ==
            faces[k].Points.end())
            surfaceMask[t] |= 1 << c;
      }
      if (count == 1)
        for (int v : faces[i].Points)
          boundary[std::size_t(v)] = 1;
    });
  std::vector<std::set<int>> materials(m.Points.size());
  std::vector<std::vector<int>> incident(m.Points.size());
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
    for (int v : m.Tets[t])
    {
      materials[std::size_t(v)].insert(m.Materials[t]);
      incident[std::size_t(v)].push_back(int(t));
    }
  // The tets around an edge and how many materials they hold (1: an edge inside one material,
  // which edge removal may take when its ring is small enough).
  auto ring = [&](int a, int b)
  {
    std::set<int> held;
    int count = 0;
    for (int u : incident[std::size_t(a)])
      if (std::find(m.Tets[std::size_t(u)].begin(), m.Tets[std::size_t(u)].end(), b) !=
        m.Tets[std::size_t(u)].end())
      {
        ++count;
        held.insert(m.Materials[std::size_t(u)]);
      }
    return "; ring of " + std::to_string(count) + " tets, " + std::to_string(held.size()) +
      " material(s)";
  };
  std::map<int, long> perMaterial;
  std::array<long, 5> bySurfaceFaces{};
  long onFeature = 0, total = 0;
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
  {
    const auto range = pamtk::meshing::TetDihedralRange(m, t);
    if (range[0] >= 10.0 && range[1] <= 165.0)
      continue;
    ++total;
    ++perMaterial[m.Materials[t]];
    ++bySurfaceFaces[std::size_t(surfaceFaces[t])];
    bool feature = false;
    // Each vertex: free (inside one material), on one surface, or on a feature curve (where
    // three materials meet, or two and the outside).
    char kinds[5] = "....";
    for (std::size_t i = 0; i < 4; ++i)
    {
      const std::size_t v = std::size_t(m.Tets[t][i]);
      const std::size_t sides = materials[v].size() + std::size_t(boundary[v]);
      feature = feature || sides >= 3;
      kinds[i] = sides <= 1 ? 'f' : sides == 2 ? 's' : 'c';
    }
    onFeature += feature;
    if (total > 40)
      continue;
    // The dihedral angle at each edge (i, j): between the faces holding it, opposite k and l.
    const auto& tet = m.Tets[t];
    using pamtk::operator-;
    using pamtk::operator*;
    auto dihedral = [&](std::size_t i, std::size_t j)
    {
      std::size_t other[2], n = 0;
      for (std::size_t k = 0; k < 4; ++k)
        if (k != i && k != j)
          other[n++] = k;
      const auto& a = m.Points[std::size_t(tet[i])];
      const auto axis = pamtk::Normalized(m.Points[std::size_t(tet[j])] - a);
      auto across = [&](std::size_t k)
      {
        const auto w = m.Points[std::size_t(tet[k])] - a;
        return pamtk::Normalized(w - pamtk::Dot(w, axis) * axis);
      };
      return std::acos(std::clamp(pamtk::Dot(across(other[0]), across(other[1])), -1.0, 1.0)) *
        180.0 / M_PI;
    };
    std::string where;
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j)
      {
        const double angle = dihedral(i, j);
        // The edge lies on two surface faces when both faces holding it (opposite the other two
        // vertices) are surface faces.
        int both = 0;
        for (std::size_t k = 0; k < 4; ++k)
          if (k != i && k != j && (surfaceMask[t] >> k & 1))
            ++both;
        if (angle < 10.0 || angle > 165.0)
          where += " " + std::to_string(int(std::lround(angle))) +
            (both == 2 ? " deg at an edge between two surface faces"
                       : " deg at an edge on " + std::to_string(both) + " surface faces") +
            ring(tet[i], tet[j]) + ";";
        if (both == 2)
          where += " surface bend " + std::to_string(int(std::lround(180.0 - angle))) +
            " deg at its edge between two surface faces;";
      }
    std::printf("  tet %zu: %s, dihedral %.2f - %.2f deg, %d faces on a surface, vertices %s "
                "(f free, s on one surface, c on a feature curve);%s\n",
      t, pamtk::sources::TissueNames()[std::size_t(m.Materials[t])].c_str(), range[0], range[1],
      surfaceFaces[t], kinds, where.c_str());
  }
  std::printf("tets under 10 deg or over 165 deg: %ld; with 0..4 faces on a surface: %ld %ld %ld "
              "%ld %ld; with a vertex on a feature curve: %ld; per material:",
    total, bySurfaceFaces[0], bySurfaceFaces[1], bySurfaceFaces[2], bySurfaceFaces[3],
    bySurfaceFaces[4], onFeature);
  for (const auto& [material, count] : perMaterial)
    std::printf(" %d %s: %ld;", material,
      pamtk::sources::TissueNames()[std::size_t(material)].c_str(), count);
  std::printf("\n");
}
}

int main(int argc, char* argv[])
{
  using clock = std::chrono::steady_clock;
  pamtk::sources::BodyOptions body;
  body.Spacing = argc > 1 ? std::atof(argv[1]) : 2.0;
  pamtk::meshing::MesherOptions mesher;
  mesher.DefaultCellSize = argc > 2 ? std::atof(argv[2]) : 8.0;
  mesher.FacetDistance = argc > 3 ? std::atof(argv[3]) : 0.0;
  bool improve = false, unlimited = false;
  pamtk::meshing::ImprovementOptions improvement;
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    mesher.Parallel = mesher.Parallel || flag == "parallel";
    improve = improve || flag == "improve";
    if (flag.rfind("target=", 0) == 0)
      improvement.TargetAngle = std::atof(flag.c_str() + 7);
    if (flag.rfind("bend=", 0) == 0)
      improvement.MaximumSurfaceBend = std::atof(flag.c_str() + 5);
    if (flag.rfind("margin=", 0) == 0)
      improvement.NeighbourhoodMargin = std::atof(flag.c_str() + 7);
    if (flag == "nocurves")
      improvement.CurveSmoothing = false;
    if (flag == "noexude")
      mesher.Exude = false;
    unlimited = unlimited || flag == "unlimited";
  }
  mesher.OptimizerTimeLimit = unlimited ? 0.0 : 30.0;
  mesher.Improve = false;                   // timed on its own below
  if (argc > 4 && std::atof(argv[4]) > 0.0) // (a flag word reads as 0)
  {
    mesher.FacetSizes[pamtk::sources::Blood] = std::atof(argv[4]);
    mesher.FacetDistances[pamtk::sources::Blood] = 0.25 * std::atof(argv[4]);
  }
  std::map<std::string, double> stage;
  auto last = clock::now();
  const pamtk::sources::ReferenceBody reference = pamtk::sources::MakeReferenceBody(body);
  stage["labeled image"] = std::chrono::duration<double>(clock::now() - last).count();
  last = clock::now();
  std::string current = "domain";
  const pamtk::meshing::TetMesh mesh = pamtk::meshing::MeshLabelImage(reference.Image, mesher,
    [&](double, const char* name)
    {
      const auto now = clock::now();
      stage[current] += std::chrono::duration<double>(now - last).count();
      last = now;
      current = name;
    });
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf("reference body: %d x %d x %d voxels of %g mm; Mesh_3 cell size %g mm, facet "
              "distance %g mm (0: 1 voxel), %s\n",
    reference.Image.Dimensions[0], reference.Image.Dimensions[1], reference.Image.Dimensions[2],
    body.Spacing, mesher.DefaultCellSize, mesher.FacetDistance,
    mesher.Parallel ? "parallel (TBB)" : "sequential");
  double total = 0.0;
  for (const char* name :
    { "labeled image", "domain", "initialization", "refinement", "perturb", "exude", "output" })
  {
    std::printf("  %-16s %8.2f s\n", name, stage[name]);
    total += stage[name];
  }
  std::printf("total %.1f s; %zu vertices, %zu tets; peak resident memory %.2f GB\n", total,
    mesh.Points.size(), mesh.Tets.size(), usage.ru_maxrss / 1048576.0);
  std::map<int, double> voxels;
  const double voxel = body.Spacing * body.Spacing * body.Spacing;
  for (std::uint8_t l : reference.Image.Labels)
    if (l)
      voxels[l] += voxel;
  auto report = [&](const pamtk::meshing::TetMesh& m, const char* what)
  {
    const auto quality = pamtk::meshing::ReportQuality(m);
    const auto& all = quality.All;
    const auto conformity = pamtk::meshing::CheckConformity(m);
    std::printf("%s: %zu tets; dihedral angles %.2f to %.2f deg; tets under 5 / 10 / 15 deg: %ld / "
                "%ld / %ld (%.3f%% under 15), over 165 deg: %ld; inverted %ld; %s\n",
      what, m.Tets.size(), all.MinDihedral, all.MaxDihedral, all.UnderSmall[0], all.UnderSmall[1],
      all.UnderSmall[2], 100.0 * all.UnderSmall[2] / double(all.Tets), all.OverLarge, all.Inverted,
      conformity.Conformal() ? "conformal" : "NOT conformal");
    std::map<int, double> meshed;
    for (const auto& s : quality.Materials)
      meshed[s.Material] = s.Volume;
    std::printf("  volume per material (mesh / voxels - 1):");
    for (const auto& [label, v] : voxels)
      std::printf(" %d %+.2f%%", label, 100.0 * (meshed[label] / v - 1.0));
    std::printf("\n");
  };
  report(mesh, "Mesh_3");
  if (improve)
  {
    pamtk::meshing::TetMesh improved = mesh;
    const auto start = clock::now();
    const auto result = pamtk::meshing::ImproveTetMesh(improved, improvement);
    const double seconds = std::chrono::duration<double>(clock::now() - start).count();
    std::printf("improvement (ImproveTetMesh, target %g deg, surface bend %g deg, neighbourhoods "
                "+%g deg, curve slides %s): %.2f s, %d passes; %ld edge removals, "
                "%ld 2-3 flips, %ld vertex moves, %ld edge splits, %ld surface flips; tets under "
                "the target %ld -> %ld\n",
      improvement.TargetAngle, improvement.MaximumSurfaceBend, improvement.NeighbourhoodMargin,
      improvement.CurveSmoothing ? "on" : "off", seconds, result.Passes, result.EdgeRemovals,
      result.FaceFlips, result.SmoothedVertices, result.EdgeSplits, result.SurfaceEdgeFlips,
      result.BadBefore, result.BadAfter);
    report(improved, "improved");
    WorstTets(improved);
  }
  return 0;
}
