// The quality report's core: per-tet measures against closed forms, per-material counts at the
// thresholds, histograms, and the conformity check on meshes built to break it.
#include "MeshQuality.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pamtk::meshing;
using pamtk::TetMesh;

namespace
{
/// Two tets sharing the face (0, 1, 2): apexes above and below.
TetMesh TwoTets(int materialA, int materialB)
{
  TetMesh m;
  m.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.3, 0.3, -1 } };
  m.Tets = { { 0, 1, 2, 3 }, { 0, 2, 1, 4 } };
  m.Materials = { materialA, materialB };
  return m;
}

/// A sliver: the four points nearly on a plane, spread as a square (dihedral angles near 0 and
/// 180 deg).
TetMesh Sliver(double height)
{
  TetMesh m;
  m.Points = { { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, height }, { 0, 1, height } };
  m.Tets = { { 0, 1, 2, 3 } };
  if (MeasureTetQuality(m, 0).Volume < 0.0)
    std::swap(m.Tets[0][2], m.Tets[0][3]);
  m.Materials = { 7 };
  return m;
}
}

TEST(MeshQualityCore, RegularTetAndCorner)
{
  TetMesh m;
  m.Points = { { 1, 1, 1 }, { -1, 1, -1 }, { 1, -1, -1 }, { -1, -1, 1 } };
  m.Tets = { { 0, 1, 2, 3 } };
  if (TetVolume(m, 0) < 0.0)
    std::swap(m.Tets[0][2], m.Tets[0][3]);
  const TetQuality q = MeasureTetQuality(m, 0);
  EXPECT_NEAR(q.MinDihedral, std::acos(1.0 / 3.0) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(q.MaxDihedral, q.MinDihedral, 1e-9);
  EXPECT_NEAR(q.RadiusRatio, 1.0, 1e-12);
  EXPECT_NEAR(q.Volume, 8.0 / 3.0, 1e-12); // the cube of side 2 less four corners of 4/3
  const TetMesh two = TwoTets(1, 1);
  const TetQuality corner = MeasureTetQuality(two, 0);
  EXPECT_NEAR(corner.MinDihedral, std::acos(1.0 / std::sqrt(3.0)) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(corner.MaxDihedral, 90.0, 1e-9);
  EXPECT_NEAR(corner.RadiusRatio, std::sqrt(3.0) / 2.0 * (3.0 + std::sqrt(3.0)) / 3.0, 1e-12);
}

TEST(MeshQualityCore, SliverCountsAtTheThresholds)
{
  // Height h over a unit square's diagonals: the dihedral angle at the two diagonals is
  // 180 - 2 atan(h / (sqrt 2 / 2) ...); measured against the thresholds rather than a formula:
  // the smallest angle falls with h and the largest rises, and the radius ratio grows as 1 / h.
  const TetQuality thin = MeasureTetQuality(Sliver(0.01), 0);
  const TetQuality thick = MeasureTetQuality(Sliver(0.2), 0);
  EXPECT_LT(thin.MinDihedral, 5.0);
  EXPECT_GT(thin.MaxDihedral, 165.0);
  EXPECT_GT(thin.RadiusRatio, 10.0 * thick.RadiusRatio);
  const QualityReport report = ReportQuality(Sliver(0.01), 10.0);
  ASSERT_EQ(report.Materials.size(), 1u);
  const MaterialQuality& s = report.Materials[0];
  EXPECT_EQ(s.Material, 7);
  EXPECT_EQ(s.Tets, 1);
  EXPECT_EQ(s.UnderSmall[0] + s.UnderSmall[1] + s.UnderSmall[2], 3); // under 5, 10 and 15
  EXPECT_EQ(s.OverLarge, 1);
  EXPECT_EQ(report.AllHistogram.Smallest.size(), 18u);
  EXPECT_EQ(report.AllHistogram.Smallest[0], 1);
  EXPECT_EQ(report.AllHistogram.Largest[17], 1);
  EXPECT_EQ(report.All.Material, -1);
  EXPECT_THROW(ReportQuality(Sliver(0.01), 0.0), std::invalid_argument);
}

TEST(MeshQualityCore, InvertedAndPerMaterial)
{
  TetMesh m = TwoTets(2, 5);
  std::swap(m.Tets[1][0], m.Tets[1][1]); // inverted
  const QualityReport report = ReportQuality(m);
  ASSERT_EQ(report.Materials.size(), 2u);
  EXPECT_EQ(report.Materials[0].Material, 2);
  EXPECT_EQ(report.Materials[0].Inverted, 0);
  EXPECT_EQ(report.Materials[1].Inverted, 1);
  EXPECT_NEAR(report.Materials[0].Volume, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(report.All.Volume, 0.0, 1e-12); // +1/6 - 1/6
  m.Tets[1][3] = 9;
  EXPECT_THROW(ReportQuality(m), std::invalid_argument);
}

TEST(MeshQualityCore, ConformityOfSharedFacesAndInterfaces)
{
  const Conformity same = CheckConformity(TwoTets(1, 1));
  EXPECT_EQ(same.BoundaryFaces, 6);
  EXPECT_EQ(same.InteriorFaces, 1);
  EXPECT_EQ(same.InterfaceFaces, 0);
  EXPECT_TRUE(same.Conformal());
  EXPECT_EQ(same.HangingVertices, 0);
  EXPECT_EQ(CheckConformity(TwoTets(1, 2)).InterfaceFaces, 1);

  // A third tet on the shared face: that face is in three tets.
  TetMesh three = TwoTets(1, 1);
  three.Points.push_back({ -0.2, -0.2, 0.5 });
  three.Tets.push_back({ 0, 1, 2, 5 });
  three.Materials.push_back(1);
  const Conformity over = CheckConformity(three);
  EXPECT_EQ(over.OverSharedFaces, 1);
  EXPECT_FALSE(over.Conformal());

  TetMesh duplicate = TwoTets(1, 1);
  duplicate.Tets.push_back({ 0, 1, 3, 2 });
  duplicate.Materials.push_back(1);
  EXPECT_EQ(CheckConformity(duplicate).DuplicateTets, 1);

  // A hanging node: below the face (0, 1, 2) two tets split it at the midpoint 5 of edge
  // (1, 2); above it, one tet holds the whole face.
  TetMesh hanging;
  hanging.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.3, 0.3, -1 },
    { 0.5, 0.5, 0 } };
  hanging.Tets = { { 0, 1, 2, 3 }, { 0, 5, 1, 4 }, { 0, 2, 5, 4 } };
  const Conformity t = CheckConformity(hanging);
  EXPECT_EQ(t.InteriorFaces, 1);     // only (0, 5, 4) between the two lower tets
  EXPECT_EQ(t.OpenBoundaryEdges, 0); // the faces still close: only geometry sees it
  EXPECT_EQ(t.HangingVertices, 1);
  EXPECT_FALSE(t.Conformal());
}
