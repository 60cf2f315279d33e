// Known answers of the labeled-image tetrahedral mesher (CGAL Mesh_3): CGAL's real liver
// segmentation and synthetic images, volumes per material against the voxel volumes.
#include "LabelImageMesher.h"
#include "MeshQuality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <thread>

using namespace pamtk::meshing;

namespace
{
std::map<int, double> VoxelVolumes(const LabelImage& image)
{
  std::map<int, double> v;
  const double voxel = image.Spacing[0] * image.Spacing[1] * image.Spacing[2];
  for (std::uint8_t l : image.Labels)
    if (l != 0)
      v[l] += voxel;
  return v;
}

std::map<int, double> MeshVolumes(const TetMesh& mesh)
{
  std::map<int, double> v;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    v[mesh.Materials[t]] += TetVolume(mesh, t);
  return v;
}

/// The boundary faces of each label: faces of exactly one of its tets (sorted vertex triples).
std::map<int, std::vector<std::array<int, 3>>> LabelSurfaces(const TetMesh& mesh)
{
  std::map<std::pair<int, std::array<int, 3>>, int> count;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> f;
      for (int i = 0, m = 0; i < 4; ++i)
        if (i != skip)
          f[m++] = mesh.Tets[t][i];
      std::sort(f.begin(), f.end());
      ++count[{ mesh.Materials[t], f }];
    }
  std::map<int, std::vector<std::array<int, 3>>> surfaces;
  for (const auto& [key, n] : count)
    if (n == 1)
      surfaces[key.first].push_back(key.second);
  return surfaces;
}

double TriangleAreaSquared(const TetMesh& mesh, const std::array<int, 3>& f)
{
  const auto& a = mesh.Points[f[0]];
  const auto& b = mesh.Points[f[1]];
  const auto& c = mesh.Points[f[2]];
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.25 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

/// A box of label 1 with a ball of label 2 inside, in a background margin.
LabelImage BallInBox(int n, double h)
{
  LabelImage image;
  image.Dimensions = { n, n, n };
  image.Spacing = { h, h, h };
  image.Labels.assign(std::size_t(n) * n * n, 0);
  const double c = 0.5 * (n - 1), r = 0.25 * n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const bool inside = i >= 3 && j >= 3 && k >= 3 && i < n - 3 && j < n - 3 && k < n - 3;
        const double d2 = (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c);
        image.Labels[image.Index(i, j, k)] = d2 <= r * r ? 2 : inside ? 1 : 0;
      }
  return image;
}
}

TEST(LabelImageMesher, LiverSegmentation)
{
  const LabelImage image = ReadCGALImage(PAMTK_TEST_DATA_DIR "/images/liver.inr.gz");
  ASSERT_EQ(image.Dimensions[0], 438);
  MesherOptions options; // perturb + exude, sequential, seed 0
  options.DefaultCellSize = 6.0;
  options.FacetSize = 4.0;
  options.FacetDistance = 1.0;
  options.SliverBound = 12.0;
  const auto start = std::chrono::steady_clock::now();
  const TetMesh mesh = MeshLabelImage(image, options);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto voxels = VoxelVolumes(image);
  const auto meshed = MeshVolumes(mesh);
  double worstDihedral = 180.0, smallestVolume = 1e300;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    worstDihedral = std::min(worstDihedral, TetDihedralRange(mesh, t)[0]);
    smallestVolume = std::min(smallestVolume, TetVolume(mesh, t));
  }
  std::cout << "measured: liver " << mesh.Points.size() << " vertices, " << mesh.Tets.size()
            << " tets in " << seconds << " s; min dihedral " << worstDihedral
            << " deg; smallest tet " << smallestVolume << " mm^3\n";
  EXPECT_GT(smallestVolume, 0.0);
  EXPECT_GE(worstDihedral, 10.0);
  const double voxel = image.Spacing[0] * image.Spacing[1] * image.Spacing[2];
  for (const auto& [label, volume] : voxels)
  {
    ASSERT_TRUE(meshed.count(label)) << "label " << label << " not meshed";
    const double error = meshed.at(label) / volume - 1.0;
    std::cout << "  label " << label << ": " << volume / voxel << " voxels, " << volume
              << " mm^3, mesh " << meshed.at(label) << " mm^3 (" << 100.0 * error << "%)\n";
    // Label 84 is 2 voxels: Mesh_3's boundary interpolates between voxel centres, so a blob of
    // a few voxels has about half their volume whatever the sizes; it must be present only.
    if (volume >= 1000.0 * voxel)
    {
      EXPECT_LE(std::abs(error), 0.03) << "label " << label;
    }
  }
  // Every vertex is used by a tet (numbered in order of first use).
  std::vector<bool> used(mesh.Points.size(), false);
  for (const auto& t : mesh.Tets)
    for (int v : t)
      used[v] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
}

TEST(LabelImageMesher, ComponentSeedingMeshesEveryLabelOfTheLiver)
{
  // Seeding per component through faces, edges and corners instead of CGAL's per face-connected
  // component: every label still meshed, the same volumes.
  const LabelImage image = ReadCGALImage(PAMTK_TEST_DATA_DIR "/images/liver.inr.gz");
  MesherOptions options;
  options.DefaultCellSize = 6.0;
  options.FacetSize = 4.0;
  options.FacetDistance = 1.0;
  options.Seeds = Seeding::Components;
  const TetMesh mesh = MeshLabelImage(image, options);
  const auto voxels = VoxelVolumes(image);
  const auto meshed = MeshVolumes(mesh);
  const double voxel = image.Spacing[0] * image.Spacing[1] * image.Spacing[2];
  std::cout << "measured: liver seeded per component " << mesh.Tets.size() << " tets\n";
  for (const auto& [label, volume] : voxels)
  {
    ASSERT_TRUE(meshed.count(label)) << "label " << label << " not meshed";
    std::cout << "  label " << label << ": " << volume << " mm^3, mesh " << meshed.at(label)
              << " mm^3\n";
    if (volume >= 1000.0 * voxel)
    {
      EXPECT_NEAR(meshed.at(label), volume, 0.03 * volume) << "label " << label;
    }
  }
}

TEST(LabelImageMesher, SeedingFromTheDomainMeshes)
{
  // No image seeding: the domain's random rays; before, refine_mesh_3 got no points at all and
  // the mesh was empty.
  // Criteria fine enough for the ball (r 8) to keep its volume (at the defaults, 4 and 1 voxels,
  // it loses 12-15% whatever the seeding).
  const LabelImage image = BallInBox(32, 1.0);
  MesherOptions options;
  options.FacetSize = 2.0;
  options.FacetDistance = 0.5;
  options.DefaultCellSize = 3.0;
  options.Seeds = Seeding::Domain;
  const TetMesh mesh = MeshLabelImage(image, options);
  ASSERT_FALSE(mesh.Tets.empty());
  const auto voxels = VoxelVolumes(image);
  const auto meshed = MeshVolumes(mesh);
  for (const auto& [label, volume] : voxels)
  {
    ASSERT_TRUE(meshed.count(label)) << "label " << label;
    EXPECT_NEAR(meshed.at(label), volume, 0.05 * volume) << "label " << label;
  }
}

TEST(LabelImageMesher, SameSeedSameMesh)
{
  const LabelImage image = BallInBox(24, 1.0);
  MesherOptions options;
  const TetMesh a = MeshLabelImage(image, options), b = MeshLabelImage(image, options);
  ASSERT_EQ(a.Tets.size(), b.Tets.size());
  EXPECT_EQ(a.Points, b.Points);
  EXPECT_EQ(a.Materials, b.Materials);
}

TEST(LabelImageMesher, PerMaterialCellSize)
{
  const LabelImage image = BallInBox(32, 1.0);
  MesherOptions options;
  options.DefaultCellSize = 8.0;
  const TetMesh coarse = MeshLabelImage(image, options);
  options.CellSizes[2] = 1.5;
  const TetMesh fine = MeshLabelImage(image, options);
  auto count = [](const TetMesh& m, int label)
  { return std::count(m.Materials.begin(), m.Materials.end(), label); };
  std::cout << "measured: ball tets " << count(coarse, 2) << " at size 8, " << count(fine, 2)
            << " at size 1.5; box tets " << count(coarse, 1) << ", " << count(fine, 1) << "\n";
  EXPECT_GT(count(fine, 2), 4 * count(coarse, 2));
  const auto voxels = VoxelVolumes(image);
  const auto meshed = MeshVolumes(fine);
  for (const auto& [label, volume] : voxels)
    EXPECT_NEAR(meshed.at(label), volume, 0.05 * volume) << "label " << label;
}

TEST(LabelImageMesher, BadInputIsAnError)
{
  LabelImage empty;
  EXPECT_THROW(MeshLabelImage(empty, {}), std::invalid_argument);
  LabelImage background = BallInBox(8, 1.0);
  std::fill(background.Labels.begin(), background.Labels.end(), 0);
  EXPECT_THROW(MeshLabelImage(background, {}), std::invalid_argument);
  LabelImage ball = BallInBox(8, 1.0);
  MesherOptions bad;
  bad.CellSizes[2] = -1.0;
  EXPECT_THROW(MeshLabelImage(ball, bad), std::invalid_argument);
  bad.CellSizes.clear();
  bad.FacetDistances[1] = 0.0;
  EXPECT_THROW(MeshLabelImage(ball, bad), std::invalid_argument);
  bad.FacetDistances.clear();
  bad.LabelWeightSigma = -1.0;
  EXPECT_THROW(MeshLabelImage(ball, bad), std::invalid_argument);
  LabelImage single = BallInBox(8, 1.0);
  std::fill(single.Labels.begin(), single.Labels.end(), 3);
  EXPECT_THROW(MeshLabelImage(single, {}), std::invalid_argument);
  ball.Spacing[1] = 0.0;
  EXPECT_THROW(MeshLabelImage(ball, {}), std::invalid_argument);
  EXPECT_THROW(ReadCGALImage("/nonexistent.inr"), std::invalid_argument);
}

TEST(LabelImageMesher, PerMaterialFacetSizeRefinesOnlyThatSurface)
{
  const LabelImage image = BallInBox(32, 1.0);
  MesherOptions options;
  const auto coarse = LabelSurfaces(MeshLabelImage(image, options));
  options.FacetSizes[2] = 1.5;
  options.FacetDistances[2] = 0.25;
  const TetMesh fineMesh = MeshLabelImage(image, options);
  const auto fine = LabelSurfaces(fineMesh);
  std::cout << "measured: ball surface " << coarse.at(2).size() << " -> " << fine.at(2).size()
            << " faces; box surface (outer + ball) " << coarse.at(1).size() << " -> "
            << fine.at(1).size() << "\n";
  EXPECT_GT(fine.at(2).size(), 3 * coarse.at(2).size());
  // The box's outer faces (label 1 only, not shared with the ball) keep the default size.
  const double outer = double(coarse.at(1).size() - coarse.at(2).size());
  const double outerFine = double(fine.at(1).size() - fine.at(2).size());
  EXPECT_NEAR(outerFine, outer, 0.25 * outer);
  const auto voxels = VoxelVolumes(image);
  const auto meshed = MeshVolumes(fineMesh);
  EXPECT_NEAR(meshed.at(2), voxels.at(2), 0.03 * voxels.at(2));
}

TEST(LabelImageMesher, RefinementSphereRefinesTheSurfaceOnlyInside)
{
  // The box's outer surface (label 1 against the background) in a sphere of radius 6 around the
  // centre of its top face: faces there become small, the rest keeps the default size.
  const LabelImage image = BallInBox(32, 1.0);
  MesherOptions options;
  options.Perturb = options.Exude = false; // the surface is what counts here
  const std::array<double, 3> centre{ 15.5, 15.5, 28.5 };
  const auto faceSizes = [&](const TetMesh& mesh)
  {
    double inside = 0.0, outside = 0.0;
    int nInside = 0, nOutside = 0;
    const auto surfaces = LabelSurfaces(mesh);
    for (const auto& f : surfaces.at(1))
    {
      std::array<double, 3> c{ 0.0, 0.0, 0.0 };
      for (int v : f)
        for (int d = 0; d < 3; ++d)
          c[d] += mesh.Points[v][d] / 3.0;
      const double a = std::sqrt(TriangleAreaSquared(mesh, f));
      const double r = std::hypot(c[0] - centre[0], c[1] - centre[1], c[2] - centre[2]);
      if (r < 5.0)
        inside += a, ++nInside;
      else if (r > 9.0)
        outside += a, ++nOutside;
    }
    return std::array<double, 2>{ inside / nInside, outside / nOutside };
  };
  const auto coarse = faceSizes(MeshLabelImage(image, options));
  options.RefinementSpheres.push_back({ centre, 6.0, 1.0 });
  const auto fine = faceSizes(MeshLabelImage(image, options));
  std::cout << "measured: mean face area in the sphere " << coarse[0] << " -> " << fine[0]
            << ", outside " << coarse[1] << " -> " << fine[1] << "\n";
  EXPECT_LT(fine[0], 0.25 * coarse[0]);
  EXPECT_NEAR(fine[1], coarse[1], 0.25 * coarse[1]);
  options.RefinementSpheres[0].Size = 0.0;
  EXPECT_THROW(MeshLabelImage(image, options), std::invalid_argument);
}

TEST(LabelImageMesher, LabelWeightsSmoothTheStaircase)
{
  // A ball of radius 8 voxels: without weights its surface follows the voxel staircase, with
  // CGAL's label weights (Gaussian sigma = 1 voxel) it is round: the spread of the surface
  // vertices' distance to the centre shrinks.
  const int n = 24;
  LabelImage image;
  image.Dimensions = { n, n, n };
  image.Labels.assign(std::size_t(n) * n * n, 0);
  const double c = 0.5 * (n - 1) + 0.3, r = 8.0; // off-centre so the staircase is irregular
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        image.Labels[image.Index(i, j, k)] =
          (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c) <= r * r ? 1 : 0;
  // Roundness: the RMS angle [deg] between the surface faces' normals and the radial direction
  // (a staircase has axis-aligned faces), and the mean distance of the face centres from c.
  auto roundness = [&](const TetMesh& mesh)
  {
    const auto surfaces = LabelSurfaces(mesh);
    double angle2 = 0.0, radius = 0.0;
    for (const auto& f : surfaces.at(1))
    {
      const auto &p = mesh.Points[f[0]], &q = mesh.Points[f[1]], &w = mesh.Points[f[2]];
      double u[3], v[3], m[3], nrm[3];
      for (int i = 0; i < 3; ++i)
      {
        u[i] = q[i] - p[i];
        v[i] = w[i] - p[i];
        m[i] = (p[i] + q[i] + w[i]) / 3.0 - c;
      }
      nrm[0] = u[1] * v[2] - u[2] * v[1];
      nrm[1] = u[2] * v[0] - u[0] * v[2];
      nrm[2] = u[0] * v[1] - u[1] * v[0];
      const double ln = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      const double lm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      const double cosine = std::abs(nrm[0] * m[0] + nrm[1] * m[1] + nrm[2] * m[2]) / (ln * lm);
      const double a = std::acos(std::min(1.0, cosine)) * 180.0 / M_PI;
      angle2 += a * a;
      radius += lm;
    }
    const double n = double(surfaces.at(1).size());
    return std::array<double, 2>{ radius / n, std::sqrt(angle2 / n) };
  };
  MesherOptions options;
  options.FacetSize = 1.5;
  options.FacetDistance = 0.2;
  options.Perturb = options.Exude = false; // the surfaces are compared, not the slivers
  auto start = std::chrono::steady_clock::now();
  const auto plain = roundness(MeshLabelImage(image, options));
  const double plainSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  options.LabelWeightSigma = 1.0;
  start = std::chrono::steady_clock::now();
  const TetMesh weighted = MeshLabelImage(image, options);
  const double weightedSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto smooth = roundness(weighted);
  std::cout << "measured: ball surface radius " << plain[0] << ", normals " << plain[1]
            << " deg RMS off radial without weights (" << plainSeconds << " s); " << smooth[0]
            << ", " << smooth[1] << " deg with (" << weightedSeconds << " s)\n";
  // Measured 19.3 -> 14.5 deg (sigma 0.5: 17.2, 2: 14.1).
  EXPECT_LT(smooth[1], 0.85 * plain[1]);
  EXPECT_NEAR(smooth[0], r, 0.5);
  for (std::size_t t = 0; t < weighted.Tets.size(); ++t)
    ASSERT_GT(TetVolume(weighted, t), 0.0);
}

TEST(LabelImageMesher, BoxEdgeProtection)
{
  // Two labels filling the image, meeting on the plane x = n / 2 - 1/2: the plane crosses the box
  // faces in four lines; protected, those lines are sampled by mesh vertices. (n = 16: a CI-sized
  // image that the sanitizer pass runs too.)
  const int n = 16;
  const double interface = 0.5 * n - 0.5, side = n - 1.0;
  LabelImage image;
  image.Dimensions = { n, n, n };
  image.Labels.assign(std::size_t(n) * n * n, 0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        image.Labels[image.Index(i, j, k)] = i < n / 2 ? 1 : 2;
  auto onLines = [&](const TetMesh& mesh)
  {
    int count = 0;
    for (const auto& p : mesh.Points)
    {
      const bool onInterface = std::abs(p[0] - interface) < 1e-6;
      const bool onY = std::abs(p[1]) < 1e-6 || std::abs(p[1] - (n - 1)) < 1e-6;
      const bool onZ = std::abs(p[2]) < 1e-6 || std::abs(p[2] - (n - 1)) < 1e-6;
      count += onInterface && (onY || onZ);
    }
    return count;
  };
  MesherOptions options;
  const TetMesh plain = MeshLabelImage(image, options);
  const auto plainVolumes = MeshVolumes(plain);
  options.ProtectBoxEdges = true;
  options.FeatureEdgeSize = 2.0;
  const TetMesh protectedMesh = MeshLabelImage(image, options);
  std::cout << "measured: vertices on the 4 interface-box lines: " << onLines(plain)
            << " unprotected, " << onLines(protectedMesh) << " protected\n";
  // Four lines of n - 1 voxels sampled at most 2 apart: at least 4 x (n / 2) vertices.
  EXPECT_GE(onLines(protectedMesh), 4 * (n / 2));
  const auto meshed = MeshVolumes(protectedMesh);
  // The domain is the box of voxel centres, [0, n - 1]^3: each half is (n - 1)^3 / 2.
  const double half = 0.5 * side * side * side;
  for (int label : { 1, 2 })
  {
    std::cout << "  label " << label << ": " << meshed.at(label) << " mm^3 protected, "
              << plainVolumes.at(label) << " unprotected (box half " << half << ")\n";
    EXPECT_NEAR(meshed.at(label), half, 0.005 * half);
  }
  for (std::size_t t = 0; t < protectedMesh.Tets.size(); ++t)
    ASSERT_GT(TetVolume(protectedMesh, t), 0.0);
}

TEST(LabelImageMesher, ParallelMeshIsValid)
{
  const LabelImage image = BallInBox(32, 1.0);
  MesherOptions options;
  options.CellSizes[2] = 1.5;
  options.Parallel = true;
  // No exuder in parallel mode (CGAL 5.5's can fail to end): its stage is never reported; the
  // sequential mesher runs it.
  std::set<std::string> stages;
  const auto record = [&](double, const char* stage) { stages.insert(stage); };
  const TetMesh mesh = MeshLabelImage(image, options, record);
  EXPECT_EQ(stages.count("exude"), 0u);
  EXPECT_EQ(stages.count("perturb"), 1u);
  stages.clear();
  options.Parallel = false;
  MeshLabelImage(image, options, record);
  EXPECT_EQ(stages.count("exude"), 1u);
  const auto voxels = VoxelVolumes(image);
  const auto meshed = MeshVolumes(mesh);
  std::cout << "measured: parallel mesh " << mesh.Tets.size() << " tets\n";
  for (const auto& [label, volume] : voxels)
    EXPECT_NEAR(meshed.at(label), volume, 0.05 * volume) << "label " << label;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    ASSERT_GT(TetVolume(mesh, t), 0.0);
}

TEST(LabelImageMesher, SameSeedSameMeshUnderLoad)
{
  // No wall-clock limit by default: perturb and exude stop on their own criteria, so the mesh
  // does not depend on how fast the machine is at that moment (a 30 s limit made the liver's
  // smallest dihedral 9.53 deg on a loaded machine, 10+ otherwise).
  const MesherOptions defaults;
  EXPECT_EQ(defaults.OptimizerTimeLimit, 0.0);
  const LabelImage image = BallInBox(40, 1.0);
  MesherOptions options;
  options.DefaultCellSize = 3.0;
  options.FacetSize = 2.0;
  options.FacetDistance = 0.5;
  const TetMesh quiet = MeshLabelImage(image, options);
  // The second run with every core busy in spinning threads.
  std::atomic<bool> stop{ false };
  std::vector<std::thread> load;
  for (unsigned k = 0; k < std::max(2u, std::thread::hardware_concurrency()); ++k)
    load.emplace_back(
      [&stop]
      {
        volatile double x = 1.0;
        while (!stop.load(std::memory_order_relaxed))
          x = x * 1.0000001 + 1e-9;
      });
  const TetMesh loaded = MeshLabelImage(image, options);
  stop = true;
  for (auto& t : load)
    t.join();
  ASSERT_GT(quiet.Tets.size(), 1000u);
  EXPECT_EQ(quiet.Points, loaded.Points);
  EXPECT_EQ(quiet.Tets, loaded.Tets);
  EXPECT_EQ(quiet.Materials, loaded.Materials);
}
