// The VTK adapters on real VMTK centerlines, against VMTK's own outputs.
#include "vtkCenterlineGraphBuilder.h"
#include "vtkCenterlineGraphMesher.h"

#include "SyntheticCenterlines.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> Read(const std::string& name)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(PAMTK_TEST_DATA_DIR) + "/" + name).c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  EXPECT_GT(data->GetNumberOfPoints(), 0) << name;
  return data;
}

struct Graph
{
  vtkSmartPointer<vtkPolyData> Edges, Nodes, Tracts;
};

Graph BuildGraph(vtkPolyData* centerlines)
{
  vtkNew<vtkCenterlineGraphBuilder> builder;
  builder->SetInputData(centerlines);
  builder->Update();
  return { builder->GetGraphOutput(), builder->GetNodesOutput(), builder->GetTractsOutput() };
}

int Count(vtkPolyData* nodes, int type)
{
  vtkDataArray* t = nodes->GetPointData()->GetArray("NodeType");
  int n = 0;
  for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
    n += int(t->GetTuple1(i)) == type ? 1 : 0;
  return n;
}

std::vector<vtkIdType> CellPoints(vtkPolyData* data, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  data->GetCellPoints(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

double Distance(const double a[3], const double b[3])
{
  return std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
}

/// Distance between two points of a data set (GetPoint's buffer is shared: copy first).
double PointDistance(vtkPolyData* data, vtkIdType i, vtkIdType j)
{
  double a[3], b[3];
  data->GetPoint(i, a);
  data->GetPoint(j, b);
  return Distance(a, b);
}

/// Topology and the shared-node contract common to every real case.
void ExpectBifurcation(const Graph& g)
{
  ASSERT_EQ(g.Edges->GetNumberOfCells(), 3);
  ASSERT_EQ(g.Nodes->GetNumberOfPoints(), 4);
  EXPECT_EQ(Count(g.Nodes, 0), 1) << "one inlet";
  EXPECT_EQ(Count(g.Nodes, 1), 2) << "two outlets";
  EXPECT_EQ(Count(g.Nodes, 2), 1) << "one junction";
  // Every edge starts and ends at its node's point id; the junction id is shared by 3 edges.
  vtkDataArray* start = g.Edges->GetCellData()->GetArray("StartNodeId");
  vtkDataArray* end = g.Edges->GetCellData()->GetArray("EndNodeId");
  std::map<vtkIdType, int> uses;
  for (vtkIdType e = 0; e < 3; ++e)
  {
    const std::vector<vtkIdType> ids = CellPoints(g.Edges, e);
    EXPECT_EQ(ids.front(), vtkIdType(start->GetTuple1(e)));
    EXPECT_EQ(ids.back(), vtkIdType(end->GetTuple1(e)));
    ++uses[ids.front()];
    ++uses[ids.back()];
  }
  const vtkIdType junction = vtkIdType(start->GetTuple1(1)) == vtkIdType(start->GetTuple1(2))
    ? vtkIdType(start->GetTuple1(1))
    : vtkIdType(end->GetTuple1(0));
  EXPECT_EQ(uses[junction], 3) << "the junction point id is shared by all three edges";
}
}

class RealBifurcations : public ::testing::TestWithParam<std::string>
{
};

TEST_P(RealBifurcations, MatchesVmtkMergedCenterlinesAndBifurcationOrigin)
{
  const std::string name = GetParam();
  vtkSmartPointer<vtkPolyData> centerlines = Read(name + "_centerlines.vtp");
  const Graph g = BuildGraph(centerlines);
  ExpectBifurcation(g);

  // The junction lies within 1.5 parent radii of VMTK's bifurcation origin.
  vtkSmartPointer<vtkPolyData> reference = Read(name + "_bifurcationrefs.vtp");
  double origin[3], junction[3];
  reference->GetPoint(0, origin);
  vtkIdType j = 0;
  for (; j < g.Nodes->GetNumberOfPoints(); ++j)
    if (g.Nodes->GetPointData()->GetArray("NodeType")->GetTuple1(j) == 2)
      break;
  g.Nodes->GetPoint(j, junction);
  const double parentRadius =
    g.Edges->GetCellData()->GetArray("MeanRadius")->GetTuple1(0); // edge 0 is the inlet edge
  EXPECT_LE(Distance(junction, origin), 1.5 * parentRadius)
    << "junction " << Distance(junction, origin) << " from the origin, parent radius "
    << parentRadius;

  // Each edge's length within max(5%, 1 radius) of the VMTK merged line with the same far end.
  vtkSmartPointer<vtkPolyData> merged = Read(name + "_merged.vtp");
  ASSERT_EQ(merged->GetNumberOfCells(), 3);
  for (vtkIdType e = 0; e < 3; ++e)
  {
    const std::vector<vtkIdType> ids = CellPoints(g.Edges, e);
    const bool startsAtInlet =
      g.Nodes->GetPointData()->GetArray("NodeType")->GetTuple1(ids.front()) == 0;
    double farEnd[3];
    g.Edges->GetPoint(startsAtInlet ? ids.front() : ids.back(), farEnd);
    double best = 1e300, bestLength = 0.0;
    for (vtkIdType m = 0; m < 3; ++m)
    {
      const std::vector<vtkIdType> mids = CellPoints(merged, m);
      double length = 0.0;
      for (std::size_t i = 1; i < mids.size(); ++i)
        length += PointDistance(merged, mids[i - 1], mids[i]);
      for (vtkIdType id : { mids.front(), mids.back() })
      {
        const double d = Distance(merged->GetPoint(id), farEnd);
        if (d < best)
        {
          best = d;
          bestLength = length;
        }
      }
    }
    const double length = g.Edges->GetCellData()->GetArray("Length")->GetTuple1(e);
    const double radius = g.Edges->GetCellData()->GetArray("MeanRadius")->GetTuple1(e);
    EXPECT_LE(std::abs(length - bestLength), std::max(0.05 * bestLength, radius))
      << name << " edge " << e << ": length " << length << ", VMTK merged " << bestLength
      << ", radius " << radius;
  }
}

INSTANTIATE_TEST_SUITE_P(Vmtk, RealBifurcations,
  ::testing::Values("carotid_closed_idlist", "carotid_openends_profiles",
    "aneurisk_C0015mod_profiles", "svdemo_aorta_profiles"));

TEST(CenterlineGraphBuilder, VmtkTestDataCarotid)
{
  vtkSmartPointer<vtkPolyData> centerlines = Read("aorta-centerline.vtp");
  const Graph g = BuildGraph(centerlines);
  ExpectBifurcation(g);
  vtkSmartPointer<vtkPolyData> reference = Read("aorta-centerline-referencesystem.vtp");
  double origin[3], junction[3];
  reference->GetPoint(0, origin);
  for (vtkIdType j = 0; j < 4; ++j)
    if (g.Nodes->GetPointData()->GetArray("NodeType")->GetTuple1(j) == 2)
      g.Nodes->GetPoint(j, junction);
  const double parentRadius = g.Edges->GetCellData()->GetArray("MeanRadius")->GetTuple1(0);
  EXPECT_LE(Distance(junction, origin), 1.5 * parentRadius);

  // Tracts (output 2) against vmtkbranchextractor's on the same centerlines: the same arrays,
  // the same pattern (group ids up to their numbering), tract boundaries within one radius.
  vtkPolyData* tracts = g.Tracts;
  vtkSmartPointer<vtkPolyData> vmtk = Read("aorta-centerline-branches.vtp");
  ASSERT_EQ(tracts->GetNumberOfCells(), vmtk->GetNumberOfCells());
  ASSERT_NE(tracts->GetPointData()->GetArray("MaximumInscribedSphereRadius"), nullptr);
  std::map<int, int> ourNumbering, vmtkNumbering; // group id -> order of first appearance
  for (vtkIdType t = 0; t < tracts->GetNumberOfCells(); ++t)
  {
    for (const char* name : { "CenterlineIds", "TractIds", "Blanking" })
    {
      ASSERT_NE(tracts->GetCellData()->GetArray(name), nullptr) << name;
      EXPECT_EQ(tracts->GetCellData()->GetArray(name)->GetTuple1(t),
        vmtk->GetCellData()->GetArray(name)->GetTuple1(t))
        << name << " of tract " << t;
    }
    const int ours = int(tracts->GetCellData()->GetArray("GroupIds")->GetTuple1(t));
    const int theirs = int(vmtk->GetCellData()->GetArray("GroupIds")->GetTuple1(t));
    ourNumbering.emplace(ours, int(ourNumbering.size()));
    vmtkNumbering.emplace(theirs, int(vmtkNumbering.size()));
    EXPECT_EQ(ourNumbering[ours], vmtkNumbering[theirs]) << "group pattern at tract " << t;
    const std::vector<vtkIdType> a = CellPoints(tracts, t), b = CellPoints(vmtk, t);
    double x[3], y[3];
    tracts->GetPoint(a.back(), x);
    vmtk->GetPoint(b.back(), y);
    const double r =
      vmtk->GetPointData()->GetArray("MaximumInscribedSphereRadius")->GetTuple1(b.back());
    EXPECT_LE(Distance(x, y), r) << "end of tract " << t;
  }
}

TEST(CenterlineGraphBuilder, RadiusArrayNameIsSettable)
{
  vtkSmartPointer<vtkPolyData> centerlines = Read("aorta-centerline.vtp");
  vtkNew<vtkPolyData> renamed;
  renamed->DeepCopy(centerlines);
  renamed->GetPointData()->GetArray("MaximumInscribedSphereRadius")->SetName("Radius");
  vtkNew<vtkCenterlineGraphBuilder> builder;
  builder->SetInputData(renamed);
  builder->SetRadiusArrayName("Radius");
  builder->Update();
  EXPECT_EQ(builder->GetGraphOutput()->GetNumberOfCells(), 3);
  EXPECT_NE(builder->GetGraphOutput()->GetPointData()->GetArray("Radius"), nullptr);
}

namespace
{
/// Runs the builder and returns RequestData's success (errors are expected: silenced).
bool Runs(vtkPolyData* input, const char* radiusName = "MaximumInscribedSphereRadius")
{
  vtkNew<vtkCenterlineGraphBuilder> builder;
  builder->SetInputData(input);
  builder->SetRadiusArrayName(radiusName);
  vtkObject::GlobalWarningDisplayOff();
  const bool ok = builder->GetExecutive()->Update() != 0;
  vtkObject::GlobalWarningDisplayOn();
  return ok;
}

vtkSmartPointer<vtkPolyData> Line(const std::vector<std::array<double, 4>>& xyzr)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("MaximumInscribedSphereRadius");
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(vtkIdType(xyzr.size()));
  for (const auto& p : xyzr)
  {
    lines->InsertCellPoint(points->InsertNextPoint(p[0], p[1], p[2]));
    radius->InsertNextValue(p[3]);
  }
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetPointData()->AddArray(radius);
  return data;
}
}

TEST(CenterlineGraphBuilder, BadInputFailsCleanly)
{
  vtkNew<vtkPolyData> empty;
  EXPECT_FALSE(Runs(empty));
  auto good = Line({ { 0, 0, 0, 1 }, { 1, 0, 0, 1 }, { 2, 0, 0, 1 } });
  EXPECT_TRUE(Runs(good));
  EXPECT_FALSE(Runs(good, "NoSuchArray"));
  EXPECT_FALSE(Runs(Line({ { 0, 0, 0, 1 }, { 1, 0, 0, std::nan("") } })));
  EXPECT_FALSE(Runs(Line({ { 0, 0, 0, 1 }, { 1, 0, 0, -2 } })));
  EXPECT_FALSE(Runs(Line({ { 0, 0, 0, 1 }, { std::nan(""), 0, 0, 1 } })));
  EXPECT_FALSE(Runs(Line({ { 0, 0, 0, 1 } }))) << "a single point is no vessel";
  EXPECT_TRUE(Runs(Line({ { 0, 0, 0, 1 }, { 0, 0, 0, 1 }, { 1, 0, 0, 1 } })))
    << "repeated points are dropped";
}

TEST(CenterlineGraphMesher, SpacingCountsAndSharedNodes)
{
  vtkSmartPointer<vtkPolyData> centerlines = Read("aorta-centerline.vtp");
  vtkNew<vtkCenterlineGraphBuilder> builder;
  builder->SetInputData(centerlines);
  vtkNew<vtkCenterlineGraphMesher> mesher;
  mesher->SetInputConnection(builder->GetOutputPort(0));
  mesher->SetMaximumSpacing(2.0);
  mesher->Update();
  vtkPolyData* mesh = mesher->GetOutput();
  vtkPolyData* graph = builder->GetGraphOutput();
  ASSERT_EQ(mesh->GetNumberOfCells(), graph->GetNumberOfCells());
  vtkDataArray* length = mesh->GetCellData()->GetArray("Length");
  vtkDataArray* spacing = mesh->GetCellData()->GetArray("NodeSpacing");
  ASSERT_NE(length, nullptr);
  ASSERT_NE(spacing, nullptr);
  vtkIdType expectedPoints = 4; // the graph's nodes
  for (vtkIdType e = 0; e < mesh->GetNumberOfCells(); ++e)
  {
    const std::vector<vtkIdType> ids = CellPoints(mesh, e);
    const int n = int(std::ceil(length->GetTuple1(e) / 2.0));
    EXPECT_EQ(int(ids.size()) - 1, n) << "segments of edge " << e;
    EXPECT_LE(spacing->GetTuple1(e), 2.0);
    EXPECT_NEAR(spacing->GetTuple1(e), length->GetTuple1(e) / n, 1e-9);
    for (std::size_t i = 1; i < ids.size(); ++i)
      EXPECT_NEAR(PointDistance(mesh, ids[i - 1], ids[i]), spacing->GetTuple1(e),
        0.05 * spacing->GetTuple1(e))
        << "chords of a curved edge";
    // The graph's node point ids are kept.
    EXPECT_EQ(ids.front(), CellPoints(graph, e).front());
    EXPECT_EQ(ids.back(), CellPoints(graph, e).back());
    expectedPoints += vtkIdType(ids.size()) - 2;
  }
  EXPECT_EQ(mesh->GetNumberOfPoints(), expectedPoints);
  ASSERT_NE(mesh->GetPointData()->GetArray("Abscissa"), nullptr);
  ASSERT_NE(mesh->GetPointData()->GetArray("MaximumInscribedSphereRadius"), nullptr);
}

TEST(CenterlineGraphMesher, TaperedEdgeAndAbscissa)
{
  // A straight edge 0 -> 10 along x, radius 3 -> 1 linearly.
  auto edge = Line({ { 0, 0, 0, 3 }, { 4, 0, 0, 2.2 }, { 10, 0, 0, 1 } });
  vtkNew<vtkCenterlineGraphMesher> mesher;
  mesher->SetInputData(edge);
  mesher->SetMaximumSpacing(0.45);
  mesher->Update();
  vtkPolyData* mesh = mesher->GetOutput();
  EXPECT_EQ(mesh->GetNumberOfPoints(), 24); // ceil(10 / 0.45) = 23 segments
  vtkDataArray* r = mesh->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* s = mesh->GetPointData()->GetArray("Abscissa");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const double x = mesh->GetPoint(i)[0];
    EXPECT_NEAR(r->GetTuple1(i), 3.0 - 0.2 * x, 1e-12);
    EXPECT_NEAR(s->GetTuple1(i), x, 1e-12) << "abscissa from the inlet";
  }
}

TEST(CenterlineGraphMesher, CarriesInputPointDataAlong)
{
  // A point array other than the radius (e.g. outlet resistances on the nodes, or a pressure)
  // is copied at the nodes and interpolated linearly in between.
  auto edge = Line({ { 0, 0, 0, 3 }, { 4, 0, 0, 2.2 }, { 10, 0, 0, 1 } });
  vtkNew<vtkDoubleArray> value;
  value->SetName("Value");
  for (double v : { 5.0, 13.0, 25.0 }) // 5 + 2 x
    value->InsertNextValue(v);
  edge->GetPointData()->AddArray(value);
  vtkNew<vtkCenterlineGraphMesher> mesher;
  mesher->SetInputData(edge);
  mesher->SetMaximumSpacing(0.45);
  mesher->Update();
  vtkDataArray* out = mesher->GetOutput()->GetPointData()->GetArray("Value");
  ASSERT_NE(out, nullptr);
  for (vtkIdType i = 0; i < mesher->GetOutput()->GetNumberOfPoints(); ++i)
    EXPECT_NEAR(out->GetTuple1(i), 5.0 + 2.0 * mesher->GetOutput()->GetPoint(i)[0], 1e-12);
}

TEST(CenterlineGraphMesher, BadInputFailsCleanly)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkCenterlineGraphMesher> mesher;
  mesher->SetInputData(empty);
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);
  auto edge = Line({ { 0, 0, 0, 3 }, { 10, 0, 0, 1 } });
  mesher->SetInputData(edge);
  mesher->SetRadiusArrayName("Missing");
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();
}
