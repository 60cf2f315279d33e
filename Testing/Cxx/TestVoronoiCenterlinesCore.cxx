// Voronoi centerlines core on a capped cylinder (radius R, length L, along z): the centerline is
// the axis and the maximum inscribed sphere radius R away from the ends; profiles and caps;
// bad input.
#include "VoronoiCenterlines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <string>

using namespace pamtk::centerlines;

namespace
{
/// An open tube: `rings` rings of `n` points, radius r, from z = 0 to z = length.
Surface Tube(int n, int rings, double r, double length)
{
  Surface s;
  for (int k = 0; k < rings; ++k)
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * M_PI * (i + 0.5 * (k % 2)) / n;
      s.Points.push_back({ r * std::cos(a), r * std::sin(a), length * k / (rings - 1) });
    }
  for (int k = 0; k + 1 < rings; ++k)
    for (int i = 0; i < n; ++i)
    {
      const int a = k * n + i, b = k * n + (i + 1) % n, c = (k + 1) * n + i,
                d = (k + 1) * n + (i + 1) % n;
      if (k % 2 == 0)
      {
        s.Triangles.push_back({ a, b, c });
        s.Triangles.push_back({ b, d, c });
      }
      else
      {
        s.Triangles.push_back({ a, d, c });
        s.Triangles.push_back({ a, b, d });
      }
    }
  return s;
}
}

TEST(VoronoiCenterlines, CappedCylinderGivesItsAxisAndRadius)
{
  const double R = 3.0, L = 40.0;
  const Surface tube = Tube(32, 61, R, L);
  const auto profiles = BoundaryProfiles(tube);
  ASSERT_EQ(profiles.size(), 2u);
  for (const Profile& p : profiles)
  {
    EXPECT_EQ(p.Loop.size(), 32u);
    EXPECT_NEAR(p.MeanRadius, R, 1e-9);
  }
  std::vector<int> centres;
  const Surface closed = CapProfiles(tube, profiles, centres);
  const VoronoiDiagram voronoi = ComputeVoronoiDiagram(closed);
  const int source = profiles[0].Centre[2] < 1.0 ? centres[0] : centres[1];
  const int target = source == centres[0] ? centres[1] : centres[0];
  const auto lines = ComputeCenterlines(closed, voronoi, source, { target }, {});
  ASSERT_EQ(lines.size(), 1u);
  const Centerline& line = lines[0];
  EXPECT_NEAR(line.Points.front()[2], 0.0, 1e-12);
  EXPECT_NEAR(line.Points.back()[2], L, 1e-12);
  double offAxis = 0.0, radiusError = 0.0;
  int interior = 0;
  for (std::size_t i = 0; i < line.Points.size(); ++i)
  {
    const auto& p = line.Points[i];
    offAxis = std::max(offAxis, std::hypot(p[0], p[1]));
    if (p[2] > 2.0 * R && p[2] < L - 2.0 * R)
    {
      radiusError = std::max(radiusError, std::abs(line.Radius[i] - R));
      ++interior;
    }
  }
  std::cout << "measured: " << voronoi.Vertices.size() << " internal Voronoi vertices, "
            << line.Points.size() << " line points, largest distance from the axis " << offAxis
            << ", largest radius error " << radiusError << " (R = " << R << ")\n";
  EXPECT_GT(interior, 10);
  EXPECT_LT(offAxis, 0.1 * R);
  EXPECT_LT(radiusError, 0.05 * R);
  // Resampled at 1 mm: uniform steps.
  CenterlineOptions options;
  options.ResamplingStep = 1.0;
  const auto resampled = ComputeCenterlines(closed, voronoi, source, { target }, options);
  EXPECT_NEAR(double(resampled[0].Points.size()), L + 1.0, 2.0);
}

TEST(VoronoiCenterlines, BadInputIsAnError)
{
  const Surface tube = Tube(16, 11, 2.0, 10.0);
  EXPECT_THROW(ComputeVoronoiDiagram(tube), std::invalid_argument); // open
  Surface empty;
  EXPECT_THROW(ComputeVoronoiDiagram(empty), std::invalid_argument);
  // Non-manifold: one triangle three times.
  std::vector<int> centres;
  Surface closed = CapProfiles(tube, BoundaryProfiles(tube), centres);
  Surface nonManifold = closed;
  nonManifold.Triangles.push_back(closed.Triangles[0]);
  EXPECT_THROW(ComputeVoronoiDiagram(nonManifold), std::invalid_argument);
  // Two separate tubes: the second's seed cannot be reached from the first's.
  Surface two = closed;
  const int offset = int(closed.Points.size());
  for (auto p : closed.Points)
    two.Points.push_back({ p[0] + 20.0, p[1], p[2] });
  for (auto t : closed.Triangles)
    two.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  const VoronoiDiagram voronoi = ComputeVoronoiDiagram(two);
  try
  {
    ComputeCenterlines(two, voronoi, centres[0], { centres[1] + offset }, {});
    ADD_FAILURE() << "an unreachable target accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("cannot be reached"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ComputeCenterlines(two, voronoi, -1, { centres[1] }, {}), std::invalid_argument);
}

TEST(VoronoiCenterlines, SelfIntersectingSurfaceIsAnError)
{
  // Two capped tubes overlapping in space (one surface): it intersects itself.
  std::vector<int> centres;
  const Surface tube = Tube(16, 11, 2.0, 10.0);
  const Surface closed = CapProfiles(tube, BoundaryProfiles(tube), centres);
  Surface two = closed;
  const int offset = int(closed.Points.size());
  for (auto p : closed.Points)
    two.Points.push_back({ p[0] + 1.0, p[1], p[2] + 3.0 });
  for (auto t : closed.Triangles)
    two.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  try
  {
    ComputeVoronoiDiagram(two);
    ADD_FAILURE() << "a self-intersecting surface accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("intersects itself"), std::string::npos) << e.what();
  }
}

TEST(VoronoiCenterlines, NonFinitePointIsAnErrorNamingIt)
{
  const Surface tube = Tube(16, 11, 2.0, 10.0);
  std::vector<int> centres;
  Surface closed = CapProfiles(tube, BoundaryProfiles(tube), centres);
  closed.Points[37][1] = std::nan(""); // CGAL's Delaunay insertion never returned on this
  auto message = [](const std::function<void()>& f)
  {
    try
    {
      f();
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { ComputeVoronoiDiagram(closed); }).find("surface point 37 is not finite"),
    std::string::npos);
  Surface open = tube;
  open.Points[5][2] = -HUGE_VAL;
  EXPECT_NE(message([&] { BoundaryProfiles(open); }).find("surface point 5 is not finite"),
    std::string::npos);
  Surface outside = tube;
  outside.Triangles[3][1] = 10000;
  EXPECT_NE(message([&] { BoundaryProfiles(outside); }).find("triangle 3 has point id 10000"),
    std::string::npos);
}
