// Known-answer tests of the graph core (plain C++): synthetic trees with a known truth, loops,
// the short-branch rule, bad input.
#include "CenterlineGraph.h"
#include "SyntheticCenterlines.h"
#include "TubeIndex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

using namespace pamtk;
using pamtk::testing::AppendLine;
using pamtk::testing::MakeStraightLine;

namespace
{
int CountType(const VascularGraph& g, NodeType type)
{
  return int(std::count_if(
    g.Nodes.begin(), g.Nodes.end(), [type](const GraphNode& n) { return n.Type == type; }));
}

double TotalLength(const VascularGraph& g)
{
  double sum = 0.0;
  for (const GraphEdge& e : g.Edges)
    sum += e.Length();
  return sum;
}

/// Independent cycles: E - V + C.
int CycleRank(const VascularGraph& g)
{
  return int(g.Edges.size()) - int(g.Nodes.size()) + g.NumberOfComponents;
}

void ExpectConsistent(const VascularGraph& g)
{
  std::vector<int> degree(g.Nodes.size(), 0);
  for (const GraphEdge& e : g.Edges)
  {
    ASSERT_GE(e.StartNode, 0);
    ASSERT_GE(e.EndNode, 0);
    ++degree[e.StartNode];
    ++degree[e.EndNode];
    EXPECT_EQ(e.Points.front(), g.Nodes[e.StartNode].Position) << "edge start is its node";
    EXPECT_EQ(e.Points.back(), g.Nodes[e.EndNode].Position) << "edge end is its node";
    EXPECT_EQ(e.Points.size(), e.Radii.size());
  }
  for (std::size_t n = 0; n < g.Nodes.size(); ++n)
    EXPECT_EQ(degree[n], g.Nodes[n].Degree) << "node " << n;
}
}

TEST(TubeIndex, PaperCriterionInterpolatesTheRadiusAlongTheSegment)
{
  TubeIndex index(2.0);
  index.AddPolyline(7, { { 0, 0, 0 }, { 10, 0, 0 } }, { 1.0, 3.0 });
  TubeLocation at;
  // At lambda = 0.5 the tube radius is 2: inside at distance 1.9, outside at 2.1.
  ASSERT_TRUE(index.Locate({ 5, 1.9, 0 }, at));
  EXPECT_EQ(at.Polyline, 7);
  EXPECT_NEAR(at.Lambda, 0.5, 1e-12);
  EXPECT_NEAR(at.Radius, 2.0, 1e-12);
  EXPECT_NEAR(at.Projection[0], 5.0, 1e-12);
  EXPECT_FALSE(index.Locate({ 5, 2.1, 0 }, at));
  // Beyond the segment only the end sphere counts (r_{k+0.5} = 0 outside the segment).
  EXPECT_TRUE(index.Locate({ 12.9, 0, 0 }, at));
  EXPECT_FALSE(index.Locate({ 13.1, 0, 0 }, at));
  EXPECT_FALSE(index.Locate({ 5, 1.0, 0 }, at, 7)) << "an ignored polyline is not found";
}

TEST(CenterlineGraph, SingleCenterlineIsOneEdge)
{
  const VascularGraph g =
    BuildCenterlineGraph({ MakeStraightLine({ 0, 0, 0 }, { 50, 0, 0 }, 2, 0.5) }, {});
  ASSERT_EQ(g.Nodes.size(), 2u);
  ASSERT_EQ(g.Edges.size(), 1u);
  EXPECT_NEAR(g.Edges[0].Length(), 50.0, 1e-9);
  EXPECT_NEAR(g.Edges[0].MeanRadius(), 2.0, 1e-12);
  EXPECT_EQ(g.Nodes[g.Edges[0].StartNode].Type, NodeType::Inlet);
  EXPECT_EQ(g.Nodes[g.Edges[0].EndNode].Type, NodeType::Outlet);
  ASSERT_EQ(g.Tracts.size(), 1u);
  EXPECT_EQ(g.Tracts[0].FirstPoint, 0);
  EXPECT_EQ(g.Tracts[0].LastPoint, 100);
}

TEST(CenterlineGraph, DuplicateCenterlinesAreMerged)
{
  const Centerline line = MakeStraightLine({ 0, 0, 0 }, { 50, 0, 0 }, 2, 0.5);
  const VascularGraph g = BuildCenterlineGraph({ line, line, line }, {});
  EXPECT_EQ(g.Nodes.size(), 2u);
  EXPECT_EQ(g.Edges.size(), 1u);
  EXPECT_EQ(g.Tracts.size(), 3u) << "each centerline maps onto the one edge";
}

class SyntheticTrees : public ::testing::TestWithParam<unsigned>
{
};

TEST_P(SyntheticTrees, TopologyNodesAndLengthMatchTheTruth)
{
  pamtk::testing::SyntheticTreeOptions options;
  options.Levels = 3;
  options.Seed = GetParam();
  const pamtk::testing::SyntheticTree tree = pamtk::testing::MakeSyntheticTree(options);
  ASSERT_EQ(tree.Centerlines.size(), 8u);
  const VascularGraph g = BuildCenterlineGraph(tree.Centerlines, {});
  ExpectConsistent(g);

  // Exact topology: a binary tree with 8 outlets.
  EXPECT_EQ(CountType(g, NodeType::Inlet), 1);
  EXPECT_EQ(CountType(g, NodeType::Outlet), 8);
  EXPECT_EQ(CountType(g, NodeType::Junction), 7);
  EXPECT_EQ(g.Edges.size(), 15u);
  EXPECT_EQ(g.NumberOfComponents, 1);
  for (const GraphNode& n : g.Nodes)
  {
    if (n.Type == NodeType::Junction)
    {
      EXPECT_EQ(n.Degree, 3);
    }
  }

  // Every true bifurcation has a junction within 1.5 parent radii.
  for (std::size_t b = 0; b < tree.Bifurcations.size(); ++b)
  {
    double nearest = 1e300;
    for (const GraphNode& n : g.Nodes)
      if (n.Type == NodeType::Junction)
        nearest = std::min(nearest, Distance(n.Position, tree.Bifurcations[b]));
    EXPECT_LE(nearest, 1.5 * tree.BifurcationRadius[b]) << "bifurcation " << b;
  }
  EXPECT_NEAR(TotalLength(g), tree.TotalLength, 0.03 * tree.TotalLength);

  // Tracts: every point of every centerline is on one tract, in order, without gaps.
  std::map<int, int> nextPoint;
  for (const CenterlineTract& t : g.Tracts)
  {
    EXPECT_EQ(t.FirstPoint, nextPoint[t.CenterlineId] == 0 ? 0 : nextPoint[t.CenterlineId]);
    EXPECT_NE(t.EdgeId >= 0, t.JunctionId >= 0) << "a tract is on an edge or blanked at a junction";
    if (t.JunctionId >= 0)
    {
      EXPECT_EQ(g.Nodes[t.JunctionId].Type, NodeType::Junction);
    }
    nextPoint[t.CenterlineId] = t.LastPoint;
  }
  for (std::size_t l = 0; l < tree.Centerlines.size(); ++l)
    EXPECT_EQ(nextPoint[int(l)], int(tree.Centerlines[l].Points.size()) - 1);
}

INSTANTIATE_TEST_SUITE_P(Seeds, SyntheticTrees, ::testing::Values(1u, 2u, 3u, 4u, 5u));

TEST(CenterlineGraph, FourLevelTreeWithNarrowAngles)
{
  pamtk::testing::SyntheticTreeOptions options;
  options.Levels = 4;
  options.HalfAngleDegrees = 25.0;
  options.RootLength = 60.0;
  const pamtk::testing::SyntheticTree tree = pamtk::testing::MakeSyntheticTree(options);
  const VascularGraph g = BuildCenterlineGraph(tree.Centerlines, {});
  EXPECT_EQ(CountType(g, NodeType::Outlet), 16);
  EXPECT_EQ(CountType(g, NodeType::Junction), 15);
  EXPECT_EQ(g.Edges.size(), 31u);
  EXPECT_NEAR(TotalLength(g), tree.TotalLength, 0.03 * tree.TotalLength);
}

TEST(CenterlineGraph, AnastomosisKeepsItsLoop)
{
  // A: straight; B: follows A, leaves at x = 30 on an arc and rejoins A at x = 70.
  const double r = 2.0, h = 0.5;
  const Centerline a = MakeStraightLine({ 0, 0, 0 }, { 100, 0, 0 }, r, h);
  Centerline b = MakeStraightLine({ 0, 0, 0 }, { 30, 0, 0 }, r, h);
  for (int i = 1; i < 100; ++i)
  {
    const double t = M_PI * i / 100.0;
    b.Points.push_back({ 50.0 - 20.0 * std::cos(t), 15.0 * std::sin(t), 0.0 });
    b.Radii.push_back(1.5);
  }
  AppendLine(b, MakeStraightLine({ 70, 0, 0 }, { 100, 0, 0 }, r, h));
  const VascularGraph g = BuildCenterlineGraph({ a, b }, {});
  ExpectConsistent(g);
  EXPECT_EQ(CycleRank(g), 1);
  EXPECT_EQ(CountType(g, NodeType::Inlet), 1);
  EXPECT_EQ(CountType(g, NodeType::Outlet), 1);
  EXPECT_EQ(CountType(g, NodeType::Junction), 2);
  EXPECT_EQ(g.Edges.size(), 4u);
}

TEST(CenterlineGraph, TwoInletsJoining)
{
  // Two inlets (like the vertebral arteries into the basilar): paths from each to the outlet.
  const Centerline a = MakeStraightLine({ 0, 0, 0 }, { 100, 0, 0 }, 2.0, 0.5);
  Centerline b = MakeStraightLine({ 0, 40, 0 }, { 50, 0, 0 }, 1.5, 0.5);
  AppendLine(b, MakeStraightLine({ 50, 0, 0 }, { 100, 0, 0 }, 2.0, 0.5));
  const VascularGraph g = BuildCenterlineGraph({ a, b }, {});
  ExpectConsistent(g);
  EXPECT_EQ(CountType(g, NodeType::Inlet), 2);
  EXPECT_EQ(CountType(g, NodeType::Outlet), 1);
  EXPECT_EQ(CountType(g, NodeType::Junction), 1);
  EXPECT_EQ(g.Edges.size(), 3u);
}

TEST(CenterlineGraph, DisconnectedCenterlinesGiveSeparateComponents)
{
  const VascularGraph g =
    BuildCenterlineGraph({ MakeStraightLine({ 0, 0, 0 }, { 50, 0, 0 }, 2, 0.5),
                           MakeStraightLine({ 0, 30, 0 }, { 50, 30, 0 }, 2, 0.5) },
      {});
  EXPECT_EQ(g.NumberOfComponents, 2);
  EXPECT_EQ(g.Edges.size(), 2u);
  EXPECT_EQ(g.Nodes.size(), 4u);
}

namespace
{
/// A trunk along x (r = 2) with two side branches leaving at x1 (towards +y) and x2 (-y).
std::vector<Centerline> TwoSideBranches(double x1, double x2, double branchLength)
{
  const double r = 2.0, h = 0.4;
  const Centerline trunk = MakeStraightLine({ 0, 0, 0 }, { 80, 0, 0 }, r, h);
  std::vector<Centerline> lines{ trunk };
  for (auto [x, side] : { std::pair{ x1, 1.0 }, std::pair{ x2, -1.0 } })
  {
    Centerline c = MakeStraightLine({ 0, 0, 0 }, { x, 0, 0 }, r, h);
    const double c60 = 0.5, s60 = std::sqrt(3.0) / 2.0;
    AppendLine(c,
      MakeStraightLine(
        { x, 0, 0 }, { x + branchLength * c60, side * branchLength * s60, 0 }, 1.2, h));
    lines.push_back(c);
  }
  return lines;
}
}

TEST(CenterlineGraph, TwoBifurcationsCloserThanDeltaAreOneNode)
{
  // The branching points sit ~2 apart, Delta = 3 x 2 = 6: one node of degree 4.
  const VascularGraph merged = BuildCenterlineGraph(TwoSideBranches(40, 42, 30), {});
  ExpectConsistent(merged);
  ASSERT_EQ(CountType(merged, NodeType::Junction), 1);
  EXPECT_EQ(merged.Edges.size(), 4u);
  for (const GraphNode& n : merged.Nodes)
  {
    if (n.Type == NodeType::Junction)
    {
      EXPECT_EQ(n.Degree, 4);
      EXPECT_NEAR(n.Position[1], 0.0, 0.5) << "the merged node lies on the trunk";
      EXPECT_GT(n.Position[0], 40.0);
      EXPECT_LT(n.Position[0], 44.0 + 2.0);
    }
  }

  // The same geometry with Delta = 0.5 x 2 = 1 keeps both junctions...
  CenterlineGraphOptions strict;
  strict.MinimumBranchLengthFactor = 0.5;
  const VascularGraph separate = BuildCenterlineGraph(TwoSideBranches(40, 42, 30), strict);
  EXPECT_EQ(CountType(separate, NodeType::Junction), 2);
  EXPECT_EQ(separate.Edges.size(), 5u);
  // ...and junctions 12 apart are not merged with the default Delta = 6.
  const VascularGraph far = BuildCenterlineGraph(TwoSideBranches(30, 42, 30), {});
  EXPECT_EQ(CountType(far, NodeType::Junction), 2);
  EXPECT_EQ(far.Edges.size(), 5u);
}

TEST(CenterlineGraph, StubShorterThanDeltaDisappears)
{
  // A side branch whose end is 4 from the trunk axis: it leaves the tube (r = 2) and ends
  // within Delta = 6 of the junction, so it is a stub.
  const double r = 2.0, h = 0.4;
  const Centerline trunk = MakeStraightLine({ 0, 0, 0 }, { 80, 0, 0 }, r, h);
  Centerline stub = MakeStraightLine({ 0, 0, 0 }, { 40, 0, 0 }, r, h);
  AppendLine(stub, MakeStraightLine({ 40, 0, 0 }, { 40, 4, 0 }, 1.0, h));
  CenterlineGraphOptions literal;
  literal.PreserveOpenings = false;
  const VascularGraph g = BuildCenterlineGraph({ trunk, stub }, literal);
  ExpectConsistent(g);
  EXPECT_EQ(g.Edges.size(), 1u);
  EXPECT_EQ(g.Nodes.size(), 2u);
  EXPECT_NEAR(g.Edges[0].Length(), 80.0, 1e-6) << "the trunk is rejoined into one edge";
  // A branch reaching 12 from the axis is longer than Delta: kept.
  Centerline branch = MakeStraightLine({ 0, 0, 0 }, { 40, 0, 0 }, r, h);
  AppendLine(branch, MakeStraightLine({ 40, 0, 0 }, { 40, 12, 0 }, 1.0, h));
  EXPECT_EQ(BuildCenterlineGraph({ trunk, branch }, literal).Edges.size(), 3u);
  // By default the short stub is a distinct outlet of the model and stays.
  const VascularGraph preserved = BuildCenterlineGraph({ trunk, stub }, {});
  EXPECT_EQ(preserved.Edges.size(), 3u);
  EXPECT_EQ(CountType(preserved, NodeType::Outlet), 2);
}

TEST(CenterlineGraph, StubThatDuplicatesAnOutletDisappearsByDefault)
{
  // Two centerlines to one outlet; the second ends 3 off the first's end (a seed placed
  // beside the opening): its short excursion is a stub whose tip duplicates the outlet.
  const double r = 2.0, h = 0.4;
  const Centerline a = MakeStraightLine({ 0, 0, 0 }, { 80, 0, 0 }, r, h);
  Centerline b = MakeStraightLine({ 0, 0, 0 }, { 78, 0, 0 }, r, h);
  AppendLine(b, MakeStraightLine({ 78, 0, 0 }, { 80, 3, 0 }, r, h));
  const VascularGraph g = BuildCenterlineGraph({ a, b }, {});
  ExpectConsistent(g);
  EXPECT_EQ(g.Edges.size(), 1u);
  EXPECT_EQ(g.Nodes.size(), 2u);
  EXPECT_EQ(CountType(g, NodeType::Outlet), 1);
}

TEST(CenterlineGraph, RootChoiceDefaultsToTheLargestInletRadius)
{
  // Line 1 starts wider: it is the root and its geometry is kept whole as edges.
  Centerline thin = MakeStraightLine({ 0, 0, 0 }, { 50, 0, 0 }, 1.0, 0.5);
  Centerline wide = MakeStraightLine({ 0, 0.2, 0 }, { 50, 0.2, 0 }, 3.0, 0.5);
  const VascularGraph g = BuildCenterlineGraph({ thin, wide }, {});
  ASSERT_EQ(g.Edges.size(), 1u);
  EXPECT_NEAR(g.Edges[0].Points[1][1], 0.2, 1e-12);
  CenterlineGraphOptions rootThin;
  rootThin.RootCenterlineId = 0;
  const VascularGraph h = BuildCenterlineGraph({ thin, wide }, rootThin);
  // The thin root's tube (r = 1) holds the wide line (0.2 away): still one edge, on line 0.
  ASSERT_EQ(h.Edges.size(), 1u);
  EXPECT_NEAR(h.Edges[0].Points[1][1], 0.0, 1e-12);
}

TEST(CenterlineGraph, RepeatedPointsAndDegenerateLines)
{
  Centerline line = MakeStraightLine({ 0, 0, 0 }, { 10, 0, 0 }, 1.0, 1.0);
  line.Points.insert(line.Points.begin() + 3, line.Points[3]); // a repeated point
  line.Radii.insert(line.Radii.begin() + 3, line.Radii[3]);
  Centerline single{ { { 5, 5, 5 } }, { 1.0 } };
  Centerline repeated{ { { 1, 1, 1 }, { 1, 1, 1 } }, { 1.0, 1.0 } };
  const VascularGraph g = BuildCenterlineGraph({ line, single, repeated }, {});
  EXPECT_EQ(g.Edges.size(), 1u);
  EXPECT_EQ(g.Edges[0].Points.size(), 11u) << "the repeated point is dropped";
  EXPECT_EQ(g.IgnoredCenterlines, (std::vector<int>{ 1, 2 }));
  ASSERT_EQ(g.Tracts.size(), 1u);
  EXPECT_EQ(g.Tracts[0].LastPoint, 11) << "tract indices refer to the input points";
}

TEST(CenterlineGraph, BadInputIsRejectedWithAMessage)
{
  auto message = [](const std::vector<Centerline>& lines, CenterlineGraphOptions o = {})
  {
    try
    {
      BuildCenterlineGraph(lines, o);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({}).find("no centerlines"), std::string::npos);
  Centerline nanRadius = MakeStraightLine({ 0, 0, 0 }, { 10, 0, 0 }, 1.0, 1.0);
  nanRadius.Radii[4] = std::nan("");
  EXPECT_NE(message({ nanRadius }).find("centerline 0, point 4"), std::string::npos);
  Centerline negative = MakeStraightLine({ 0, 0, 0 }, { 10, 0, 0 }, 1.0, 1.0);
  negative.Radii[2] = -1.0;
  EXPECT_NE(message({ negative }).find("positive"), std::string::npos);
  Centerline nanPoint = MakeStraightLine({ 0, 0, 0 }, { 10, 0, 0 }, 1.0, 1.0);
  nanPoint.Points[1][2] = std::nan("");
  EXPECT_NE(message({ nanPoint }).find("not finite"), std::string::npos);
  Centerline mismatched = MakeStraightLine({ 0, 0, 0 }, { 10, 0, 0 }, 1.0, 1.0);
  mismatched.Radii.pop_back();
  EXPECT_NE(message({ mismatched }).find("number of points"), std::string::npos);
  EXPECT_NE(
    message({ Centerline{ { { 0, 0, 0 } }, { 1.0 } } }).find("two distinct"), std::string::npos);
  CenterlineGraphOptions badRoot;
  badRoot.RootCenterlineId = 5;
  EXPECT_NE(message({ MakeStraightLine({ 0, 0, 0 }, { 10, 0, 0 }, 1.0, 1.0) }, badRoot)
              .find("RootCenterlineId"),
    std::string::npos);
}
