// Personalization core: piecewise affine plane maps (identity, one affine map, untangling, the
// impossible case), the blend between planes (the overlay of two maps, folding triangles, the
// repair: fold-free and continuous), the warp between planes (halfway voxels, area ratios, labels
// kept) and the scaling by parts (heights to a voxel, no gaps); bad input.
#include "PartScaling.h"
#include "PlaneBlend.h"
#include "PlaneMap.h"
#include "PlaneWarp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <set>

using namespace pamtk::personalization;

namespace
{
/// A ring of n points of radius r around (cx, cy) plus the centre.
std::vector<Point2> Ring(int n, double r, double cx = 0.0, double cy = 0.0)
{
  std::vector<Point2> points{ { cx, cy } };
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * M_PI * i / n;
    points.push_back({ cx + r * std::cos(a), cy + r * std::sin(a) });
  }
  return points;
}

VolumeGrid Grid(int nx, int ny, int nz, double h = 1.0)
{
  VolumeGrid g;
  g.Dimensions = { nx, ny, nz };
  g.Origin = { -0.5 * (nx - 1) * h, -0.5 * (ny - 1) * h, 0.0 };
  g.Spacing = { h, h, h };
  return g;
}

/// Labels: an ellipse of label 2 in a disc of label 1 on every slice.
std::vector<std::uint8_t> Body(const VolumeGrid& g)
{
  std::vector<std::uint8_t> labels(g.Count(), 0);
  for (int k = 0; k < g.Dimensions[2]; ++k)
    for (int j = 0; j < g.Dimensions[1]; ++j)
      for (int i = 0; i < g.Dimensions[0]; ++i)
      {
        const double x = g.Origin[0] + i * g.Spacing[0], y = g.Origin[1] + j * g.Spacing[1];
        const std::size_t v = (std::size_t(k) * g.Dimensions[1] + j) * g.Dimensions[0] + i;
        labels[v] = (x - 3) * (x - 3) / 36.0 + y * y / 9.0 < 1.0 ? 2
          : x * x + y * y < 196.0                                ? 1
                                                                 : 0;
      }
  return labels;
}

ControlPlane Plane(double zPatient, double zReference, const std::vector<Point2>& patient,
  const std::vector<Point2>& reference)
{
  ControlPlane p;
  p.PatientPosition = zPatient;
  p.ReferencePosition = zReference;
  p.Patient = patient;
  p.Reference = reference;
  return p;
}
}

TEST(PlaneWarp, IdenticalPointsReproduceTheInputExactly)
{
  const VolumeGrid g = Grid(41, 37, 5);
  const auto labels = Body(g);
  const auto points = Ring(8, 15.0);
  PlaneWarp warp({ Plane(1.0, 1.0, points, points), Plane(3.0, 3.0, points, points) }, g, {});
  std::vector<std::uint8_t> out(g.Count());
  const WarpReport report = warp.Warp(labels.data(), g, out.data(), false, std::uint8_t(0));
  EXPECT_EQ(out, labels);
  EXPECT_NEAR(report.MinJacobian3D, 1.0, 1e-12);
  EXPECT_EQ(report.FoldedVoxels, 0u);
  EXPECT_EQ(warp.Maps()[0].InvertedBefore, 0);
}

TEST(PlaneWarp, OneAffineMapInsideTheControlPoints)
{
  // Patient = A reference + b for every control point: inside their hull the map is that affine
  // map exactly (outside, it blends to the frame anchors, which stay in place).
  const double A[4] = { 1.15, 0.2, -0.1, 0.9 }, b[2] = { 1.5, -2.0 };
  const auto reference = Ring(10, 16.0);
  std::vector<Point2> patient;
  for (const Point2& r : reference)
    patient.push_back({ A[0] * r[0] + A[1] * r[1] + b[0], A[2] * r[0] + A[3] * r[1] + b[1] });
  const VolumeGrid g = Grid(61, 61, 1);
  PlaneWarp warp({ Plane(0.0, 0.0, patient, reference) }, g, {});
  const double det = A[0] * A[3] - A[1] * A[2];
  double worst = 0.0;
  int inside = 0;
  for (int j = 0; j < 61; ++j)
    for (int i = 0; i < 61; ++i)
    {
      const double x = g.Origin[0] + i, y = g.Origin[1] + j;
      // Inside the patient hull: the inverse image of a point inside the reference polygon.
      const double u = x - b[0], w = y - b[1];
      const double rx = (A[3] * u - A[1] * w) / det, ry = (-A[2] * u + A[0] * w) / det;
      if (std::hypot(rx, ry) > 16.0 * std::cos(M_PI / 10.0) - 1e-9)
        continue;
      ++inside;
      const auto r = warp.ReferencePosition(i, j, 0);
      worst = std::max({ worst, std::abs(r[0] - rx), std::abs(r[1] - ry) });
    }
  std::cout << "measured: " << inside << " pixels in the hull, largest deviation " << worst
            << " from the affine map\n";
  EXPECT_GT(inside, 500);
  EXPECT_LT(worst, 1e-9);
}

TEST(PlaneWarp, HalfwayBetweenPlanesMovesByTheMeanDisplacement)
{
  const auto reference = Ring(8, 15.0);
  std::vector<Point2> low, high;
  for (const Point2& r : reference)
  {
    low.push_back({ r[0] + 2.0, r[1] });
    high.push_back({ r[0] - 1.0, r[1] + 3.0 });
  }
  const VolumeGrid g = Grid(51, 51, 11);
  // Patient planes z = 0 and 10, reference planes z = 0 and 12: the slice z = 5 is halfway.
  PlaneWarp warp({ Plane(10.0, 12.0, high, reference), Plane(0.0, 0.0, low, reference) }, g, {});
  const int i = 25, j = 25; // the centre, inside both hulls
  const auto r = warp.ReferencePosition(i, j, 5);
  const double x = g.Origin[0] + i, y = g.Origin[1] + j;
  // Each plane maps the patient point to reference = patient - shift.
  EXPECT_NEAR(r[0] - x, 0.5 * (-2.0 + 1.0), 1e-12);
  EXPECT_NEAR(r[1] - y, 0.5 * (0.0 - 3.0), 1e-12);
  EXPECT_NEAR(r[2], 6.0, 1e-12);
  // Beyond the outer planes the outer map holds, shifted along z by the plane's displacement.
  const PlaneWarp::SliceBlend beyond = warp.Blend(10);
  EXPECT_EQ(beyond.A, 1);
  EXPECT_NEAR(beyond.ReferenceZ, 12.0, 1e-12);
}

TEST(PlaneWarp, LabelAreasChangeByTheTriangleAreaRatio)
{
  // Patient points = reference points scaled by 1.25 about the centre: inside the hull
  // det J = 1 / 1.25^2, so each label's area grows by 1.5625. Only the input's labels appear.
  const VolumeGrid g = Grid(201, 201, 1, 0.25);
  const auto labels = Body(g);
  const auto reference = Ring(12, 16.0);
  std::vector<Point2> patient;
  for (const Point2& r : reference)
    patient.push_back({ 1.25 * r[0], 1.25 * r[1] });
  PlaneWarp warp({ Plane(0.0, 0.0, patient, reference) }, g, {});
  std::vector<std::uint8_t> out(g.Count());
  warp.Warp(labels.data(), g, out.data(), false, std::uint8_t(0));
  std::size_t before[3] = { 0, 0, 0 }, after[3] = { 0, 0, 0 };
  for (std::size_t v = 0; v < g.Count(); ++v)
  {
    ++before[labels[v]];
    ASSERT_LE(out[v], 2) << "a new label";
    ++after[out[v]];
  }
  for (int l : { 1, 2 })
  {
    const double ratio = double(after[l]) / double(before[l]);
    std::cout << "measured: label " << l << " area ratio " << ratio << " (expected 1.5625)\n";
    EXPECT_NEAR(ratio, 1.5625, 0.02 * 1.5625);
  }
}

TEST(PlaneMap, AFoldIsUntangled)
{
  // A 6 x 6 grid of control points; one patient point pushed across its neighbour's edge
  // while its reference point stays: its triangles fold in the reference plane.
  std::vector<Point2> reference, patient;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
    {
      reference.push_back({ -25.0 + 10.0 * i, -25.0 + 10.0 * j });
      patient.push_back(reference.back());
    }
  patient[14] = { patient[14][0] + 13.0, patient[14][1] + 1.0 }; // past point 15's column
  ControlPlane plane = Plane(0.0, 0.0, patient, reference);
  PlaneMapOptions options;
  options.Frame = { -40.0, 40.0, -40.0, 40.0 };
  const PlaneMap map = BuildPlaneMap(plane, options);
  std::cout << "measured: " << map.InvertedBefore << " folded triangles before, "
            << map.InvertedAfter << " after, " << map.AuxiliaryPoints
            << " auxiliary points, min det J " << map.MinDetJ << "\n";
  EXPECT_GT(map.InvertedBefore, 0);
  EXPECT_EQ(map.InvertedAfter, 0);
  EXPECT_GT(map.AuxiliaryPoints, 0);
  EXPECT_GT(map.MinDetJ, 0.0);
  for (std::size_t t = 0; t < map.Triangles.size(); ++t)
    ASSERT_GT(map.DetJ(t), 0.0);
  // The control points keep their pairing.
  for (std::size_t i = 0; i < patient.size(); ++i)
  {
    EXPECT_EQ(map.Patient[i], patient[i]);
    EXPECT_EQ(map.Reference[i], reference[i]);
  }
}

namespace
{
/// A 6 x 6 grid of control points 10 apart; with `fold`, one patient point pushed across its
/// neighbour's edge while its reference point stays (the map folds, and is untangled).
ControlPlane GridPlane(double z, bool fold)
{
  std::vector<Point2> reference, patient;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
    {
      reference.push_back({ -25.0 + 10.0 * i, -25.0 + 10.0 * j });
      patient.push_back(reference.back());
    }
  if (fold)
    patient[14] = { patient[14][0] + 13.0, patient[14][1] + 1.0 };
  return Plane(z, z, patient, reference);
}

double Area(const Point2& a, const Point2& b, const Point2& c)
{
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

double Det(const std::array<double, 4>& J)
{
  return J[0] * J[3] - J[1] * J[2];
}
}

TEST(PlaneBlend, TheOverlayRefinesBothMaps)
{
  PlaneMapOptions options;
  options.Frame = { -40.0, 40.0, -40.0, 40.0 };
  const PlaneMap a = BuildPlaneMap(GridPlane(0.0, false), options);
  const PlaneMap b = BuildPlaneMap(GridPlane(10.0, true), options);
  ASSERT_GT(b.InvertedBefore, 0);
  const PlaneOverlay overlay = OverlayPlaneMaps(a, b, options.Frame);
  std::cout << "measured: overlay of " << a.Triangles.size() << " and " << b.Triangles.size()
            << " triangles: " << overlay.Triangles.size() << " triangles, "
            << overlay.Patient.size() << " vertices\n";
  EXPECT_GE(overlay.Triangles.size(), std::max(a.Triangles.size(), b.Triangles.size()));
  // It tiles the frame, counter-clockwise.
  double total = 0.0;
  int flat = 0;
  for (std::size_t f = 0; f < overlay.Triangles.size(); ++f)
  {
    const auto& tri = overlay.Triangles[f];
    const double area =
      Area(overlay.Patient[tri[0]], overlay.Patient[tri[1]], overlay.Patient[tri[2]]);
    ASSERT_GE(area, 0.0);
    ASSERT_TRUE(area > 0.0 || overlay.Flat[f]);
    total += area;
    flat += overlay.Flat[f];
  }
  std::cout << "measured: " << flat << " of them flat to rounding\n";
  EXPECT_NEAR(total, 80.0 * 80.0, 1e-9 * 6400.0);
  // On each of its triangles both maps are affine: the vertices' images give the maps' Jacobians.
  for (std::size_t f = 0; f < overlay.Triangles.size(); ++f)
  {
    if (overlay.Flat[f])
      continue;
    const auto& tri = overlay.Triangles[f];
    PlaneMap one;
    one.Patient = { overlay.Patient[tri[0]], overlay.Patient[tri[1]], overlay.Patient[tri[2]] };
    one.Triangles = { { 0, 1, 2 } };
    for (int m = 0; m < 2; ++m)
    {
      const auto& ref = m == 0 ? overlay.ReferenceA : overlay.ReferenceB;
      const auto& J = m == 0 ? overlay.JacobianA[f] : overlay.JacobianB[f];
      one.Reference = { ref[tri[0]], ref[tri[1]], ref[tri[2]] };
      // det J from the images of the vertices equals det of the map's Jacobian there.
      EXPECT_NEAR(one.DetJ(0), Det(J), 1e-6 * std::max(1.0, std::abs(Det(J)))) << f;
    }
  }
  // The maps' own vertices keep their images.
  for (std::size_t v = 0; v < a.Patient.size(); ++v)
  {
    std::size_t o = 0;
    while (o < overlay.Patient.size() && overlay.Patient[o] != a.Patient[v])
      ++o;
    ASSERT_LT(o, overlay.Patient.size());
    EXPECT_EQ(overlay.ReferenceA[o], a.Reference[v]);
  }
}

TEST(PlaneMap, AFlatTriangleHoldsNoPixel)
{
  // The square [0, 2]^2 split along its diagonal, vertex 4 a rounding error off the diagonal:
  // triangle (0, 4, 2) is flat, and its J (from images moved by 1e-12) is noise.
  PlaneMap map;
  map.Patient = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 }, { 1, 1 - 1e-15 } };
  map.Reference = map.Patient;
  map.Reference[4][1] += 1e-12;
  map.Triangles = { { 0, 1, 4 }, { 4, 1, 2 }, { 0, 2, 3 }, { 0, 4, 2 } };
  EXPECT_TRUE(IsFlat(map.Patient[0], map.Patient[4], map.Patient[2]));
  EXPECT_FALSE(IsFlat(map.Patient[0], map.Patient[1], map.Patient[4]));
  std::cout << "measured: the flat triangle's det J " << map.DetJ(3) << "\n";
  PlaneGrid grid;
  grid.Nx = grid.Ny = 3;
  const SampledPlaneMap sampled = SampleOnGrid(map, grid);
  const auto& J = sampled.Jacobian[4]; // pixel (1, 1), on the diagonal
  EXPECT_NEAR(J[0], 1.0, 1e-9);
  EXPECT_NEAR(J[1], 0.0, 1e-9);
  EXPECT_NEAR(J[2], 0.0, 1e-9);
  EXPECT_NEAR(J[3], 1.0, 1e-9);
}

TEST(PlaneBlend, FoldingTrianglesAndTargets)
{
  PlaneMapOptions options;
  options.Frame = { -40.0, 40.0, -40.0, 40.0 };
  const PlaneOverlay overlay = OverlayPlaneMaps(BuildPlaneMap(GridPlane(0.0, false), options),
    BuildPlaneMap(GridPlane(10.0, true), options), options.Frame);
  const std::vector<char> folding = FoldingTriangles(overlay);
  // Against det J sampled at 2001 values of t: every triangle that folds at a sample is found.
  int found = 0, sampled = 0;
  for (std::size_t f = 0; f < overlay.Triangles.size(); ++f)
  {
    bool folds = false;
    for (int s = 0; s <= 2000 && !folds; ++s)
    {
      const double t = s / 2000.0;
      std::array<double, 4> J;
      for (int i = 0; i < 4; ++i)
        J[std::size_t(i)] =
          (1 - t) * overlay.JacobianA[f][std::size_t(i)] + t * overlay.JacobianB[f][std::size_t(i)];
      folds = Det(J) <= 0.0;
    }
    sampled += folds;
    found += folding[f];
    if (folds)
      EXPECT_TRUE(folding[f]) << "triangle " << f << " folds at a sample but is not found";
  }
  std::cout << "measured: " << found << " folding triangles (" << sampled
            << " fold at a sampled t); linear blend min det J at t = 0.5: "
            << MinBlendDetJ(overlay, 0.5) << "\n";
  EXPECT_GT(sampled, 0);
  EXPECT_LE(found, sampled + 2); // a fold between samples, at most a sliver of t
  // The targets never fold, and are the planes' Jacobians at the planes.
  for (int s = 0; s <= 20; ++s)
  {
    const auto targets = BlendTargets(overlay, s / 20.0);
    for (std::size_t f = 0; f < targets.size(); ++f)
    {
      ASSERT_GT(Det(targets[f]), 0.0);
      if (s == 0 || s == 20)
        for (int i = 0; i < 4; ++i)
          EXPECT_NEAR(targets[f][std::size_t(i)],
            (s == 0 ? overlay.JacobianA : overlay.JacobianB)[f][std::size_t(i)], 1e-12);
    }
  }
}

namespace
{
/// The warp between the unfolded grid plane (z = 0) and the untangled one (z = 20) on a grid of
/// nz slices: the warp, its report and displacement field.
struct FoldingWarp
{
  std::unique_ptr<PlaneWarp> Warp;
  WarpReport Report;
  std::vector<double> Displacement;

  FoldingWarp(int nz, bool repair)
  {
    VolumeGrid g = Grid(81, 81, nz);
    g.Spacing[2] = 20.0 / (nz - 1);
    this->Warp = std::make_unique<PlaneWarp>(
      std::vector<ControlPlane>{ GridPlane(0.0, false), GridPlane(20.0, true) }, g,
      PlaneMapOptions(), repair);
    const std::vector<std::uint8_t> labels = Body(g);
    std::vector<std::uint8_t> out(g.Count());
    this->Displacement.assign(3 * g.Count(), 0.0);
    this->Report = this->Warp->Warp(
      labels.data(), g, out.data(), false, std::uint8_t(0), this->Displacement.data());
  }
};

/// The largest change of the in-plane displacement between neighbouring slices.
double LargestSliceStep(const std::vector<double>& d, int nz)
{
  const std::size_t slice = 81 * 81;
  double m = 0.0;
  for (int k = 0; k + 1 < nz; ++k)
    for (std::size_t p = 0; p < slice; ++p)
      for (int c = 0; c < 2; ++c)
        m = std::max(m, std::abs(d[3 * ((k + 1) * slice + p) + c] - d[3 * (k * slice + p) + c]));
  return m;
}
}

TEST(PlaneWarp, AFoldingBlendIsRepairedLocallyAndContinuously)
{
  const FoldingWarp plain(21, false), fixed(21, true);
  const WarpReport &before = plain.Report, &after = fixed.Report;
  const std::vector<double>&linear = plain.Displacement, &repaired = fixed.Displacement;
  ASSERT_EQ(fixed.Warp->Repairs().size(), 1u);
  const PlaneWarp::PairRepair& pair = fixed.Warp->Repairs()[0];
  std::cout << "measured: linear blend " << before.FoldedVoxels << " folded voxels (min det "
            << before.MinJacobian3D << ", " << pair.FoldedSlices << " slices); repaired "
            << after.FoldedVoxels << " (min det " << after.MinJacobian3D << "), "
            << pair.FoldingTriangles << " folding triangles, " << pair.FreeVertices
            << " free vertices (" << pair.Rings << " rings)\n";
  EXPECT_GT(before.FoldedVoxels, 0u);
  EXPECT_LT(fixed.Warp->LinearBlendMinDetJ(), 0.0);
  EXPECT_EQ(after.FoldedVoxels, 0u);
  EXPECT_GT(after.MinJacobian3D, 0.0);
  EXPECT_EQ(pair.RepairedSlices, 19);
  // The planes' own slices are the planes' maps; away from the folds the linear blend holds.
  const std::size_t slice = 81 * 81;
  std::size_t changed = 0;
  for (std::size_t v = 0; v < 21 * slice; ++v)
  {
    const double d =
      std::hypot(repaired[3 * v] - linear[3 * v], repaired[3 * v + 1] - linear[3 * v + 1]);
    if (v < slice || v >= 20 * slice)
      ASSERT_EQ(d, 0.0) << "a plane's own slice changed at voxel " << v;
    changed += d > 1e-9;
  }
  std::cout << "measured: " << 100.0 * changed / (19.0 * slice)
            << "% of the voxels between the planes moved\n";
  EXPECT_LT(changed, 19 * slice / 4);
  // Continuous in z: twice the slices, half the largest step between slices (a jump would not
  // shrink).
  const FoldingWarp fine(41, true);
  const double coarse = LargestSliceStep(repaired, 21),
               finer = LargestSliceStep(fine.Displacement, 41);
  std::cout << "measured: largest in-plane step between slices " << coarse << " (21 slices), "
            << finer << " (41 slices), linear blend " << LargestSliceStep(linear, 21) << "\n";
  EXPECT_LT(finer, 0.6 * coarse);
}

TEST(PlaneMap, BadInputIsAnError)
{
  PlaneMapOptions options;
  options.Frame = { -40.0, 40.0, -40.0, 40.0 };
  const auto points = Ring(6, 10.0);
  auto expectError = [&](const ControlPlane& plane, const char* words)
  {
    try
    {
      BuildPlaneMap(plane, options);
      ADD_FAILURE() << "no error for " << words;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  auto fewer = points;
  fewer.pop_back();
  expectError(Plane(0, 0, points, fewer), "same count");
  auto duplicate = points;
  duplicate[3] = duplicate[1];
  expectError(Plane(0, 0, duplicate, points), "different reference positions");
  expectError(Plane(0, 0, duplicate, duplicate), "remove the duplicate");
  expectError(
    Plane(0, 0, { { 0, 0 }, { 1, 1 }, { 2, 2 } }, { { 0, 0 }, { 1, 1 }, { 2, 2 } }), "collinear");
  auto outside = points;
  outside[2] = { 50.0, 0.0 };
  expectError(Plane(0, 0, outside, points), "outside");
  auto nan = points;
  nan[1][0] = std::nan("");
  expectError(Plane(0, 0, nan, points), "not finite");

  const VolumeGrid g = Grid(21, 21, 5);
  EXPECT_THROW(PlaneWarp({}, g, {}), std::invalid_argument);
  const auto ring = Ring(6, 8.0);
  try
  {
    PlaneWarp({ Plane(0.0, 5.0, ring, ring), Plane(4.0, 1.0, ring, ring) }, g, {});
    ADD_FAILURE() << "planes in the wrong order accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("wrong order"), std::string::npos) << e.what();
  }
  VolumeGrid empty = g;
  empty.Dimensions[2] = 0;
  EXPECT_THROW(PlaneWarp({ Plane(0.0, 0.0, ring, ring) }, empty, {}), std::invalid_argument);
}

TEST(PartScaling, PartHeightsExactToAVoxelAndNoGaps)
{
  // A column body: a 10 x 10 voxel square from z = 10 to 169 (2 mm voxels), three parts.
  VolumeGrid g;
  g.Dimensions = { 20, 20, 100 };
  g.Spacing = { 2.0, 2.0, 2.0 };
  g.Origin = { -19.0, -19.0, 0.0 };
  std::vector<std::uint8_t> labels(g.Count(), 0);
  for (int k = 5; k < 85; ++k)
    for (int j = 5; j < 15; ++j)
      for (int i = 5; i < 15; ++i)
        labels[(std::size_t(k) * 20 + j) * 20 + i] = std::uint8_t(k < 30 ? 1 : k < 60 ? 2 : 3);
  const auto extent = BodyExtent(labels.data(), g);
  EXPECT_DOUBLE_EQ(extent[0], 9.0);
  EXPECT_DOUBLE_EQ(extent[1], 169.0);
  std::vector<BodyPart> parts(3);
  const double borders[4] = { 9.0, 59.0, 119.0, 169.0 };
  const double heights[3] = { 62.0, 48.0, 71.0 }, widths[3] = { 1.3, 0.8, 1.0 };
  for (int i = 0; i < 3; ++i)
  {
    parts[i].ReferenceBottom = borders[i];
    parts[i].ReferenceTop = borders[i + 1];
    parts[i].PatientHeight = heights[i];
    parts[i].WidthX = widths[i];
  }
  PartScaling scaling(parts, g, { 0.0, 0.0 }, 10.0);
  const VolumeGrid& o = scaling.Output();
  std::vector<std::uint8_t> out(o.Count());
  scaling.Scale(labels.data(), out.data(), std::uint8_t(0));
  // Per label: its patient height (label l is part l) from the slices holding it.
  const std::size_t slice = std::size_t(o.Dimensions[0]) * o.Dimensions[1];
  std::vector<std::set<int>> slices(4);
  int firstBody = -1, lastBody = -1;
  for (int k = 0; k < o.Dimensions[2]; ++k)
  {
    bool body = false;
    for (std::size_t p = 0; p < slice; ++p)
      if (out[std::size_t(k) * slice + p])
      {
        slices[out[std::size_t(k) * slice + p]].insert(k);
        body = true;
      }
    if (body)
    {
      EXPECT_TRUE(firstBody < 0 || lastBody == k - 1) << "a gap at slice " << k;
      firstBody = firstBody < 0 ? k : firstBody;
      lastBody = k;
    }
  }
  const double total = (lastBody - firstBody + 1) * o.Spacing[2];
  std::cout << "measured: total height " << total << " mm (sum of part heights 181)";
  EXPECT_NEAR(total, 181.0, o.Spacing[2]);
  for (int l = 1; l <= 3; ++l) // label l fills part l - 1 exactly
  {
    const double h = slices[l].size() * o.Spacing[2];
    std::cout << ", part " << l - 1 << " " << h << " mm for " << heights[l - 1];
    EXPECT_NEAR(h, heights[l - 1], o.Spacing[2]);
  }
  std::cout << "\n";
  // Widths: part 0 is 1.3x wider in x, part 1 0.8x, with no seam (every body slice's width
  // between its parts' values).
  auto width = [&](int k)
  {
    int n = 0;
    const int j = o.Dimensions[1] / 2;
    for (int i = 0; i < o.Dimensions[0]; ++i)
      n += out[(std::size_t(k) * o.Dimensions[1] + j) * o.Dimensions[0] + i] != 0;
    return n * o.Spacing[0];
  };
  EXPECT_NEAR(width(firstBody + 5), 20.0 * 1.3, 2.0 * o.Spacing[0]);
  EXPECT_NEAR(width(lastBody - 15), 20.0 * 1.0, o.Spacing[0]);
  for (int k = firstBody; k <= lastBody; ++k)
    EXPECT_GE(width(k), 20.0 * 0.8 - 2.0 * o.Spacing[0]) << "a seam at slice " << k;

  std::vector<BodyPart> bad = parts;
  bad[1].ReferenceBottom = 60.0;
  EXPECT_THROW(PartScaling(bad, g, { 0.0, 0.0 }, 10.0), std::invalid_argument);
  bad = parts;
  bad[2].PatientHeight = 0.0;
  EXPECT_THROW(PartScaling(bad, g, { 0.0, 0.0 }, 10.0), std::invalid_argument);
  std::fill(labels.begin(), labels.end(), 0);
  EXPECT_THROW(BodyExtent(labels.data(), g), std::invalid_argument);
}
