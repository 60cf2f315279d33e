// vtkNetworkHemodynamics in a VTK pipeline: a steady known answer, the temporal output, errors.
#include "vtkCenterlineGraphBuilder.h"
#include "vtkCenterlineGraphMesher.h"
#include "vtkNetworkHemodynamics.h"

#include "ErrorCapture.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

namespace
{
/// A straight vessel along x, length L and radius r [mm], as a 1-cell graph.
vtkSmartPointer<vtkPolyData> StraightVessel(double L, double r, int points = 11)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(points);
  for (int i = 0; i < points; ++i)
    lines->InsertCellPoint(p->InsertNextPoint(L * i / (points - 1), 0, 0));
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("MeanRadius");
  radius->InsertNextValue(r);
  data->SetPoints(p);
  data->SetLines(lines);
  data->GetCellData()->AddArray(radius);
  return data;
}
}

TEST(NetworkHemodynamicsFilter, SteadyPoiseuilleDropPlusOutletResistance)
{
  // L = 100 mm, r = 3 mm, Q = 5 mL/s, R = 1e8 Pa s/m^3, stiff wall: p_in = (R + 8 pi mu L / S0^2)
  // Q.
  vtkNew<vtkNetworkHemodynamics> flow;
  flow->SetInputData(StraightVessel(100.0, 3.0));
  flow->SetDefaultWaveSpeed(50.0);
  flow->SetInletFlow(5e-6);
  flow->SetOutletResistance(1e8);
  flow->SetCardiacPeriod(0.25);
  flow->SetConvergenceTolerance(1e-6);
  flow->SetMaximumCycles(40);
  ASSERT_EQ(flow->GetExecutive()->Update(), 1);
  vtkPolyData* out = flow->GetOutput();
  const double S0 = M_PI * 9e-6, mu = 0.004, L = 0.1, Q = 5e-6;
  const double expected = (1e8 + 8.0 * M_PI * mu * L / (S0 * S0)) * Q;
  vtkDataArray* p = out->GetPointData()->GetArray("Pressure");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->GetTuple1(0), expected, 0.005 * expected);
  EXPECT_NEAR(p->GetTuple1(10), 1e8 * Q, 0.005 * 1e8 * Q);
  EXPECT_NEAR(out->GetPointData()->GetArray("Flow")->GetTuple1(5), Q, 1e-4 * Q);
  EXPECT_NEAR(out->GetFieldData()->GetArray("MeanVelocity")->GetTuple1(0), Q / S0, 1e-3 * Q / S0);
  vtkTable* table = vtkTable::SafeDownCast(flow->GetOutputDataObject(1));
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->GetNumberOfRows(), 50);
  EXPECT_NE(table->GetColumnByName("Pressure_0"), nullptr);
}

TEST(NetworkHemodynamicsFilter, TemporalOutputOnTheCarotidGraph)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(PAMTK_TEST_DATA_DIR "/aorta-centerline.vtp");
  vtkNew<vtkCenterlineGraphBuilder> graph;
  graph->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCenterlineGraphMesher> mesh;
  mesh->SetInputConnection(graph->GetOutputPort(0));
  vtkNew<vtkNetworkHemodynamics> flow;
  flow->SetInputConnection(mesh->GetOutputPort());
  flow->SetOutletModel(vtkNetworkHemodynamics::WINDKESSEL);
  flow->SetWindkesselR1(2e7);
  flow->SetWindkesselR2(2e8);
  flow->SetWindkesselC(1e-9);
  flow->SetInletFlow(6e-6);
  flow->SetNumberOfTimeSteps(20);
  flow->UpdateInformation();
  vtkInformation* info = flow->GetOutputInformation(0);
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 20);
  flow->UpdateTimeStep(0.5);
  vtkPolyData* out = flow->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetOutput()->GetNumberOfPoints());
  EXPECT_NEAR(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 0.5, 1e-12);
  // Mean flow: the common carotid carries what the two daughters carry (mass, 0.1%).
  vtkDataArray* mean = out->GetFieldData()->GetArray("MeanFlow");
  ASSERT_EQ(mean->GetNumberOfTuples(), 3);
  EXPECT_NEAR(mean->GetTuple1(0), 6e-6, 1e-3 * 6e-6);
  EXPECT_NEAR(
    mean->GetTuple1(1) + mean->GetTuple1(2), mean->GetTuple1(0), 1e-3 * mean->GetTuple1(0));
  const double in = out->GetFieldData()->GetArray("InflowVolume")->GetTuple1(0);
  const double outV = out->GetFieldData()->GetArray("OutflowVolume")->GetTuple1(0);
  EXPECT_NEAR(in, outV, 1e-3 * in);
}

TEST(NetworkHemodynamicsFilter, MoensKortewegWaveSpeedAndPressureInlet)
{
  // E = 400 kPa, h = 0.5 mm, r = 5 mm: c = sqrt(E h / (2 rho r)) = 4.364 m/s. A pressure inlet of
  // 2 kPa into a closed (Rt = 1) vessel: at rest everywhere the pressure is the inlet's.
  auto vessel = StraightVessel(100.0, 5.0);
  for (auto [name, value] : { std::pair{ "YoungModulus", 4e5 }, std::pair{ "WallThickness", 0.5 } })
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    vessel->GetCellData()->AddArray(a);
  }
  vtkNew<vtkNetworkHemodynamics> flow;
  flow->SetInputData(vessel);
  flow->SetInletQuantity(vtkNetworkHemodynamics::PRESSURE);
  flow->SetInletFlow(2000.0); // the inlet's value: a pressure here
  flow->SetOutletModel(vtkNetworkHemodynamics::REFLECTION);
  flow->SetOutletReflection(1.0);
  flow->SetCardiacPeriod(0.5);
  flow->SetMaximumCycles(60);
  ASSERT_EQ(flow->GetExecutive()->Update(), 1);
  vtkDataArray* p = flow->GetOutput()->GetPointData()->GetArray("Pressure");
  EXPECT_NEAR(p->GetTuple1(10), 2000.0, 0.01 * 2000.0);
  // The area follows the exp/ln law with c = 4.364 m/s: S / S0 = 1 + ln(1 + p / (rho c^2)).
  const double c = std::sqrt(4e5 * 0.5e-3 / (2.0 * 1050.0 * 5e-3));
  const double expected = M_PI * 25e-6 * (1.0 + std::log1p(2000.0 / (1050.0 * c * c)));
  EXPECT_NEAR(
    flow->GetOutput()->GetPointData()->GetArray("Area")->GetTuple1(5), expected, 1e-3 * expected);
}

TEST(NetworkHemodynamicsFilter, BadInputFailsCleanly)
{
  auto fails = [](vtkPolyData* input)
  {
    vtkNew<vtkNetworkHemodynamics> flow;
    flow->SetInputData(input);
    vtkObject::GlobalWarningDisplayOff();
    const int ok = flow->GetExecutive()->Update();
    vtkObject::GlobalWarningDisplayOn();
    return ok == 0;
  };
  vtkNew<vtkPolyData> empty;
  EXPECT_TRUE(fails(empty));
  auto noRadius = StraightVessel(100, 3);
  noRadius->GetCellData()->RemoveArray("MeanRadius");
  EXPECT_TRUE(fails(noRadius));
  auto negative = StraightVessel(100, 3);
  negative->GetCellData()->GetArray("MeanRadius")->SetTuple1(0, -1.0);
  EXPECT_TRUE(fails(negative));
  auto nan = StraightVessel(100, 3);
  nan->GetCellData()->GetArray("MeanRadius")->SetTuple1(0, std::nan(""));
  EXPECT_TRUE(fails(nan));
  auto badSpeed = StraightVessel(100, 3);
  vtkNew<vtkDoubleArray> c;
  c->SetName("WaveSpeed");
  c->InsertNextValue(-2.0);
  badSpeed->GetCellData()->AddArray(c);
  EXPECT_TRUE(fails(badSpeed));
}

TEST(NetworkHemodynamicsFilter, InletTableLongerThanThePeriodIsAnError)
{
  // -0.3 .. 0.9 s with T = 1 s: the span is 1.2 s; the filter used to cut it at t0 + T silently.
  vtkNew<vtkTable> inflow;
  vtkNew<vtkDoubleArray> t, q;
  t->SetName("Time");
  q->SetName("Flow");
  for (int i = 0; i <= 12; ++i)
  {
    t->InsertNextValue(-0.3 + 0.1 * i);
    q->InsertNextValue(5e-6 * (1.0 + 0.5 * std::sin(2.0 * M_PI * 0.1 * i)));
  }
  inflow->AddColumn(t);
  inflow->AddColumn(q);
  vtkNew<vtkNetworkHemodynamics> flow;
  flow->SetInputData(StraightVessel(100, 3));
  flow->SetInputData(1, inflow);
  auto errors = pamtk::testing::ErrorCapture::On(flow);
  EXPECT_EQ(flow->GetExecutive()->Update(), 0);
  EXPECT_TRUE(errors->ErrorContains("starts at t = -0.3")) << errors->Errors;
  // Shifted to 0 .. 1.2 s: now too long for the period.
  for (int i = 0; i <= 12; ++i)
    t->SetValue(i, 0.1 * i);
  t->Modified();
  inflow->Modified();
  errors->Errors.clear();
  EXPECT_EQ(flow->GetExecutive()->Update(), 0);
  EXPECT_TRUE(errors->ErrorContains("spans 1.2")) << errors->Errors;
  EXPECT_TRUE(errors->ErrorContains("period of 1.0")) << errors->Errors;
}

TEST(NetworkHemodynamicsFilter, PartWithoutInletIsAnError)
{
  // Part one: a vessel from an inlet to an outlet. Part two, disconnected: two vessels leaving
  // one junction for two outlets, so that no vessel of it starts at a free end (no inlet).
  vtkNew<vtkPolyData> graph;
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> lines;
  const vtkIdType a[2] = { p->InsertNextPoint(0, 0, 0), p->InsertNextPoint(100, 0, 0) };
  lines->InsertNextCell(2, a);
  const vtkIdType j = p->InsertNextPoint(0, 50, 0);
  const vtkIdType b[2] = { j, p->InsertNextPoint(100, 50, 0) };
  const vtkIdType c[2] = { j, p->InsertNextPoint(100, 80, 0) };
  lines->InsertNextCell(2, b);
  lines->InsertNextCell(2, c);
  graph->SetPoints(p);
  graph->SetLines(lines);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("MeanRadius");
  for (int i = 0; i < 3; ++i)
    radius->InsertNextValue(3.0);
  graph->GetCellData()->AddArray(radius);
  vtkNew<vtkNetworkHemodynamics> flow;
  flow->SetInputData(graph);
  auto errors = pamtk::testing::ErrorCapture::On(flow);
  EXPECT_EQ(flow->GetExecutive()->Update(), 0);
  EXPECT_TRUE(errors->ErrorContains("no inlet and would stay at rest")) << errors->Errors;
  EXPECT_TRUE(errors->ErrorContains("2 vessel(s): 1 (vessel 1), 2 (vessel 2)")) << errors->Errors;
}

TEST(NetworkHemodynamicsFilter, SvOneDSolverDeck)
{
  // svOneDSolver's tube_r.in as the filter's input (no graph): its analytical inlet pressure
  // 11005.30965 dyn/cm^2, the segment's statistics and samples, one saved time.
  vtkNew<vtkNetworkHemodynamics> flow;
  flow->SetDeckFileName(PAMTK_SVONED_CASES "/tube_r.in");
  ASSERT_EQ(flow->GetExecutive()->Update(), 1);
  vtkPolyData* out = flow->GetOutput();
  EXPECT_EQ(out->GetNumberOfLines(), 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 51);
  const double pin = out->GetPointData()->GetArray("Pressure")->GetTuple1(0);
  EXPECT_NEAR(pin, 1100.530965, 1e-3 * 1100.530965);
  vtkDataArray* stats = out->GetFieldData()->GetArray("SegmentEndStatistics");
  ASSERT_NE(stats, nullptr);
  EXPECT_EQ(stats->GetNumberOfComponents(), 12);
  EXPECT_NEAR(stats->GetComponent(0, 0), pin, 1e-9 * pin); // the inlet's mean, steady
  EXPECT_NEAR(stats->GetComponent(0, 9), 1e-4, 1e-8);      // the outlet's mean flow
  auto* samples = vtkTable::SafeDownCast(flow->GetOutputDataObject(1));
  ASSERT_NE(samples, nullptr);
  EXPECT_NE(samples->GetColumnByName("seg0_outlet_Pressure"), nullptr);
  flow->UpdateInformation();
  vtkInformation* info = flow->GetOutputInformation(0);
  EXPECT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 1); // steady: its end

  // The coronary tree's CORONARY outlets run (implicit, the default for a deck): 86 segments.
  vtkNew<vtkNetworkHemodynamics> coronary;
  coronary->SetDeckFileName(
    PAMTK_SVONED_CASES "/Left_coronary_inlet_pressure_wave_outlet_coronary.in");
  coronary->Update();
  EXPECT_EQ(coronary->GetOutput()->GetNumberOfLines(), 86);
  // A deck pamtk cannot run (a BRANCH_* minor loss): the keyword and line named, RequestData
  // fails.
  std::string text;
  {
    std::ifstream in(PAMTK_SVONED_CASES "/tube_r.in");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  text.replace(text.find("MAT1 NONE"), 9, "MAT1 BRANCH_THROUGH_DIVIDING");
  const std::string lossy = PAMTK_TEST_OUTPUT_DIR "/branch_loss.in";
  std::ofstream(lossy) << text;
  vtkNew<vtkNetworkHemodynamics> branch;
  branch->SetDeckFileName(lossy.c_str());
  auto errors = pamtk::testing::ErrorCapture::On(branch);
  EXPECT_EQ(branch->GetExecutive()->Update(), 0);
  EXPECT_TRUE(errors->ErrorContains("BRANCH_THROUGH_DIVIDING")) << errors->Errors;
  EXPECT_TRUE(errors->ErrorContains("line 6")) << errors->Errors;
  vtkNew<vtkNetworkHemodynamics> missing;
  missing->SetDeckFileName("/nonexistent/deck.in");
  auto missed = pamtk::testing::ErrorCapture::On(missing);
  EXPECT_EQ(missing->GetExecutive()->Update(), 0);
  EXPECT_TRUE(missed->ErrorContains("cannot open the deck")) << missed->Errors;
}
