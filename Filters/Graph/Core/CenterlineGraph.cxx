// Sect. 9.4.1 of the paper: centerlines -> vascular graph.
//
// The steps, in the paper's order:
//  1. CleanCenterlines: validate, drop repeated points.
//  2. ChooseRoot and AddCenterline: starting from the root, every centerline C' that intersects
//     the geometry kept so far (a point a of C' within r_{k+0.5}(a*) of a segment of C) keeps
//     only its parts outside that geometry (coinciding parts are merged); each kept part is a
//     chain whose ends attach at the branching points a* where C' leaves or enters C.
//     Centerlines that intersect no kept geometry start a new component.
//  3. SplitChainsAtBranchingPoints: the chains, cut at the branching points, give the raw
//     graph.
//  4. MergeShortBranches: with Delta = MinimumBranchLengthFactor x R, an edge shorter than
//     Delta between two junctions becomes one node at the mean of its points, a stub shorter
//     than Delta disappears (with PreserveOpenings, only when its tip duplicates another
//     inlet or outlet), and nodes left with two edges are removed by joining the edges.
//  5. ExtractTracts: every input point is mapped to the edge it lies on, or to the junction
//     whose sphere holds it (VMTK's blanked bifurcation tracts).
#include "CenterlineGraph.h"

#include "TubeIndex.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace pamtk
{
namespace
{
struct CleanLine
{
  std::vector<Vec3> P;
  std::vector<double> R;
  std::vector<int> Original; // index of each point in the input centerline
  bool Valid() const { return this->P.size() >= 2; }
};

/// A point on a chain: Parameter = segment index + lambda.
struct ChainPoint
{
  int Chain = -1;
  double Parameter = 0.0;
};

/// A part of a centerline kept in the graph; its ends are terminals (-1) or attach to the
/// branching point Anchors[StartAnchor] / Anchors[EndAnchor] on another chain.
struct Chain
{
  std::vector<Vec3> P;
  std::vector<double> R;
  int StartAnchor = -1;
  int EndAnchor = -1;
};

struct WorkNode
{
  Vec3 X{ 0.0, 0.0, 0.0 };
  double R = 0.0;
  NodeType Terminal = NodeType::Junction; // Inlet or Outlet for the free ends of chains
  bool Alive = true;
};

struct WorkEdge
{
  int A = -1;
  int B = -1;
  std::vector<Vec3> P;
  std::vector<double> R;
  bool Alive = true;
  double Length() const { return PolylineLength(this->P); }
};

class UnionFind
{
public:
  explicit UnionFind(std::size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int Find(int i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  void Unite(int a, int b) { this->Parent[this->Find(a)] = this->Find(b); }

private:
  std::vector<int> Parent;
};

std::string Where(int line, int point)
{
  std::ostringstream s;
  s << "centerline " << line << ", point " << point;
  return s.str();
}

std::vector<CleanLine> CleanCenterlines(const std::vector<Centerline>& lines)
{
  if (lines.empty())
  {
    throw std::invalid_argument("no centerlines in the input: give at least one polyline");
  }
  std::vector<CleanLine> clean(lines.size());
  for (std::size_t l = 0; l < lines.size(); ++l)
  {
    const Centerline& line = lines[l];
    if (line.Points.size() != line.Radii.size())
    {
      throw std::invalid_argument(
        "centerline " + std::to_string(l) + " has a different number of points and radii");
    }
    for (std::size_t i = 0; i < line.Points.size(); ++i)
    {
      const Vec3& a = line.Points[i];
      if (!std::isfinite(a[0]) || !std::isfinite(a[1]) || !std::isfinite(a[2]))
      {
        throw std::invalid_argument("the coordinates of " + Where(int(l), int(i)) +
          " are not finite: remove NaN points from the centerlines");
      }
      const double r = line.Radii[i];
      if (!std::isfinite(r) || r <= 0.0)
      {
        std::ostringstream s;
        s << "the radius of " << Where(int(l), int(i)) << " is " << r
          << ": radii must be positive and finite (is the radius array the maximum "
             "inscribed sphere radius?)";
        throw std::invalid_argument(s.str());
      }
      // Repeated points (VMTK writes some at the ends) carry no geometry: keep the first.
      if (!clean[l].P.empty() && Distance(clean[l].P.back(), a) <= 1e-9 * r)
      {
        continue;
      }
      clean[l].P.push_back(a);
      clean[l].R.push_back(r);
      clean[l].Original.push_back(int(i));
    }
  }
  return clean;
}

class GraphBuilder
{
public:
  GraphBuilder(const std::vector<CleanLine>& lines, const CenterlineGraphOptions& options)
    : Lines(lines)
    , Factor(options.MinimumBranchLengthFactor)
    , PreserveOpenings(options.PreserveOpenings)
    , BlankJunctions(options.BlankJunctions)
    , Index(TypicalCellSize(lines))
    , Locations(lines.size())
  {
  }

  VascularGraph Build(int rootId);

private:
  static double TypicalCellSize(const std::vector<CleanLine>& lines);
  int ChooseRoot(const std::vector<bool>& processed) const;
  void AddChain(Chain chain, int line, int firstPoint, std::vector<Chain>& pending);
  void AddRoot(int line);
  bool AddCenterline(int line);
  void SplitChainsAtBranchingPoints();
  void MergeShortBranches();
  bool RemoveOneShortEdgePass();
  bool JoinEdgesAtDegreeTwoNodes();
  std::vector<std::vector<int>> Incidence() const;
  int FollowRedirect(int edge) const;
  VascularGraph Assemble();
  void ExtractTracts(VascularGraph& graph, const std::vector<int>& finalEdgeId) const;

  double Delta(double radius) const { return this->Factor * radius; }
  Vec3 ChainPosition(const ChainPoint& p) const;
  double ChainRadius(const ChainPoint& p) const;

  const std::vector<CleanLine>& Lines;
  double Factor;
  bool PreserveOpenings;
  bool BlankJunctions;
  TubeIndex Index;
  std::vector<Chain> Chains;
  std::vector<ChainPoint> Anchors;
  std::vector<std::vector<ChainPoint>> Locations; // per line, per point: where it lies

  // Raw graph (step 3) and its simplification (step 4).
  std::vector<std::vector<double>> ChainBreaks;  // sorted parameters cutting each chain
  std::vector<std::vector<int>> ChainBreakEdges; // raw edge between breaks j and j+1
  std::vector<WorkNode> Nodes;
  std::vector<WorkEdge> Edges;
  std::vector<int> Redirect; // an edge removed by simplification -> the edge now carrying it
};

double GraphBuilder::TypicalCellSize(const std::vector<CleanLine>& lines)
{
  double sum = 0.0;
  std::size_t n = 0;
  for (const CleanLine& line : lines)
  {
    sum = std::accumulate(line.R.begin(), line.R.end(), sum);
    n += line.R.size();
  }
  return n > 0 ? 2.0 * sum / double(n) : 1.0;
}

Vec3 GraphBuilder::ChainPosition(const ChainPoint& p) const
{
  const Chain& c = this->Chains[p.Chain];
  const int k = std::min(int(p.Parameter), int(c.P.size()) - 2);
  return Lerp(c.P[k], c.P[k + 1], p.Parameter - k);
}

double GraphBuilder::ChainRadius(const ChainPoint& p) const
{
  const Chain& c = this->Chains[p.Chain];
  const int k = std::min(int(p.Parameter), int(c.P.size()) - 2);
  const double t = p.Parameter - k;
  return c.R[k] * (1.0 - t) + c.R[k + 1] * t;
}

int GraphBuilder::ChooseRoot(const std::vector<bool>& processed) const
{
  int root = -1;
  for (std::size_t l = 0; l < this->Lines.size(); ++l)
  {
    if (!processed[l] && (root < 0 || this->Lines[l].R.front() > this->Lines[root].R.front()))
    {
      root = int(l);
    }
  }
  return root;
}

void GraphBuilder::AddChain(Chain chain, int line, int firstPoint, std::vector<Chain>& pending)
{
  const int id = int(this->Chains.size() + pending.size());
  const int offset = chain.StartAnchor >= 0 ? 1 : 0;
  const int count = int(chain.P.size()) - offset - (chain.EndAnchor >= 0 ? 1 : 0);
  for (int i = 0; i < count; ++i)
  {
    this->Locations[line][firstPoint + i] = { id, double(i + offset) };
  }
  pending.push_back(std::move(chain));
}

void GraphBuilder::AddRoot(int line)
{
  std::vector<Chain> pending;
  this->AddChain({ this->Lines[line].P, this->Lines[line].R, -1, -1 }, line, 0, pending);
  for (Chain& c : pending)
  {
    this->Index.AddPolyline(int(this->Chains.size()), c.P, c.R);
    this->Chains.push_back(std::move(c));
  }
}

bool GraphBuilder::AddCenterline(int line)
{
  const CleanLine& C = this->Lines[line];
  const int n = int(C.P.size());
  std::vector<TubeLocation> host(n);
  std::vector<char> inside(n);
  bool intersects = false;
  for (int i = 0; i < n; ++i)
  {
    inside[i] = this->Index.Locate(C.P[i], host[i]);
    intersects = intersects || inside[i];
  }
  if (!intersects)
  {
    return false;
  }

  // Runs of consecutive points inside / outside the kept geometry.
  struct Run
  {
    bool Inside;
    int First, Last;
  };
  auto makeRuns = [&]()
  {
    std::vector<Run> runs;
    for (int i = 0; i < n; ++i)
    {
      if (runs.empty() || runs.back().Inside != bool(inside[i]))
        runs.push_back({ bool(inside[i]), i, i });
      else
        runs.back().Last = i;
    }
    return runs;
  };
  auto gapLength = [&](const Run& r) { // arc length from the point before to the point after
    double length = 0.0;
    for (int i = std::max(r.First, 1); i <= std::min(r.Last + 1, n - 1); ++i)
      length += Distance(C.P[i - 1], C.P[i]);
    return length;
  };

  // Noise: a short excursion out of a tube and back is still the same vessel...
  std::vector<Run> runs = makeRuns();
  for (std::size_t j = 1; j + 1 < runs.size(); ++j)
  {
    const Run& r = runs[j];
    if (!r.Inside && gapLength(r) < this->Delta(host[r.First - 1].Radius))
    {
      for (int i = r.First; i <= r.Last; ++i)
      {
        inside[i] = 1;
        host[i] = host[r.First - 1];
      }
    }
  }
  // ...and a short passage through another tube is not a shared part.
  runs = makeRuns();
  for (std::size_t j = 1; j + 1 < runs.size(); ++j)
  {
    const Run& r = runs[j];
    double radius = 0.0;
    for (int i = r.First; i <= r.Last; ++i)
      radius = std::max(radius, host[i].Radius);
    if (r.Inside && gapLength(r) < this->Delta(radius))
    {
      std::fill(inside.begin() + r.First, inside.begin() + r.Last + 1, 0);
    }
  }

  std::vector<Chain> pending;
  for (const Run& r : makeRuns())
  {
    if (r.Inside)
    {
      for (int i = r.First; i <= r.Last; ++i)
        this->Locations[line][i] = { host[i].Polyline, host[i].Parameter() };
      continue;
    }
    Chain chain;
    if (r.First > 0) // C' leaves C: the branching point is a* of the last point inside
    {
      const TubeLocation& h = host[r.First - 1];
      chain.StartAnchor = int(this->Anchors.size());
      this->Anchors.push_back({ h.Polyline, h.Parameter() });
      chain.P.push_back(h.Projection);
      chain.R.push_back(C.R[r.First - 1]);
    }
    chain.P.insert(chain.P.end(), C.P.begin() + r.First, C.P.begin() + r.Last + 1);
    chain.R.insert(chain.R.end(), C.R.begin() + r.First, C.R.begin() + r.Last + 1);
    if (r.Last + 1 < n) // C' enters C again (a loop or a second inlet)
    {
      const TubeLocation& h = host[r.Last + 1];
      chain.EndAnchor = int(this->Anchors.size());
      this->Anchors.push_back({ h.Polyline, h.Parameter() });
      chain.P.push_back(h.Projection);
      chain.R.push_back(C.R[r.Last + 1]);
    }
    this->AddChain(std::move(chain), line, r.First, pending);
  }
  for (Chain& c : pending)
  {
    this->Index.AddPolyline(int(this->Chains.size()), c.P, c.R);
    this->Chains.push_back(std::move(c));
  }
  return true;
}

void GraphBuilder::SplitChainsAtBranchingPoints()
{
  // Node candidates: one per anchor, then one per free chain end.
  const int anchorCount = int(this->Anchors.size());
  std::vector<WorkNode> candidates(anchorCount);
  for (int a = 0; a < anchorCount; ++a)
  {
    candidates[a].X = this->ChainPosition(this->Anchors[a]);
    candidates[a].R = this->ChainRadius(this->Anchors[a]);
  }
  struct Break
  {
    double Parameter;
    int Candidate;
  };
  std::vector<std::vector<Break>> breaks(this->Chains.size());
  for (std::size_t c = 0; c < this->Chains.size(); ++c)
  {
    const Chain& chain = this->Chains[c];
    const double last = double(chain.P.size() - 1);
    auto freeEnd = [&](std::size_t i, NodeType type)
    {
      WorkNode node;
      node.X = chain.P[i];
      node.R = chain.R[i];
      node.Terminal = type;
      candidates.push_back(node);
      return int(candidates.size()) - 1;
    };
    breaks[c].push_back(
      { 0.0, chain.StartAnchor >= 0 ? chain.StartAnchor : freeEnd(0, NodeType::Inlet) });
    breaks[c].push_back({ last,
      chain.EndAnchor >= 0 ? chain.EndAnchor : freeEnd(chain.P.size() - 1, NodeType::Outlet) });
  }
  for (int a = 0; a < anchorCount; ++a)
  {
    breaks[this->Anchors[a].Chain].push_back({ this->Anchors[a].Parameter, a });
  }

  // Breaks at the same place of a chain are one node.
  UnionFind same(candidates.size());
  for (auto& list : breaks)
  {
    std::stable_sort(list.begin(), list.end(),
      [](const Break& x, const Break& y) { return x.Parameter < y.Parameter; });
    for (std::size_t j = 1; j < list.size(); ++j)
    {
      if (list[j].Parameter - list[j - 1].Parameter < 1e-9)
        same.Unite(list[j].Candidate, list[j - 1].Candidate);
    }
  }
  std::vector<int> nodeOf(candidates.size(), -1);
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    const int root = same.Find(int(i));
    if (nodeOf[root] < 0)
    {
      nodeOf[root] = int(this->Nodes.size());
      this->Nodes.push_back(candidates[root]);
    }
    nodeOf[i] = nodeOf[root];
    // A free end merged with a branching point is not a terminal.
    if (candidates[i].Terminal == NodeType::Junction)
      this->Nodes[nodeOf[i]].Terminal = NodeType::Junction;
  }

  this->ChainBreaks.resize(this->Chains.size());
  this->ChainBreakEdges.resize(this->Chains.size());
  for (std::size_t c = 0; c < this->Chains.size(); ++c)
  {
    const Chain& chain = this->Chains[c];
    const std::vector<Break>& list = breaks[c];
    for (std::size_t j = 0; j < list.size(); ++j)
    {
      this->ChainBreaks[c].push_back(list[j].Parameter);
      if (j + 1 == list.size())
        break;
      const double t0 = list[j].Parameter, t1 = list[j + 1].Parameter;
      if (t1 - t0 < 1e-9)
      {
        this->ChainBreakEdges[c].push_back(-1);
        continue;
      }
      WorkEdge edge;
      edge.A = nodeOf[list[j].Candidate];
      edge.B = nodeOf[list[j + 1].Candidate];
      edge.P.push_back(this->Nodes[edge.A].X);
      edge.R.push_back(this->ChainRadius({ int(c), t0 }));
      for (int i = int(std::floor(t0)) + 1; i < t1; ++i)
      {
        edge.P.push_back(chain.P[i]);
        edge.R.push_back(chain.R[i]);
      }
      edge.P.push_back(this->Nodes[edge.B].X);
      edge.R.push_back(this->ChainRadius({ int(c), t1 }));
      this->ChainBreakEdges[c].push_back(int(this->Edges.size()));
      this->Edges.push_back(std::move(edge));
    }
  }
  this->Redirect.resize(this->Edges.size());
  std::iota(this->Redirect.begin(), this->Redirect.end(), 0);
}

std::vector<std::vector<int>> GraphBuilder::Incidence() const
{
  std::vector<std::vector<int>> incident(this->Nodes.size());
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    if (!this->Edges[e].Alive)
      continue;
    incident[this->Edges[e].A].push_back(int(e));
    incident[this->Edges[e].B].push_back(int(e));
  }
  return incident;
}

int GraphBuilder::FollowRedirect(int edge) const
{
  while (edge >= 0 && this->Redirect[edge] != edge)
    edge = this->Redirect[edge];
  return edge;
}

bool GraphBuilder::RemoveOneShortEdgePass()
{
  const std::vector<std::vector<int>> incident = this->Incidence();
  std::vector<std::pair<double, int>> byLength;
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    if (this->Edges[e].Alive)
      byLength.emplace_back(this->Edges[e].Length(), int(e));
  }
  std::sort(byLength.begin(), byLength.end());
  std::vector<int> terminals;
  for (std::size_t n = 0; n < this->Nodes.size(); ++n)
  {
    if (this->Nodes[n].Alive && incident[n].size() == 1)
      terminals.push_back(int(n));
  }
  // A tip within Delta of another inlet or outlet is the same opening of the model reached by
  // two centerlines; any other tip is a distinct opening.
  auto duplicatesAnOpening = [&](int tip, double delta)
  {
    for (int other : terminals)
    {
      if (other != tip && this->Nodes[other].Alive &&
        Distance(this->Nodes[other].X, this->Nodes[tip].X) < delta)
        return true;
    }
    return false;
  };
  std::vector<char> touched(this->Nodes.size(), 0);
  bool changed = false;
  for (const auto& [length, e] : byLength)
  {
    WorkEdge& edge = this->Edges[e];
    const int a = edge.A, b = edge.B;
    if (touched[a] || touched[b])
      continue;
    const double delta = this->Delta(std::max(this->Nodes[a].R, this->Nodes[b].R));
    if (length >= delta)
      continue;
    const std::size_t degreeA = incident[a].size(), degreeB = incident[b].size();
    if (a == b) // a loop shorter than Delta
    {
      edge.Alive = false;
      this->Redirect[e] = -1;
    }
    else if (degreeA == 1 && degreeB == 1)
    {
      continue; // a whole component shorter than Delta: nothing to merge it with
    }
    else if (degreeA == 1 || degreeB == 1) // a stub disappears
    {
      const int junction = degreeA == 1 ? b : a;
      const int tip = degreeA == 1 ? a : b;
      if (this->PreserveOpenings && !duplicatesAnOpening(tip, delta))
        continue;
      edge.Alive = false;
      this->Nodes[tip].Alive = false;
      this->Redirect[e] = -1;
      for (int other : incident[junction])
      {
        if (other != e)
        {
          this->Redirect[e] = other;
          break;
        }
      }
    }
    else // two junctions closer than Delta: one node at the mean of the edge's points
    {
      WorkNode& kept = this->Nodes[a];
      Vec3 sum{ 0.0, 0.0, 0.0 };
      for (const Vec3& p : edge.P)
        sum = sum + p;
      kept.X = (1.0 / double(edge.P.size())) * sum;
      kept.R = std::accumulate(edge.R.begin(), edge.R.end(), 0.0) / double(edge.R.size());
      this->Nodes[b].Alive = false;
      edge.Alive = false;
      this->Redirect[e] = -1;
      for (int node : { a, b })
      {
        for (int other : incident[node])
        {
          WorkEdge& o = this->Edges[other];
          if (!o.Alive)
            continue;
          if (o.A == b)
            o.A = a;
          if (o.B == b)
            o.B = a;
          if (o.A == a)
            o.P.front() = kept.X;
          if (o.B == a)
            o.P.back() = kept.X;
        }
      }
    }
    touched[a] = touched[b] = 1;
    changed = true;
  }
  return changed;
}

bool GraphBuilder::JoinEdgesAtDegreeTwoNodes()
{
  bool changed = false;
  std::vector<std::vector<int>> incident = this->Incidence();
  for (std::size_t n = 0; n < this->Nodes.size(); ++n)
  {
    if (!this->Nodes[n].Alive || incident[n].size() != 2 || incident[n][0] == incident[n][1])
      continue;
    const int e1 = incident[n][0], e2 = incident[n][1];
    WorkEdge first = this->Edges[e1], second = this->Edges[e2];
    auto reverse = [](WorkEdge& e)
    {
      std::reverse(e.P.begin(), e.P.end());
      std::reverse(e.R.begin(), e.R.end());
      std::swap(e.A, e.B);
    };
    // Keep the flow direction: ... -> n -> ...
    if (first.B != int(n))
    {
      std::swap(first, second);
    }
    if (first.B != int(n))
      reverse(first);
    if (second.A != int(n))
      reverse(second);
    WorkEdge joined;
    joined.A = first.A;
    joined.B = second.B;
    joined.P = first.P;
    joined.R = first.R;
    joined.P.insert(joined.P.end(), second.P.begin() + 1, second.P.end());
    joined.R.insert(joined.R.end(), second.R.begin() + 1, second.R.end());
    const int id = int(this->Edges.size());
    this->Edges[e1].Alive = this->Edges[e2].Alive = false;
    this->Redirect[e1] = this->Redirect[e2] = id;
    this->Redirect.push_back(id);
    this->Nodes[n].Alive = false;
    this->Edges.push_back(std::move(joined));
    // Update the incidence of the two far nodes.
    for (int end : { this->Edges[id].A, this->Edges[id].B })
    {
      for (int& x : incident[end])
        if (x == e1 || x == e2)
          x = id;
    }
    incident[n].clear();
    changed = true;
  }
  return changed;
}

void GraphBuilder::MergeShortBranches()
{
  bool changed = true;
  while (changed)
  {
    changed = this->RemoveOneShortEdgePass();
    changed = this->JoinEdgesAtDegreeTwoNodes() || changed;
  }
}

VascularGraph GraphBuilder::Assemble()
{
  VascularGraph graph;
  const std::vector<std::vector<int>> incident = this->Incidence();
  std::vector<int> nodeId(this->Nodes.size(), -1);
  for (std::size_t n = 0; n < this->Nodes.size(); ++n)
  {
    if (!this->Nodes[n].Alive || incident[n].empty())
      continue;
    nodeId[n] = int(graph.Nodes.size());
    GraphNode node;
    node.Position = this->Nodes[n].X;
    node.Radius = this->Nodes[n].R;
    node.Degree = int(incident[n].size());
    node.Type = node.Degree == 1 ? this->Nodes[n].Terminal : NodeType::Junction;
    if (node.Degree == 1 && node.Type == NodeType::Junction)
    {
      // A dangling end left by merging: its edge's direction tells which end it is.
      const WorkEdge& e = this->Edges[incident[n][0]];
      node.Type = e.A == int(n) ? NodeType::Inlet : NodeType::Outlet;
    }
    graph.Nodes.push_back(node);
  }
  std::vector<int> edgeId(this->Edges.size(), -1);
  UnionFind components(graph.Nodes.size());
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    if (!this->Edges[e].Alive)
      continue;
    edgeId[e] = int(graph.Edges.size());
    GraphEdge edge;
    edge.StartNode = nodeId[this->Edges[e].A];
    edge.EndNode = nodeId[this->Edges[e].B];
    edge.Points = this->Edges[e].P;
    edge.Radii = this->Edges[e].R;
    components.Unite(edge.StartNode, edge.EndNode);
    graph.Edges.push_back(std::move(edge));
  }
  for (std::size_t n = 0; n < graph.Nodes.size(); ++n)
    graph.NumberOfComponents += components.Find(int(n)) == int(n) ? 1 : 0;

  std::vector<int> finalEdgeId(this->Edges.size(), -1);
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    const int target = this->FollowRedirect(int(e));
    finalEdgeId[e] = target >= 0 ? edgeId[target] : -1;
  }
  this->ExtractTracts(graph, finalEdgeId);
  return graph;
}

void GraphBuilder::ExtractTracts(VascularGraph& graph, const std::vector<int>& finalEdgeId) const
{
  for (std::size_t l = 0; l < this->Lines.size(); ++l)
  {
    const CleanLine& line = this->Lines[l];
    if (!line.Valid())
      continue;
    const int n = int(line.P.size());
    std::vector<int> label(n, -1);
    for (int i = 0; i < n; ++i)
    {
      const ChainPoint& p = this->Locations[l][i];
      const std::vector<double>& cuts = this->ChainBreaks[p.Chain];
      // A point exactly at a cut (a branching point) belongs to the edge before it.
      int j = int(std::lower_bound(cuts.begin(), cuts.end(), p.Parameter) - cuts.begin()) - 1;
      j = std::clamp(j, 0, int(cuts.size()) - 2);
      const int raw = this->ChainBreakEdges[p.Chain][j];
      label[i] = raw >= 0 ? finalEdgeId[raw] : -1;
    }
    // Points on collapsed edges (now a node) and single points that flicker between two edges
    // near a junction belong to the edge before them.
    for (int i = 1; i < n; ++i)
    {
      if (label[i] < 0 || (i + 1 < n && label[i] != label[i - 1] && label[i + 1] == label[i - 1]))
        label[i] = label[i - 1];
    }
    for (int i = n - 2; i >= 0; --i)
    {
      if (label[i] < 0)
        label[i] = label[i + 1];
    }
    // Blanking (VMTK's convention): the points within the sphere of a junction (its radius)
    // form a tract of their own, marked by the junction's node id.
    std::vector<int> junction(n, -1);
    for (int i = 0; this->BlankJunctions && i < n; ++i)
    {
      const GraphEdge& edge = graph.Edges[label[i]];
      for (int node : { edge.StartNode, edge.EndNode })
      {
        const GraphNode& J = graph.Nodes[node];
        if (J.Type == NodeType::Junction && Distance(line.P[i], J.Position) < J.Radius)
          junction[i] = node;
      }
    }
    auto key = [&](int i) { return junction[i] >= 0 ? -2 - junction[i] : label[i]; };
    int first = 0;
    int tract = 0;
    for (int i = 1; i <= n; ++i)
    {
      if (i == n || key(i) != key(first))
      {
        CenterlineTract t;
        t.CenterlineId = int(l);
        t.TractId = tract++;
        t.EdgeId = junction[first] >= 0 ? -1 : label[first];
        t.JunctionId = junction[first];
        t.FirstPoint = line.Original[first];
        t.LastPoint = line.Original[std::min(i, n - 1)];
        graph.Tracts.push_back(t);
        first = i;
      }
    }
  }
}

VascularGraph GraphBuilder::Build(int rootId)
{
  std::vector<bool> processed(this->Lines.size(), false);
  std::size_t remaining = 0;
  for (std::size_t l = 0; l < this->Lines.size(); ++l)
  {
    processed[l] = !this->Lines[l].Valid();
    remaining += processed[l] ? 0 : 1;
    this->Locations[l].resize(this->Lines[l].P.size());
  }
  if (remaining == 0)
  {
    throw std::invalid_argument(
      "no centerline has two distinct points: the input holds no vessel geometry");
  }
  int root = rootId >= 0 ? rootId : this->ChooseRoot(processed);
  while (remaining > 0)
  {
    this->AddRoot(root);
    processed[root] = true;
    --remaining;
    // Paper: every centerline that intersects the kept geometry is split against it and
    // becomes a root in turn; repeat until no more centerlines intersect.
    for (bool progress = true; progress && remaining > 0;)
    {
      progress = false;
      for (std::size_t l = 0; l < this->Lines.size(); ++l)
      {
        if (!processed[l] && this->AddCenterline(int(l)))
        {
          processed[l] = true;
          --remaining;
          progress = true;
        }
      }
    }
    if (remaining > 0) // a disconnected centerline: a new component
      root = this->ChooseRoot(processed);
  }
  this->SplitChainsAtBranchingPoints();
  this->MergeShortBranches();
  return this->Assemble();
}
}

VascularGraph BuildCenterlineGraph(
  const std::vector<Centerline>& centerlines, const CenterlineGraphOptions& options)
{
  if (!(options.MinimumBranchLengthFactor >= 0.0) ||
    !std::isfinite(options.MinimumBranchLengthFactor))
  {
    throw std::invalid_argument(
      "MinimumBranchLengthFactor must be finite and >= 0 (paper: 2 to 4)");
  }
  const std::vector<CleanLine> lines = CleanCenterlines(centerlines);
  if (options.RootCenterlineId >= int(lines.size()))
  {
    throw std::invalid_argument("RootCenterlineId " + std::to_string(options.RootCenterlineId) +
      " is not a centerline: the input has " + std::to_string(lines.size()));
  }
  if (options.RootCenterlineId >= 0 && !lines[options.RootCenterlineId].Valid())
  {
    throw std::invalid_argument("the root centerline " + std::to_string(options.RootCenterlineId) +
      " has fewer than 2 distinct points");
  }
  GraphBuilder builder(lines, options);
  VascularGraph graph = builder.Build(options.RootCenterlineId);
  for (std::size_t l = 0; l < lines.size(); ++l)
  {
    if (!lines[l].Valid())
      graph.IgnoredCenterlines.push_back(int(l));
  }
  return graph;
}
}
