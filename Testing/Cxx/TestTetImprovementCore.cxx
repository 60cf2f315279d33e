// Sliver removal (TetImprovement): each operation on a mesh built for it, with its known
// result, and the whole step on Mesh_3 meshes: materials' volumes, interfaces, conformity.
#include "LabelImageMesher.h"
#include "MeshQuality.h"
#include "TetImprovement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace pamtk::meshing;
using pamtk::TetMesh;

namespace
{
double Worst(const TetMesh& m)
{
  double q = 180.0;
  for (const auto& t : m.Tets)
    q = std::min(q,
      TetShapeQuality(m.Points[std::size_t(t[0])], m.Points[std::size_t(t[1])],
        m.Points[std::size_t(t[2])], m.Points[std::size_t(t[3])]));
  return q;
}

double Volume(const TetMesh& m, int material = -1)
{
  double v = 0.0;
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
    if (material < 0 || m.Materials[t] == material)
      v += TetVolume(m, t);
  return v;
}

void Orient(TetMesh& m)
{
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
    if (TetVolume(m, t) < 0.0)
      std::swap(m.Tets[t][2], m.Tets[t][3]);
}

/// The faces between two materials and on the boundary, as sorted triples with the materials.
std::set<std::array<int, 5>> Surfaces(const TetMesh& m)
{
  std::map<std::array<int, 3>, std::vector<int>> faces;
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> f;
      for (int i = 0, k = 0; i < 4; ++i)
        if (i != skip)
          f[std::size_t(k++)] = m.Tets[t][std::size_t(i)];
      std::sort(f.begin(), f.end());
      faces[f].push_back(m.Materials[t]);
    }
  std::set<std::array<int, 5>> out;
  for (auto& [f, materials] : faces)
  {
    std::sort(materials.begin(), materials.end());
    if (materials.size() == 1)
      out.insert({ f[0], f[1], f[2], -1, materials[0] });
    else if (materials[0] != materials[1])
      out.insert({ f[0], f[1], f[2], materials[0], materials[1] });
  }
  return out;
}
}

TEST(TetImprovementCore, TwoFlatTetsBecomeThree)
{
  // A triangle of circumradius 1 with apexes 0.1 above and below its centre: two flat tets
  // (dihedral 11.3 deg at the triangle's edges), which the 2-3 flip makes three around the
  // apexes' edge (22.6 deg there).
  TetMesh m;
  m.Points = { { 1, 0, 0 }, { -0.5, std::sqrt(0.75), 0 }, { -0.5, -std::sqrt(0.75), 0 },
    { 0, 0, 0.1 }, { 0, 0, -0.1 } };
  m.Tets = { { 0, 1, 2, 3 }, { 0, 1, 2, 4 } };
  m.Materials = { 3, 3 };
  Orient(m);
  const double before = Worst(m), volume = Volume(m);
  EXPECT_NEAR(before, std::atan(0.1 / 0.5) * 180.0 / M_PI, 1e-9);
  const ImprovementResult r = ImproveTetMesh(m);
  EXPECT_EQ(r.FaceFlips, 1);
  ASSERT_EQ(m.Tets.size(), 3u);
  EXPECT_NEAR(Worst(m), 2.0 * std::atan(0.1 / 0.5) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(Volume(m), volume, 1e-12);
  EXPECT_TRUE(CheckConformity(m).Conformal());
  EXPECT_EQ(m.Materials, (std::vector<int>{ 3, 3, 3 }));
  // Of two materials the face between them is an interface: nothing changes.
  TetMesh two = m;
  two.Tets = { { 0, 1, 2, 3 }, { 0, 1, 2, 4 } };
  two.Materials = { 3, 4 };
  Orient(two);
  EXPECT_EQ(ImproveTetMesh(two).FaceFlips, 0);
  EXPECT_EQ(two.Tets.size(), 2u);
}

TEST(TetImprovementCore, EdgeRemovalOfALongEdge)
{
  // Three tets around the edge (0, 0, -2) - (0, 0, 2) with a ring of radius 1: needles whose
  // dihedral angle at the ring's edges is 2 atan(2 / 0.5) = 152 deg; the 3-2 flip leaves two
  // tall tets over the ring's triangle.
  TetMesh m;
  m.Points = { { 0, 0, -2 }, { 0, 0, 2 }, { 1, 0, 0 }, { -0.5, std::sqrt(0.75), 0 },
    { -0.5, -std::sqrt(0.75), 0 } };
  m.Tets = { { 0, 1, 2, 3 }, { 0, 1, 3, 4 }, { 0, 1, 4, 2 } };
  m.Materials = { 1, 1, 1 };
  Orient(m);
  const double before = Worst(m), volume = Volume(m);
  EXPECT_NEAR(before, 180.0 - 2.0 * std::atan(2.0 / 0.5) * 180.0 / M_PI, 1e-9);
  ImprovementOptions options;
  options.TargetAngle = 40.0;
  const ImprovementResult r = ImproveTetMesh(m, options);
  EXPECT_EQ(r.EdgeRemovals, 1);
  ASSERT_EQ(m.Tets.size(), 2u);
  EXPECT_GT(Worst(m), before + 10.0);
  EXPECT_NEAR(Volume(m), volume, 1e-12);
  EXPECT_TRUE(CheckConformity(m).Conformal());
  EXPECT_EQ(r.WorstBefore, before);
}

TEST(TetImprovementCore, SmoothingCentresAFreeVertex)
{
  // An octahedron around a free vertex pushed 0.8 of the way to a corner: the vertex goes back
  // near the centre; the boundary's six vertices stay.
  TetMesh m;
  m.Points = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 },
    { 0.8, 0.0, 0.05 } };
  const int ring[4] = { 2, 0, 3, 1 };
  for (int pole : { 4, 5 })
    for (int i = 0; i < 4; ++i)
      m.Tets.push_back({ 6, ring[i], ring[(i + 1) % 4], pole });
  m.Materials.assign(m.Tets.size(), 2);
  Orient(m);
  const auto boundary = std::vector<pamtk::Vec3>(m.Points.begin(), m.Points.begin() + 6);
  const double before = Worst(m), volume = Volume(m);
  ImprovementOptions options;
  options.TargetAngle = 50.0;
  options.EdgeRemoval = options.FaceFlips = options.EdgeSplits = false;
  const ImprovementResult r = ImproveTetMesh(m, options);
  EXPECT_GT(r.SmoothedVertices, 0);
  EXPECT_GT(Worst(m), before + 20.0);
  EXPECT_LT(pamtk::Norm(m.Points[6]), 0.2);
  EXPECT_EQ(std::vector<pamtk::Vec3>(m.Points.begin(), m.Points.begin() + 6), boundary);
  EXPECT_NEAR(Volume(m), volume, 1e-12);
}

TEST(TetImprovementCore, MeshThreeMeshKeepsItsInterfacesAndVolumes)
{
  // A ball in a box, meshed coarsely without the optimizers: many slivers.
  LabelImage image;
  const int n = 24;
  image.Dimensions = { n, n, n };
  image.Spacing = { 1.0, 1.0, 1.0 };
  image.Labels.assign(std::size_t(n) * n * n, 0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double d2 =
          (i - 11.5) * (i - 11.5) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5);
        const bool box = i >= 2 && j >= 2 && k >= 2 && i < n - 2 && j < n - 2 && k < n - 2;
        image.Labels[image.Index(i, j, k)] = d2 <= 36.0 ? 2 : box ? 1 : 0;
      }
  MesherOptions options;
  options.Perturb = options.Exude = options.Improve = false;
  options.DefaultCellSize = 4.0;
  const TetMesh mesh = MeshLabelImage(image, options);
  const QualityReport before = ReportQuality(mesh);
  ASSERT_GT(before.All.UnderSmall[2], 50); // tets under 15 deg to work on

  // Interfaces kept exactly: no surface flips.
  TetMesh kept = mesh;
  ImprovementOptions fixedSurfaces;
  fixedSurfaces.MaximumSurfaceBend = 0.0;
  const ImprovementResult r = ImproveTetMesh(kept, fixedSurfaces);
  EXPECT_GT(r.EdgeRemovals, 0);
  EXPECT_EQ(r.SurfaceEdgeFlips, 0);
  EXPECT_TRUE(CheckConformity(kept).Conformal());
  EXPECT_EQ(Surfaces(kept), Surfaces(mesh));
  for (int material : { 1, 2 })
    EXPECT_NEAR(Volume(kept, material), Volume(mesh, material), 1e-9 * Volume(mesh));
  const QualityReport after = ReportQuality(kept);
  EXPECT_EQ(after.All.Inverted, 0);
  EXPECT_GE(after.All.MinDihedral, before.All.MinDihedral - 1e-9);
  EXPECT_LT(after.All.UnderSmall[2], before.All.UnderSmall[2] / 4);
  std::cout << "measured: tets under 15 deg " << before.All.UnderSmall[2] << " -> "
            << after.All.UnderSmall[2] << ", smallest dihedral " << before.All.MinDihedral << " -> "
            << after.All.MinDihedral << " deg\n";

  // With surface flips (the default): the surfaces move by slivers' thickness only.
  TetMesh flipped = mesh;
  const ImprovementResult f = ImproveTetMesh(flipped);
  EXPECT_TRUE(CheckConformity(flipped).Conformal());
  for (int material : { 1, 2 })
    EXPECT_NEAR(Volume(flipped, material), Volume(mesh, material), 2e-3 * Volume(mesh, material));
  EXPECT_LE(f.BadAfter, r.BadAfter);
  // The points: only added (edge splits), the input's first.
  ASSERT_GE(flipped.Points.size(), mesh.Points.size());
}

namespace
{
/// A box of n x n x n unit cubes from (0, 0, -n/2), each split into the 6 tets of Kuhn's
/// subdivision (conformal across cubes); material 1 under z = 0, 2 above.
TetMesh KuhnBox(int n, bool threeMaterials = false)
{
  TetMesh m;
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.Points.push_back({ double(i), double(j), double(k - n / 2) });
  const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& order : axes)
        {
          std::array<int, 3> at{ i, j, k };
          std::array<int, 4> tet;
          tet[0] = id(i, j, k);
          for (int step = 0; step < 3; ++step)
          {
            ++at[std::size_t(order[step])];
            tet[std::size_t(step + 1)] = id(at[0], at[1], at[2]);
          }
          m.Tets.push_back(tet);
          m.Materials.push_back(k < n / 2 ? 1 : threeMaterials && i >= n / 2 ? 3 : 2);
        }
  Orient(m);
  return m;
}
}

TEST(TetImprovementCore, SurfaceVerticesSlideAlongTheirSurface)
{
  // A vertex of the flat interface z = 0 and one of the flat boundary x = 0 pushed along their
  // surfaces: sliding brings their tets back up, the interface stays at z = 0 and the
  // boundary at x = 0 (to rounding), and both materials keep their volumes.
  TetMesh m = KuhnBox(4);
  const int onInterface = (2 * 5 + 2) * 5 + 2, onBoundary = (3 * 5 + 2) * 5 + 0;
  ASSERT_EQ(m.Points[std::size_t(onInterface)], (pamtk::Vec3{ 2.0, 2.0, 0.0 }));
  ASSERT_EQ(m.Points[std::size_t(onBoundary)], (pamtk::Vec3{ 0.0, 2.0, 1.0 }));
  m.Points[std::size_t(onInterface)] = { 2.7, 2.6, 0.0 };
  m.Points[std::size_t(onBoundary)] = { 0.0, 2.7, 1.6 };
  const double v1 = Volume(m, 1), v2 = Volume(m, 2), before = Worst(m);
  ImprovementOptions options;
  options.TargetAngle = 30.0;
  options.EdgeRemoval = options.FaceFlips = options.EdgeSplits = false;
  options.NeighbourhoodMargin = 0.0;
  TetMesh fixed = m;
  options.SurfaceSmoothing = false;
  ImproveTetMesh(fixed, options);
  EXPECT_EQ(fixed.Points[std::size_t(onInterface)], m.Points[std::size_t(onInterface)]);
  EXPECT_EQ(fixed.Points[std::size_t(onBoundary)], m.Points[std::size_t(onBoundary)]);

  options.SurfaceSmoothing = true;
  const ImprovementResult r = ImproveTetMesh(m, options);
  EXPECT_GT(r.SmoothedVertices, 0);
  EXPECT_GT(Worst(m), before + 10.0);
  const pamtk::Vec3& p = m.Points[std::size_t(onInterface)];
  EXPECT_LT(std::hypot(p[0] - 2.0, p[1] - 2.0), 0.3);
  const pamtk::Vec3& q = m.Points[std::size_t(onBoundary)];
  EXPECT_LT(std::hypot(q[1] - 2.0, q[2] - 1.0), 0.3);
  for (const auto& [f0, f1, f2, a, b] : Surfaces(m))
    for (int v : { f0, f1, f2 })
    {
      const pamtk::Vec3& x = m.Points[std::size_t(v)];
      if (a == 1 && b == 2)
      {
        EXPECT_NEAR(x[2], 0.0, 1e-12);
      }
      else if (x[0] < 0.5 && std::abs(x[1] - 2.0) < 1.0 && std::abs(x[2] - 1.0) < 1.0)
      {
        EXPECT_NEAR(x[0], 0.0, 1e-12); // the boundary x = 0 around the pushed vertex
      }
    }
  std::cout << "measured: worst quality " << before << " -> " << Worst(m) << " deg; vertices at ("
            << p[0] << ", " << p[1] << ") and (" << q[1] << ", " << q[2] << ")\n";
  EXPECT_NEAR(Volume(m, 1), v1, 1e-12);
  EXPECT_NEAR(Volume(m, 2), v2, 1e-12);
  EXPECT_TRUE(CheckConformity(m).Conformal());

  // A vertex where the surface bends by more than MaximumSurfaceBend (the box's edge) stays.
  TetMesh corner = KuhnBox(4);
  const int onEdge = (1 * 5 + 0) * 5 + 0; // (0, 0, -1): on the edge x = y = 0
  corner.Points[std::size_t(onEdge)] = { 0.0, 0.0, -1.4 };
  ImproveTetMesh(corner, options);
  EXPECT_EQ(corner.Points[std::size_t(onEdge)], (pamtk::Vec3{ 0.0, 0.0, -1.4 }));
}

TEST(TetImprovementCore, FeatureCurveVerticesSlideAlongTheirCurve)
{
  // Three materials: 1 under z = 0, 2 and 3 over it on either side of x = 2. Their feature
  // curve x = 2, z = 0 runs along y inside; where z = 0 meets the boundary x = 0, a curve of
  // two materials and the outside. A vertex of each pushed along its curve slides back along
  // it: the curves stay where they are and all three volumes are kept.
  TetMesh m = KuhnBox(4, true);
  const int inside = (2 * 5 + 2) * 5 + 2, onBoundary = (2 * 5 + 2) * 5 + 0;
  const int corner = (2 * 5 + 0) * 5 + 2; // (2, 0, 0): the curve meets the boundary y = 0
  ASSERT_EQ(m.Points[std::size_t(inside)], (pamtk::Vec3{ 2.0, 2.0, 0.0 }));
  ASSERT_EQ(m.Points[std::size_t(onBoundary)], (pamtk::Vec3{ 0.0, 2.0, 0.0 }));
  m.Points[std::size_t(inside)] = { 2.0, 2.7, 0.0 };
  m.Points[std::size_t(onBoundary)] = { 0.0, 1.3, 0.0 };
  const double v1 = Volume(m, 1), v2 = Volume(m, 2), v3 = Volume(m, 3), before = Worst(m);
  ImprovementOptions options;
  options.TargetAngle = 30.0;
  options.EdgeRemoval = options.FaceFlips = options.EdgeSplits = false;
  options.NeighbourhoodMargin = 0.0;
  options.SurfaceSmoothing = false; // the curves' vertices alone
  TetMesh kept = m;
  options.CurveSmoothing = false;
  ImproveTetMesh(kept, options);
  EXPECT_EQ(kept.Points[std::size_t(inside)], m.Points[std::size_t(inside)]);
  EXPECT_EQ(kept.Points[std::size_t(onBoundary)], m.Points[std::size_t(onBoundary)]);

  options.CurveSmoothing = true;
  const ImprovementResult r = ImproveTetMesh(m, options);
  EXPECT_GT(r.SmoothedVertices, 0);
  EXPECT_GT(Worst(m), before + 10.0);
  const pamtk::Vec3& p = m.Points[std::size_t(inside)];
  const pamtk::Vec3& q = m.Points[std::size_t(onBoundary)];
  EXPECT_NEAR(p[0], 2.0, 1e-12);
  EXPECT_NEAR(p[2], 0.0, 1e-12);
  EXPECT_NEAR(q[0], 0.0, 1e-12);
  EXPECT_NEAR(q[2], 0.0, 1e-12);
  EXPECT_LT(std::abs(p[1] - 2.0), 0.3);
  EXPECT_LT(std::abs(q[1] - 2.0), 0.3);
  std::cout << "measured: worst quality " << before << " -> " << Worst(m)
            << " deg; curve vertices at y = " << p[1] << " and " << q[1] << "\n";
  EXPECT_NEAR(Volume(m, 1), v1, 1e-12);
  EXPECT_NEAR(Volume(m, 2), v2, 1e-12);
  EXPECT_NEAR(Volume(m, 3), v3, 1e-12);
  EXPECT_TRUE(CheckConformity(m).Conformal());

  // Where the curve meets the boundary y = 0, four sheets meet: that vertex stays.
  TetMesh meeting = KuhnBox(4, true);
  meeting.Points[std::size_t(corner)] = { 2.6, 0.0, 0.0 };
  ImproveTetMesh(meeting, options);
  EXPECT_EQ(meeting.Points[std::size_t(corner)], (pamtk::Vec3{ 2.6, 0.0, 0.0 }));
}

TEST(TetImprovementCore, ACapInAFoldSplitsItsSurfaceEdge)
{
  // A cap of material 1 filling a fold of the interface bent by 27 deg (more than
  // MaximumSurfaceBend) over the long edge ab: its two faces on the interface meet at ab,
  // 167 deg at the opposite edge cd. No flip may take it and none of its vertices may move;
  // splitting ab at its midpoint halves every tet around ab (each keeps its material): the
  // interface and both volumes stay exactly, the cap's worst angle goes.
  TetMesh m;
  m.Points = { { 0.0, 0.0, 0.0 }, { 4.2, 0.0, 0.0 }, { 2.1, 1.0, 0.24 }, { 2.1, -1.0, 0.24 },
    { 2.1, 0.0, -1.5 } };
  m.Tets = { { 0, 1, 2, 3 }, { 0, 1, 2, 4 }, { 0, 1, 3, 4 } };
  m.Materials = { 1, 2, 2 };
  Orient(m);
  const auto cap = TetDihedralRange(m, 0);
  ASSERT_GT(cap[1], 165.0);
  const double v1 = Volume(m, 1), v2 = Volume(m, 2), before = Worst(m);
  ImprovementOptions options;
  options.SurfaceSmoothing = options.CurveSmoothing = false; // the split alone
  options.NeighbourhoodMargin = 0.0;
  TetMesh kept = m;
  options.MaximumSurfaceBend = 0.0; // surfaces' triangles as they are: no split of ab
  ImproveTetMesh(kept, options);
  EXPECT_EQ(kept.Tets.size(), 3u);
  EXPECT_EQ(kept.Points.size(), 5u);

  options.MaximumSurfaceBend = 20.0;
  const ImprovementResult r = ImproveTetMesh(m, options);
  EXPECT_EQ(r.EdgeSplits, 1);
  ASSERT_EQ(m.Points.size(), 6u);
  EXPECT_EQ(m.Points[5], (pamtk::Vec3{ 2.1, 0.0, 0.0 }));
  EXPECT_EQ(m.Tets.size(), 6u);
  std::cout << "measured: worst quality " << before << " -> " << Worst(m)
            << " deg; the cap's largest dihedral " << cap[1] << " deg\n";
  EXPECT_GT(Worst(m), before + 1.0); // measured 13.04 -> 14.96 deg
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
    EXPECT_LT(TetDihedralRange(m, t)[1], 165.0) << "tet " << t;
  EXPECT_NEAR(Volume(m, 1), v1, 1e-12);
  EXPECT_NEAR(Volume(m, 2), v2, 1e-12);
  EXPECT_TRUE(CheckConformity(m).Conformal());

  // A skewed cap whose worst quality is its smallest dihedral (11.5 deg, at an edge through a,
  // which the split keeps: the halves' faces there lie in the cap's): the split cannot raise
  // the worst quality, and is kept for taking the largest angle (166 deg) under 165.
  TetMesh skewed;
  skewed.Points = { { 0.0, 0.0, 0.0 }, { 4.6, 0.0, 0.0 }, { 1.7, 1.0, 0.24 }, { 2.9, -1.0, 0.24 },
    { 2.3, 0.0, -1.5 } };
  skewed.Tets = { { 0, 1, 2, 3 }, { 0, 1, 2, 4 }, { 0, 1, 3, 4 } };
  skewed.Materials = { 1, 2, 2 };
  Orient(skewed);
  const auto range = TetDihedralRange(skewed, 0);
  ASSERT_GT(range[1], 165.0);
  ASSERT_LT(range[0], 180.0 - range[1]);
  const double w1 = Volume(skewed, 1), w2 = Volume(skewed, 2), worst = Worst(skewed);
  EXPECT_EQ(ImproveTetMesh(skewed, options).EdgeSplits, 1);
  double largest = 0.0;
  for (std::size_t t = 0; t < skewed.Tets.size(); ++t)
    largest = std::max(largest, TetDihedralRange(skewed, t)[1]);
  std::cout << "measured: skewed cap " << range[0] << " - " << range[1] << " deg; after the split "
            << Worst(skewed) << " deg worst, " << largest << " deg largest\n";
  EXPECT_LT(largest, 165.0);
  EXPECT_GE(Worst(skewed), worst - 1e-9);
  EXPECT_NEAR(Volume(skewed, 1), w1, 1e-12);
  EXPECT_NEAR(Volume(skewed, 2), w2, 1e-12);
  EXPECT_TRUE(CheckConformity(skewed).Conformal());
}

TEST(TetImprovementCore, BadInputIsAnError)
{
  TetMesh m;
  m.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  m.Tets = { { 0, 2, 1, 3 } }; // inverted
  EXPECT_THROW(ImproveTetMesh(m), std::invalid_argument);
  m.Tets = { { 0, 1, 2, 7 } };
  EXPECT_THROW(ImproveTetMesh(m), std::invalid_argument);
  // A flat tet is no error: the worst quality there is, left when nothing can replace it.
  TetMesh flat = m;
  flat.Points[3] = { 0.25, 0.25, 0.0 };
  flat.Tets = { { 0, 1, 2, 3 } };
  EXPECT_NO_THROW(ImproveTetMesh(flat));
  EXPECT_EQ(flat.Tets.size(), 1u);
  m.Tets = { { 0, 1, 2, 3 } };
  m.Materials = { 1, 2 };
  EXPECT_THROW(ImproveTetMesh(m), std::invalid_argument);
  ImprovementOptions options;
  options.TargetAngle = 0.0;
  m.Materials.clear();
  EXPECT_THROW(ImproveTetMesh(m, options), std::invalid_argument);
}
