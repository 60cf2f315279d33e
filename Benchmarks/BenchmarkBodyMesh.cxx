// Speed and memory of the body-meshing chain on pamtk's reference body: wall time per stage
// (labeled image, CGAL Mesh_3 refinement and optimizers), tets and vertices, peak resident
// memory, and each material's volume against its voxels. A harness that prints figures.
//   pamtkBenchmarkBodyMesh [SPACING_MM] [CELL_SIZE_MM] [FACET_DISTANCE_MM] [VESSEL_FACET_MM]
//   [parallel]
// VESSEL_FACET_MM: facet size and distance/4 on the blood vessels' surfaces (0: global).
#include "LabelImageMesher.h"
#include "MeshQuality.h"
#include "ReferenceBody.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

int main(int argc, char* argv[])
{
  using clock = std::chrono::steady_clock;
  pamtk::sources::BodyOptions body;
  body.Spacing = argc > 1 ? std::atof(argv[1]) : 2.0;
  pamtk::meshing::MesherOptions mesher;
  mesher.DefaultCellSize = argc > 2 ? std::atof(argv[2]) : 8.0;
  mesher.FacetDistance = argc > 3 ? std::atof(argv[3]) : 0.0;
  mesher.OptimizerTimeLimit = 30.0;
  mesher.Parallel = argc > 5 && std::string(argv[5]) == "parallel";
  if (argc > 4 && std::atof(argv[4]) > 0.0)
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
  std::map<int, double> voxels, meshed;
  const double voxel = body.Spacing * body.Spacing * body.Spacing;
  for (std::uint8_t l : reference.Image.Labels)
    if (l)
      voxels[l] += voxel;
  double smallest = 180.0;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    meshed[mesh.Materials[t]] += pamtk::meshing::TetVolume(mesh, t);
    smallest = std::min(smallest, pamtk::meshing::TetDihedralRange(mesh, t)[0]);
  }
  std::printf(
    "smallest dihedral angle %.2f deg; volume per material (mesh / voxels - 1):\n", smallest);
  for (const auto& [label, v] : voxels)
    std::printf("  %2d %-30s %+7.2f%%\n", label, pamtk::sources::TissueNames()[label].c_str(),
      100.0 * (meshed[label] / v - 1.0));
  return 0;
}
