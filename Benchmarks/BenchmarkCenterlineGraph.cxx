// Speed of the graph builder on synthetic trees of M centerlines of N points (the paper's
// O(M^2 N) version took about a minute for M = N = 200). Targets: M = 200 <= 0.1 s,
// M = 2000 <= 2 s, with N = 200.
#include "CenterlineGraph.h"
#include "SyntheticCenterlines.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace
{
pamtk::testing::SyntheticTree MakeTree(int centerlines, int points)
{
  pamtk::testing::SyntheticTreeOptions o;
  o.Levels = int(std::ceil(std::log2(double(centerlines))));
  o.MaximumCenterlines = centerlines;
  o.PointsPerCenterline = points;
  o.HalfAngleDegrees = 30.0;
  return pamtk::testing::MakeSyntheticTree(o);
}

void BM_BuildCenterlineGraph(benchmark::State& state)
{
  const int m = int(state.range(0)), n = int(state.range(1));
  const pamtk::testing::SyntheticTree tree = MakeTree(m, n);
  std::size_t edges = 0, outlets = 0;
  for (auto _ : state)
  {
    const pamtk::VascularGraph g = pamtk::BuildCenterlineGraph(tree.Centerlines, {});
    edges = g.Edges.size();
    outlets = 0;
    for (const pamtk::GraphNode& node : g.Nodes)
      outlets += node.Type == pamtk::NodeType::Outlet ? 1 : 0;
    benchmark::DoNotOptimize(edges);
  }
  state.counters["centerlines"] = m;
  state.counters["points_per_line"] = n;
  state.counters["edges"] = double(edges);
  state.counters["outlets_found"] = double(outlets);
  state.SetComplexityN(m);
}
}

BENCHMARK(BM_BuildCenterlineGraph)
  ->ArgsProduct({ { 50, 100, 200, 500, 1000, 2000 }, { 200 } })
  ->Unit(benchmark::kMillisecond)
  ->Complexity();

BENCHMARK_MAIN();
