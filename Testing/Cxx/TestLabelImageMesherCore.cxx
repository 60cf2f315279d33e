// Known answers of the labeled-image tetrahedral mesher (CGAL Mesh_3): CGAL's real liver
// segmentation and synthetic images, volumes per material against the voxel volumes.
#include "LabelImageMesher.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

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
      EXPECT_LE(std::abs(error), 0.03) << "label " << label;
  }
  // Every vertex is used by a tet (numbered in order of first use).
  std::vector<bool> used(mesh.Points.size(), false);
  for (const auto& t : mesh.Tets)
    for (int v : t)
      used[v] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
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
  ball.Spacing[1] = 0.0;
  EXPECT_THROW(MeshLabelImage(ball, {}), std::invalid_argument);
  EXPECT_THROW(ReadCGALImage("/nonexistent.inr"), std::invalid_argument);
}
