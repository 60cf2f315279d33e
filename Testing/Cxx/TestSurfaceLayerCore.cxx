// Prism layers on a mesh boundary: volume = thickness x area, conformity (every interior face
// shared by two tets, the boundary exactly the top of the last layer), no inverted tet.
#include "LabelImageMesher.h"
#include "MeshQuality.h"
#include "SurfaceLayer.h"
#include "TetImprovement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <set>

using namespace pamtk::meshing;

namespace
{
/// CGAL's mesh of an ellipsoid with semi-axes 30, 22, 16 (1 mm voxels).
TetMesh Ellipsoid()
{
  LabelImage image;
  image.Dimensions = { 70, 54, 42 };
  image.Origin = { -34.5, -26.5, -20.5 };
  image.Labels.assign(std::size_t(70) * 54 * 42, 0);
  for (int k = 0; k < 42; ++k)
    for (int j = 0; j < 54; ++j)
      for (int i = 0; i < 70; ++i)
      {
        const double x = (image.Origin[0] + i) / 30.0, y = (image.Origin[1] + j) / 22.0,
                     z = (image.Origin[2] + k) / 16.0;
        image.Labels[image.Index(i, j, k)] = x * x + y * y + z * z <= 1.0 ? 1 : 0;
      }
  MesherOptions options;
  options.FacetSize = 3.0;
  options.FacetDistance = 0.5;
  options.DefaultCellSize = 6.0;
  options.Perturb = false; // the layer test needs a valid mesh, not a sliver-free one
  options.Exude = false;
  return MeshLabelImage(image, options);
}

double Area(const TetMesh& m, const std::array<int, 3>& f)
{
  double u[3], v[3];
  for (int d = 0; d < 3; ++d)
  {
    u[d] = m.Points[f[1]][d] - m.Points[f[0]][d];
    v[d] = m.Points[f[2]][d] - m.Points[f[0]][d];
  }
  const double c[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}
}

TEST(SurfaceLayer, EllipsoidTwoLayers)
{
  const TetMesh base = Ellipsoid();
  LayerOptions options;
  options.Layers = { { 1.5, 7 }, { 0.8, 8 } }; // skin, then an electrode-like layer
  const LayerResult r = ExtrudeBoundaryLayers(base, options);
  const TetMesh& m = r.Mesh;
  ASSERT_EQ(m.Tets.size(), base.Tets.size() + 3 * 2 * r.BoundaryFaces.size());
  EXPECT_EQ(r.NonManifoldVertices, 0);

  // No inverted tet.
  double smallest = 1e300;
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
    smallest = std::min(smallest, TetVolume(m, t));
  EXPECT_GT(smallest, 0.0);

  // Conformity: faces shared by at most two tets; the boundary is the top of layer 1.
  std::map<std::array<int, 3>, int> faces;
  for (const auto& t : m.Tets)
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> f;
      int n = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip)
          f[n++] = t[i];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  std::size_t outer = 0;
  const int firstTop = int(base.Points.size() + (m.Points.size() - base.Points.size()) / 2);
  for (const auto& [f, count] : faces)
  {
    ASSERT_LE(count, 2);
    if (count == 1)
    {
      ++outer;
      for (int v : f)
        EXPECT_GE(v, firstTop) << "a boundary face off the outer layer";
    }
  }
  EXPECT_EQ(outer, r.BoundaryFaces.size());
  std::set<std::array<double, 3>> distinct(m.Points.begin(), m.Points.end());
  EXPECT_EQ(distinct.size(), m.Points.size()) << "duplicate points";

  // Volume of each layer against thickness x the mean of its inner and outer areas.
  std::vector<double> volume(2, 0.0);
  for (std::size_t t = base.Tets.size(); t < m.Tets.size(); ++t)
    volume[r.LayerOfTet[t]] += TetVolume(m, t);
  double inner = 0.0;
  for (const auto& f : r.BoundaryFaces)
    inner += Area(base, f);
  // The outer surface: the boundary faces of the layered mesh.
  double outerArea = 0.0;
  for (const auto& [f, count] : faces)
    if (count == 1)
      outerArea += Area(m, f);
  const double total = volume[0] + volume[1], thickness = 2.3;
  std::cout << "measured: ellipsoid layers " << volume[0] << " + " << volume[1]
            << " mm^3; areas inner " << inner << ", outer " << outerArea
            << " mm^2; inverted before clamp " << r.InvertedBeforeClamp << ", clamped "
            << r.ClampedVertices << "\n";
  const double expected = thickness * 0.5 * (inner + outerArea);
  EXPECT_NEAR(total, expected, 0.02 * expected);
  EXPECT_GT(volume[0], 1.5 * inner); // the surface grows outwards
  EXPECT_LT(volume[0], 1.5 * outerArea);
  // CGAL's surface follows the voxels within 0.5 mm, so it has small dents: a few vertices
  // are clamped, none on most of the surface.
  EXPECT_LT(r.ClampedVertices, int(0.05 * (m.Points.size() - base.Points.size()) / 2));
}

TEST(SurfaceLayer, BadInputIsAnError)
{
  TetMesh empty;
  LayerOptions options;
  options.Layers = { { 1.0, 2 } };
  EXPECT_THROW(ExtrudeBoundaryLayers(empty, options), std::invalid_argument);
  TetMesh one;
  one.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  one.Tets = { { 0, 1, 2, 3 } };
  one.Materials = { 1 };
  EXPECT_THROW(ExtrudeBoundaryLayers(one, LayerOptions{}), std::invalid_argument);
  options.Layers = { { -1.0, 2 } };
  EXPECT_THROW(ExtrudeBoundaryLayers(one, options), std::invalid_argument);
  // A single tet extrudes into 4 prisms of 3 positive tets each.
  options.Layers = { { 0.05, 2 } };
  const LayerResult r = ExtrudeBoundaryLayers(one, options);
  EXPECT_EQ(r.Mesh.Tets.size(), 13u);
  for (std::size_t t = 0; t < r.Mesh.Tets.size(); ++t)
    EXPECT_GT(TetVolume(r.Mesh, t), 0.0) << "tet " << t;
}

TEST(SurfaceLayer, QualityImprovementKeepsEveryTetPositive)
{
  const TetMesh base = Ellipsoid();
  // A thin layer on 3 mm facets: flat prisms, a few of them poorer than the rest.
  LayerOptions options;
  options.Layers = { { 0.4, 7 } };
  options.QualityTarget = 10.0;
  options.QualitySweeps = 0;
  const LayerResult plain = ExtrudeBoundaryLayers(base, options);
  options.QualitySweeps = 5;
  const LayerResult improved = ExtrudeBoundaryLayers(base, options);
  auto stats = [&](const LayerResult& r)
  {
    double volume = 0.0, smallestVolume = 1e300, score = 180.0;
    int poor = 0;
    for (std::size_t t = base.Tets.size(); t < r.Mesh.Tets.size(); ++t)
    {
      volume += TetVolume(r.Mesh, t);
      smallestVolume = std::min(smallestVolume, TetVolume(r.Mesh, t));
      poor += TetDihedralRange(r.Mesh, t)[0] < 3.0;
      const auto& v = r.Mesh.Tets[t];
      const auto &p0 = r.Mesh.Points[std::size_t(v[0])], &p1 = r.Mesh.Points[std::size_t(v[1])],
                 &p2 = r.Mesh.Points[std::size_t(v[2])], &p3 = r.Mesh.Points[std::size_t(v[3])];
      score =
        std::min({ score, TetShapeQuality(p0, p1, p2, p3), 50.0 / TetRadiusRatio(p0, p1, p2, p3) });
    }
    return std::array<double, 4>{ volume, smallestVolume, double(poor), score };
  };
  const auto a = stats(plain), b = stats(improved);
  std::cout << "measured: layer smallest dihedral " << improved.SmallestLayerDihedralBefore
            << " -> " << improved.SmallestLayerDihedralAfter << " deg, tets under 3 deg " << a[2]
            << " -> " << b[2] << ", smallest min(dihedral quality, 50 / radius ratio) " << a[3]
            << " -> " << b[3] << ", " << improved.ImprovedVertices
            << " vertices moved; layer volume " << a[0] << " -> " << b[0] << "\n";
  // The sweeps raise the layer's worst score, which takes the radius ratio too.
  EXPECT_GT(b[3], a[3]);
  EXPECT_DOUBLE_EQ(plain.SmallestLayerDihedralBefore, improved.SmallestLayerDihedralBefore);
  EXPECT_GT(improved.SmallestLayerDihedralAfter, improved.SmallestLayerDihedralBefore);
  EXPECT_LE(b[2], a[2]);
  EXPECT_GT(b[1], 0.0);
  EXPECT_NEAR(b[0], a[0], 1e-9 * a[0]); // the layer's volume is kept
  // The input mesh's vertices never move.
  for (std::size_t p = 0; p < base.Points.size(); ++p)
    ASSERT_EQ(improved.Mesh.Points[p], base.Points[p]);
}

TEST(SurfaceLayer, PolygonElectrodePatch)
{
  // A 20 x 14 mm rectangle just above the top of the ellipsoid (semi-axes 30, 22, 16): the
  // patch's area projected on the rectangle's plane is the rectangle's, and only the top
  // side is taken (the bottom faces project inside it too).
  const TetMesh base = Ellipsoid();
  const auto boundary = OuterBoundary(base);
  const std::vector<std::array<double, 3>> rectangle = { { -10.0, -7.0, 16.5 },
    { 10.0, -7.0, 16.5 }, { 10.0, 7.0, 16.5 }, { -10.0, 7.0, 16.5 } };
  const auto patch = SelectPolygonPatch(base, boundary, rectangle);
  double projected = 0.0, lowest = 1e300;
  for (const auto& f : patch)
  {
    const auto &a = base.Points[f[0]], &b = base.Points[f[1]], &c = base.Points[f[2]];
    projected +=
      0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])); // z-component
    for (const auto* p : { &a, &b, &c })
      lowest = std::min(lowest, (*p)[2]);
  }
  std::cout << "measured: polygon patch " << patch.size() << " faces, projected area " << projected
            << " mm^2 (rectangle 280)\n";
  EXPECT_NEAR(projected, 280.0, 0.1 * 280.0);
  EXPECT_GT(lowest, 10.0) << "a face of the bottom side";
  // The same rectangle given clockwise selects the same faces.
  const std::vector<std::array<double, 3>> reversed(rectangle.rbegin(), rectangle.rend());
  EXPECT_EQ(SelectPolygonPatch(base, boundary, reversed).size(), patch.size());
  // Off the surface, degenerate, too few points.
  std::vector<std::array<double, 3>> far = rectangle;
  for (auto& p : far)
    p[2] += 40.0;
  EXPECT_THROW(SelectPolygonPatch(base, boundary, far), std::invalid_argument);
  EXPECT_THROW(SelectPolygonPatch(base, boundary, { { 0, 0, 16 }, { 1, 0, 16 }, { 2, 0, 16 } }),
    std::invalid_argument);
  EXPECT_THROW(
    SelectPolygonPatch(base, boundary, { { 0, 0, 16 }, { 1, 0, 16 } }), std::invalid_argument);
}

TEST(SurfaceLayerCore, LayerLabelsDefaultsAndClashes)
{
  using pamtk::meshing::ChooseLayerLabels;
  const std::vector<int> materials = { 1, 3, 22, 24 };
  const auto d = ChooseLayerLabels(materials, -1, -1, -1, true);
  EXPECT_EQ(d.Layer, 25);
  EXPECT_EQ(d.Gel, 26);
  EXPECT_EQ(d.Metal, 27);
  // A layer label inside the mesh's range (a phantom's skin): the electrodes still past all.
  const auto skin = ChooseLayerLabels(materials, 22, -1, -1, true);
  EXPECT_EQ(skin.Layer, 22);
  EXPECT_EQ(skin.Gel, 25);
  EXPECT_EQ(skin.Metal, 26);
  EXPECT_THROW(ChooseLayerLabels(materials, -1, 24, -1, true), std::invalid_argument);
  EXPECT_THROW(ChooseLayerLabels(materials, 30, 30, -1, true), std::invalid_argument);
  EXPECT_THROW(ChooseLayerLabels(materials, -1, 40, 40, true), std::invalid_argument);
  EXPECT_NO_THROW(ChooseLayerLabels(materials, -1, 24, -1, false)); // no electrodes: unused
}
