// Known answers of the 1D mesher core: counts, spacing, exact interpolation.
#include "GraphMesher.h"

#include <gtest/gtest.h>

using namespace pamtk;

TEST(GraphMesher, NumberOfSegmentsIsTheSmallestMeetingBothBounds)
{
  EXPECT_EQ(NumberOfSegments(10.0, 1.0, 3), 10); // L / h exactly: no extra segment
  EXPECT_EQ(NumberOfSegments(10.01, 1.0, 3), 11);
  EXPECT_EQ(NumberOfSegments(1.0, 5.0, 3), 2); // MinimumNodesPerEdge = 3 -> 2 segments
  EXPECT_EQ(NumberOfSegments(1.0, 5.0, 2), 1);
  EXPECT_EQ(NumberOfSegments(0.3, 0.1, 7), 6);
  EXPECT_THROW(NumberOfSegments(1.0, 0.0, 3), std::invalid_argument);
  EXPECT_THROW(NumberOfSegments(1.0, 1.0, 1), std::invalid_argument);
  // Counts past MaximumSegmentsPerEdge (they overflowed int and asked for 2^31 nodes before).
  EXPECT_EQ(NumberOfSegments(1.0, 1e-8, 2), 100000000);
  EXPECT_THROW(NumberOfSegments(1.0, 1e-12, 2), std::invalid_argument);
  EXPECT_THROW(NumberOfSegments(1.0, 1.0, 2147483647), std::invalid_argument);
}

TEST(GraphMesher, UniformSpacingAlongABentPolyline)
{
  // An L of legs 3 and 4: length 7, h <= 0.5 -> 14 segments of 0.5.
  const ResampledEdge e =
    ResampleEdge({ { 0, 0, 0 }, { 3, 0, 0 }, { 3, 4, 0 } }, { 1, 1, 1 }, 0.5, 3);
  ASSERT_EQ(e.Points.size(), 15u);
  EXPECT_DOUBLE_EQ(e.Length, 7.0);
  EXPECT_DOUBLE_EQ(e.Spacing, 0.5);
  for (std::size_t i = 0; i < e.Points.size(); ++i)
  {
    EXPECT_NEAR(e.Abscissas[i], 0.5 * double(i), 1e-12);
    const double s = 0.5 * double(i);
    const Vec3 expected = s <= 3.0 ? Vec3{ s, 0, 0 } : Vec3{ 3, s - 3.0, 0 };
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(e.Points[i][d], expected[d], 1e-12) << "node " << i;
  }
  EXPECT_EQ(e.Points.back(), (Vec3{ 3, 4, 0 })) << "the end node is the graph node, exactly";
}

TEST(GraphMesher, LinearTaperIsInterpolatedExactly)
{
  // Radius 3 -> 1 linearly over 10, given at unevenly spaced input points.
  std::vector<Vec3> p{ { 0, 0, 0 }, { 1, 0, 0 }, { 2.5, 0, 0 }, { 7, 0, 0 }, { 10, 0, 0 } };
  std::vector<double> r;
  for (const Vec3& a : p)
    r.push_back(3.0 - 0.2 * a[0]);
  const ResampledEdge e = ResampleEdge(p, r, 0.3, 3);
  ASSERT_EQ(e.Points.size(), 35u); // ceil(10 / 0.3) = 34 segments
  for (std::size_t i = 0; i < e.Points.size(); ++i)
    EXPECT_NEAR(e.Radii[i], 3.0 - 0.2 * e.Points[i][0], 1e-12);
}

TEST(GraphMesher, RejectsDegenerateEdges)
{
  EXPECT_THROW(ResampleEdge({ { 0, 0, 0 } }, { 1 }, 1.0, 3), std::invalid_argument);
  EXPECT_THROW(ResampleEdge({ { 0, 0, 0 }, { 1, 0, 0 } }, { 1 }, 1.0, 3), std::invalid_argument);
}
