// vtkVoronoiCenterlines against VMTK's own centerlines with the same seeds (carotid closed with
// point-id seeds, carotid open-ended, Aneurisk C0015 and the SimVascular demo aorta with profile
// seeds): mean distance <= 0.2 x mean radius, Hausdorff <= 1 x mean radius, median radius
// difference <= 10%, and the same graph from vtkCenterlineGraphBuilder; bad input.
#include "vtkCenterlineGraphBuilder.h"
#include "vtkVoronoiCenterlines.h"

#include "ErrorCapture.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkLineSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkTubeFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const std::string Data = PAMTK_TEST_DATA_DIR;

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkSmartPointer<vtkPolyData> out;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".stl")
  {
    vtkNew<vtkSTLReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  }
  return out;
}

/// Distance from p to the nearest segment of any polyline of `lines`; `radius` receives the
/// radius interpolated there.
double DistanceToLines(const double p[3], vtkPolyData* lines, double* radius)
{
  vtkDataArray* r = lines->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  double best = 1e300;
  vtkCellArray* cells = lines->GetLines();
  cells->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  while (cells->GetNextCell(n, ids))
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double a[3], b[3];
      lines->GetPoint(ids[i], a);
      lines->GetPoint(ids[i + 1], b);
      double ab[3], ap[3], l2 = 0.0, t = 0.0;
      for (int d = 0; d < 3; ++d)
      {
        ab[d] = b[d] - a[d];
        ap[d] = p[d] - a[d];
        l2 += ab[d] * ab[d];
        t += ab[d] * ap[d];
      }
      t = l2 > 0.0 ? std::clamp(t / l2, 0.0, 1.0) : 0.0;
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d)
        d2 += (a[d] + t * ab[d] - p[d]) * (a[d] + t * ab[d] - p[d]);
      if (d2 < best)
      {
        best = d2;
        if (radius)
          *radius = (1.0 - t) * r->GetTuple1(ids[i]) + t * r->GetTuple1(ids[i + 1]);
      }
    }
  return std::sqrt(best);
}

/// The SimVascular model without its caps (ModelFaceID 3, 4, 5 are the planar inlet and outlet
/// faces; 1 and 2 the walls), so that its profiles are open, as VMTK was run on it.
vtkSmartPointer<vtkPolyData> WithoutCaps(vtkPolyData* model)
{
  vtkDataArray* face = model->GetCellData()->GetArray("ModelFaceID");
  auto walls = vtkSmartPointer<vtkPolyData>::New();
  walls->SetPoints(model->GetPoints());
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
    if (face->GetTuple1(c) <= 2.0)
    {
      model->GetCellPoints(c, ids);
      polys->InsertNextCell(ids);
    }
  walls->SetPolys(polys);
  return walls;
}

struct Comparison
{
  double Mean = 0.0, Hausdorff = 0.0, MedianRadius = 0.0, MeanRadius = 0.0;
};

Comparison Compare(vtkPolyData* ours, vtkPolyData* vmtk)
{
  Comparison c;
  vtkDataArray* r = vmtk->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  for (vtkIdType i = 0; i < vmtk->GetNumberOfPoints(); ++i)
    c.MeanRadius += r->GetTuple1(i) / vmtk->GetNumberOfPoints();
  vtkDataArray* ourRadius = ours->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  std::vector<double> radiusDifference;
  for (vtkIdType i = 0; i < ours->GetNumberOfPoints(); ++i)
  {
    double p[3], theirs = 0.0;
    ours->GetPoint(i, p);
    const double d = DistanceToLines(p, vmtk, &theirs);
    c.Mean += d / ours->GetNumberOfPoints();
    c.Hausdorff = std::max(c.Hausdorff, d);
    radiusDifference.push_back(std::abs(ourRadius->GetTuple1(i) - theirs) / theirs);
  }
  for (vtkIdType i = 0; i < vmtk->GetNumberOfPoints(); ++i)
  {
    double p[3];
    vmtk->GetPoint(i, p);
    c.Hausdorff = std::max(c.Hausdorff, DistanceToLines(p, ours, nullptr));
  }
  std::nth_element(radiusDifference.begin(), radiusDifference.begin() + radiusDifference.size() / 2,
    radiusDifference.end());
  c.MedianRadius = radiusDifference[radiusDifference.size() / 2];
  return c;
}

std::array<vtkIdType, 2> GraphSize(vtkPolyData* lines)
{
  vtkNew<vtkCenterlineGraphBuilder> graph;
  graph->SetInputData(lines);
  graph->Update();
  return { graph->GetOutput(0)->GetNumberOfCells(), graph->GetOutput(1)->GetNumberOfPoints() };
}

void CheckAgainstVmtk(const char* name, vtkVoronoiCenterlines* filter, const std::string& vmtkFile)
{
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(filter->GetExecutive()->Update()) << name;
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkPolyData* ours = filter->GetOutput();
  auto vmtk = Read(Data + "/" + vmtkFile);
  ASSERT_EQ(ours->GetNumberOfLines(), vmtk->GetNumberOfLines()) << name;
  const Comparison c = Compare(ours, vmtk);
  const auto ourGraph = GraphSize(ours), vmtkGraph = GraphSize(vmtk);
  std::cout << "measured: " << name << ": mean distance " << c.Mean / c.MeanRadius
            << " R, Hausdorff " << c.Hausdorff / c.MeanRadius << " R, median radius difference "
            << 100.0 * c.MedianRadius << "% (mean R " << c.MeanRadius << "); graph " << ourGraph[0]
            << " edges / " << ourGraph[1] << " nodes (VMTK's " << vmtkGraph[0] << " / "
            << vmtkGraph[1] << "); " << seconds << " s\n";
  EXPECT_LE(c.Mean, 0.2 * c.MeanRadius) << name;
  EXPECT_LE(c.Hausdorff, 1.0 * c.MeanRadius) << name;
  EXPECT_LE(c.MedianRadius, 0.10) << name;
  EXPECT_EQ(ourGraph, vmtkGraph) << name;
}
}

TEST(VoronoiCenterlines, CarotidClosedWithPointIdSeedsMatchesVmtk)
{
  auto surface = Read(Data + "/surfaces/aorta-surface.vtp");
  vtkNew<vtkVoronoiCenterlines> centerlines;
  centerlines->SetInputData(surface);
  centerlines->SetSeedSelection(vtkVoronoiCenterlines::POINT_IDS);
  centerlines->SetSourceSeedId(2334);
  centerlines->AddTargetSeedId(5561);
  centerlines->AddTargetSeedId(6131);
  CheckAgainstVmtk("carotid closed", centerlines, "carotid_closed_idlist_centerlines.vtp");
}

TEST(VoronoiCenterlines, OpenEndedSurfacesWithProfileSeedsMatchVmtk)
{
  struct Case
  {
    const char* Name;
    const char* Surface;
    const char* Vmtk;
  };
  for (const Case& c :
    { Case{ "carotid open ends", "aorta-surface-open-ends.stl",
        "carotid_openends_profiles_centerlines.vtp" },
      Case{ "Aneurisk C0015", "artery_C0015mod.vtp", "aneurisk_C0015mod_profiles_centerlines.vtp" },
      Case{ "SimVascular demo aorta", "data__vmtk__aorta.vtp",
        "svdemo_aorta_profiles_centerlines.vtp" } })
  {
    auto surface = Read(Data + "/surfaces/" + c.Surface);
    if (surface->GetCellData()->GetArray("ModelFaceID"))
      surface = WithoutCaps(surface);
    vtkNew<vtkVoronoiCenterlines> centerlines;
    centerlines->SetInputData(surface); // PROFILES: the largest opening is the source
    CheckAgainstVmtk(c.Name, centerlines, c.Vmtk);
  }
}

TEST(VoronoiCenterlines, BadInputIsAnError)
{
  vtkNew<vtkVoronoiCenterlines> centerlines;
  vtkNew<vtkPolyData> empty;
  centerlines->SetInputData(empty);
  EXPECT_EQ(centerlines->GetExecutive()->Update(), 0);
  // A closed surface in PROFILES mode: no open profile to seed from.
  centerlines->SetInputData(Read(Data + "/surfaces/aorta-surface.vtp"));
  EXPECT_EQ(centerlines->GetExecutive()->Update(), 0);
  // A seed id out of range.
  centerlines->SetSeedSelection(vtkVoronoiCenterlines::POINT_IDS);
  centerlines->SetSourceSeedId(10000000);
  centerlines->AddTargetSeedId(5561);
  EXPECT_EQ(centerlines->GetExecutive()->Update(), 0);
}

namespace
{
/// An open-ended tube along x (length 40, radius 3, 24 sides, 40 rings), triangulated.
vtkSmartPointer<vtkPolyData> OpenTube()
{
  vtkNew<vtkLineSource> line;
  line->SetPoint1(0, 0, 0);
  line->SetPoint2(40, 0, 0);
  line->SetResolution(40);
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputConnection(line->GetOutputPort());
  tube->SetRadius(3.0);
  tube->SetNumberOfSides(24);
  tube->CappingOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(tube->GetOutputPort());
  triangles->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(triangles->GetOutput());
  out->GetPointData()->Initialize(); // the tube's normals are not needed
  return out;
}
}

TEST(VoronoiCenterlines, NonFinitePointIsAnErrorNamingIt)
{
  // The tube itself: one centerline from end to end.
  vtkNew<vtkVoronoiCenterlines> centerlines;
  centerlines->SetInputData(OpenTube());
  ASSERT_EQ(centerlines->GetExecutive()->Update(), 1);
  ASSERT_EQ(centerlines->GetOutput()->GetNumberOfLines(), 1);

  // One point NaN, PROFILES seeding: this used to spin in CGAL's Delaunay insertion forever.
  auto tube = OpenTube();
  tube->GetPoints()->SetPoint(500, std::nan(""), 0.0, 0.0);
  centerlines->SetInputData(tube);
  auto errors = pamtk::testing::ErrorCapture::On(centerlines);
  EXPECT_EQ(centerlines->GetExecutive()->Update(), 0);
  EXPECT_TRUE(errors->ErrorContains("Point 500 of the input is not finite")) << errors->Errors;
  // An infinite coordinate, likewise.
  tube->GetPoints()->SetPoint(500, 1.0, HUGE_VAL, 0.0);
  tube->Modified();
  errors->Errors.clear();
  EXPECT_EQ(centerlines->GetExecutive()->Update(), 0);
  EXPECT_TRUE(errors->ErrorContains("Point 500 of the input is not finite")) << errors->Errors;

  // A closed sphere with one NaN point, POINT_IDS seeds: this used to return a 22-point line.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(10.0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(24);
  sphere->Update();
  vtkNew<vtkPolyData> ball;
  ball->DeepCopy(sphere->GetOutput());
  ball->GetPoints()->SetPoint(100, std::nan(""), std::nan(""), std::nan(""));
  vtkNew<vtkVoronoiCenterlines> fromIds;
  fromIds->SetInputData(ball);
  fromIds->SetSeedSelection(vtkVoronoiCenterlines::POINT_IDS);
  fromIds->SetSourceSeedId(0);
  fromIds->AddTargetSeedId(1);
  auto sphereErrors = pamtk::testing::ErrorCapture::On(fromIds);
  EXPECT_EQ(fromIds->GetExecutive()->Update(), 0);
  EXPECT_TRUE(sphereErrors->ErrorContains("Point 100 of the input is not finite"))
    << sphereErrors->Errors;
}
