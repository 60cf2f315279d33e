#include "vtkNetworkHemodynamics.h"

#include "pamtkInputChecks.h"

#include "GraphNetwork.h"
#include "NetworkSolver.h"
#include "PeriodicSimulation.h"
#include "PhysicalConstants.h"
#include "SvOneDDeck.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace pamtk::hemo;

vtkStandardNewMacro(vtkNetworkHemodynamics);

/// The last run: the model, the edges' geometry and the last cycle.
struct vtkNetworkHemodynamics::Simulation
{
  Network Net;
  std::vector<std::vector<vtkIdType>> EdgePoints; // input point ids of each vessel
  std::vector<std::vector<double>> EdgeAbscissa;  // their arc length from the start [m]
  CycleResult Cycle;
  double Period = 1.0; // the cycle's length [s] (a deck's inlet table; a graph's CardiacPeriod)
  // A deck's run: its geometry, every saved sample at the segments' ends, their statistics.
  vtkSmartPointer<vtkPolyData> Geometry;
  pamtk::hemo::svoned::DeckResult Deck;
  bool FromDeck = false;
  bool Phases = false; // a deck run until periodic: its output times are the cycle's phases
};

vtkNetworkHemodynamics::vtkNetworkHemodynamics()
  : Density(pamtk::BloodDensity)
  , Viscosity(pamtk::BloodViscosity)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInletTimeArrayName("Time");
  this->SetInletFlowArrayName("Flow");
}

vtkNetworkHemodynamics::~vtkNetworkHemodynamics()
{
  this->SetDeckFileName(nullptr);
  this->SetDeckOutputFileName(nullptr);
  this->SetInletTimeArrayName(nullptr);
  this->SetInletFlowArrayName(nullptr);
}

int vtkNetworkHemodynamics::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // not with a deck (RequestData checks)
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkNetworkHemodynamics::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkNetworkHemodynamics::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The output times: NumberOfTimeSteps times within the last cardiac cycle; a deck's: the
  // saved times of its last cycle (a steady deck: its end time).
  std::vector<double> times(this->NumberOfTimeSteps);
  for (int j = 0; j < this->NumberOfTimeSteps; ++j)
    times[j] = this->CardiacPeriod * j / this->NumberOfTimeSteps;
  if (this->DeckFileName && *this->DeckFileName)
  {
    try
    {
      const svoned::DeckModel m = svoned::ToNetwork(svoned::ReadDeckFile(this->DeckFileName));
      const long samples = std::max(1L, long(std::llround(m.EndTime / m.SaveInterval)));
      times.clear();
      // Run until periodic, the end is not known before the run: the times within the last
      // cycle (0, T], as for a graph.
      const bool phases = this->DeckUntilPeriodic && !m.Steady && m.Period > 0;
      const long cycle = phases ? std::max(1L, long(std::llround(m.Period / m.SaveInterval))) : 0;
      for (long s = 1; phases && s <= cycle; ++s)
        times.push_back(m.Period * double(s) / double(cycle));
      for (long s = 1; !phases && s <= samples; ++s)
      {
        const double t = m.EndTime * double(s) / double(samples);
        if (m.Steady ? s == samples : t > m.EndTime - m.Period + 1e-12)
          times.push_back(t);
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("The svOneDSolver deck: " << e.what());
      return 0;
    }
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), int(times.size()));
  const double range[2] = { times.front(), times.back() };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

namespace
{
double PointValue(vtkPolyData* input, const char* name, vtkIdType point, double fallback)
{
  vtkDataArray* a = input->GetPointData()->GetArray(name);
  return a ? a->GetTuple1(point) : fallback;
}

vtkSmartPointer<vtkDoubleArray> Named(const std::string& name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfTuples(n);
  return a;
}
}

bool vtkNetworkHemodynamics::NetworkOptions(vtkTable* inletTable, GraphNetworkOptions& o)
{
  o.Density = this->Density;
  o.FrictionLaw.Type =
    this->FrictionModel == PROFILE_FRICTION ? FrictionType::Profile : FrictionType::Paper;
  o.FrictionLaw.Nu = this->Viscosity / this->Density;
  o.FrictionLaw.Gamma = this->VelocityProfileGamma;
  o.Wall = this->WallLaw == BETA ? WallLawType::Beta
    : this->WallLaw == OLUFSEN   ? WallLawType::Olufsen
                                 : WallLawType::ExpLn;
  o.ReferencePressure = this->ReferencePressure;
  o.DefaultWaveSpeed = this->DefaultWaveSpeed;
  o.CellSize = this->CellSize * this->LengthUnit;
  o.Inlet = this->InletQuantity == VELOCITY ? InletQuantity::Velocity
    : this->InletQuantity == PRESSURE       ? InletQuantity::Pressure
                                            : InletQuantity::Flow;
  if (inletTable)
  {
    vtkDataArray* t =
      vtkArrayDownCast<vtkDataArray>(inletTable->GetColumnByName(this->InletTimeArrayName));
    vtkDataArray* q =
      vtkArrayDownCast<vtkDataArray>(inletTable->GetColumnByName(this->InletFlowArrayName));
    if (!t || !q)
    {
      vtkErrorMacro("The inlet table has no numeric columns '"
        << this->InletTimeArrayName << "' and '" << this->InletFlowArrayName << "'.");
      return false;
    }
    for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
    {
      o.InletTable.Times.push_back(t->GetTuple1(i));
      o.InletTable.Values.push_back(q->GetTuple1(i));
    }
  }
  else
  {
    o.InletTable.Times = { 0.0 };
    o.InletTable.Values = { this->InletFlow };
  }
  o.InletTable.Period = this->CardiacPeriod;
  o.Outlet = this->OutletModel == REFLECTION ? OutletModel::Reflection
    : this->OutletModel == WINDKESSEL        ? OutletModel::Windkessel
                                             : OutletModel::Resistance;
  o.OutletResistance = this->OutletResistance;
  o.WindkesselR1 = this->WindkesselR1;
  o.WindkesselR2 = this->WindkesselR2;
  o.WindkesselC = this->WindkesselC;
  o.OutletReflection = this->OutletReflection;
  o.VenousPressure = this->VenousPressure;
  o.TotalPressureJunctions = this->JunctionPressure == TOTAL_PRESSURE;
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
  o.OutletValue = [input](long long p, const std::string& name, double fallback)
  { return PointValue(input, name.c_str(), vtkIdType(p), fallback); };
  return true;
}

void vtkNetworkHemodynamics::GraphVessels(vtkPolyData* input, vtkDataArray* radius,
  std::vector<GraphVessel>& vessels, std::vector<std::vector<vtkIdType>>& edgePoints)
{
  // Lengths are scaled by LengthUnit, the rest is SI.
  const std::pair<const char*, double> arrays[] = { { "Length", this->LengthUnit },
    { "StenosisDiameterFactor", 1.0 }, { "StenosisResistanceFactor", 1.0 }, { "YoungModulus", 1.0 },
    { "WallThickness", this->LengthUnit }, { "WaveSpeed", 1.0 }, { "Beta", 1.0 },
    { "StartResistance", 1.0 }, { "EndResistance", 1.0 }, { "StenosisExpansionCoefficient", 1.0 } };
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = input->GetLines();
  lines->InitTraversal();
  for (vtkIdType cell = 0; lines->GetNextCell(ids); ++cell)
  {
    // Line cells come after vertex cells in vtkPolyData's cell ids.
    const vtkIdType cellId = input->GetNumberOfVerts() + cell;
    GraphVessel v;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      std::array<double, 3> x;
      input->GetPoint(ids->GetId(i), x.data());
      for (double& c : x)
        c *= this->LengthUnit;
      v.Points.push_back(ids->GetId(i));
      v.Positions.push_back(x);
    }
    v.Values["Radius"] = radius->GetTuple1(cellId) * this->LengthUnit;
    for (const auto& [name, unit] : arrays)
      if (vtkDataArray* a = input->GetCellData()->GetArray(name))
        v.Values[name] = a->GetTuple1(cellId) * unit;
    vessels.push_back(std::move(v));
    edgePoints.emplace_back(ids->begin(), ids->end());
  }
}

std::unique_ptr<vtkNetworkHemodynamics::Simulation> vtkNetworkHemodynamics::Simulate(
  vtkPolyData* input, vtkTable* inletTable)
{
  auto sim = std::make_unique<Simulation>();
  vtkDataArray* radius = input->GetCellData()->GetArray("ReferenceRadius");
  if (!radius)
    radius = input->GetCellData()->GetArray("MeanRadius");
  if (!radius)
  {
    vtkErrorMacro("The input has no cell array `ReferenceRadius` or `MeanRadius`: give each vessel "
                  "its radius (vtkCenterlineGraphBuilder writes MeanRadius).");
    return nullptr;
  }
  GraphNetworkOptions options;
  if (!this->NetworkOptions(inletTable, options))
    return nullptr;
  std::vector<GraphVessel> vessels;
  this->GraphVessels(input, radius, vessels, sim->EdgePoints);
  try
  {
    GraphNetwork graph = BuildGraphNetwork(vessels, options);
    sim->Net = std::move(graph.Net);
    sim->EdgeAbscissa = std::move(graph.Abscissa);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return nullptr;
  }
  Network& net = sim->Net;
  net.MomentumFluxCoefficient = this->MomentumFluxCoefficient;
  sim->Period = this->CardiacPeriod;
  if (this->DeckOutputFileName && *this->DeckOutputFileName && !this->WriteGraphDeck(*sim))
    return nullptr;

  try
  {
    NetworkSolver solver(net, this->MakeSolverOptions(0.0), this->ReferencePressure);
    CycleOptions cycles;
    cycles.Period = this->CardiacPeriod;
    cycles.MaximumCycles = this->MaximumCycles;
    cycles.Tolerance = this->ConvergenceTolerance;
    cycles.SamplesPerCycle = this->NumberOfTimeSteps;
    cycles.Progress = [this](int done, int most) { this->UpdateProgress(double(done) / most); };
    sim->Cycle = RunCycles(solver, cycles);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Hemodynamics failed: " << e.what());
    return nullptr;
  }
  if (!sim->Cycle.Converged)
  {
    vtkErrorMacro("The flow did not become periodic in "
      << sim->Cycle.Cycles << " cycles: the largest cycle-to-cycle pressure change is "
      << sim->Cycle.Norm << " of the pulse pressure, in vessel " << sim->Cycle.WorstVessel
      << ". Raise MaximumCycles or ConvergenceTolerance, or check the outlets.");
    return nullptr;
  }
  return sim;
}

bool vtkNetworkHemodynamics::WriteGraphDeck(const Simulation& sim)
{
  svoned::DeckWriteOptions o;
  o.ModelName = "pamtk_graph";
  o.TimeStep = this->DeckTimeStep;
  o.EndTime = this->CardiacPeriod * this->MaximumCycles;
  o.SaveInterval = this->CardiacPeriod / this->NumberOfTimeSteps;
  o.ReferencePressure = this->ReferencePressure;
  o.NodePositions.assign(sim.Net.Nodes.size(), { 0.0, 0.0, 0.0 });
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
  for (std::size_t k = 0; k < sim.Net.Vessels.size(); ++k)
  {
    const Vessel& v = sim.Net.Vessels[k];
    for (const auto& [node, point] : { std::pair{ v.StartNode, sim.EdgePoints[k].front() },
           std::pair{ v.EndNode, sim.EdgePoints[k].back() } })
    {
      double x[3];
      input->GetPoint(point, x);
      o.NodePositions[node] = { x[0] * this->LengthUnit, x[1] * this->LengthUnit,
        x[2] * this->LengthUnit };
    }
  }
  try
  {
    std::vector<std::string> notes;
    svoned::WriteDeckFile(svoned::FromNetwork(sim.Net, o, &notes), this->DeckOutputFileName);
    if (!notes.empty())
    {
      std::ostringstream m;
      for (const std::string& n : notes)
        m << "\n  " << n;
      vtkWarningMacro(
        "The deck " << this->DeckOutputFileName << " differs from pamtk's model:" << m.str());
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Writing the svOneDSolver deck " << this->DeckOutputFileName << ": " << e.what());
    return false;
  }
  return true;
}

SolverOptions vtkNetworkHemodynamics::MakeSolverOptions(double deckStep) const
{
  SolverOptions options;
  options.Courant = this->Courant;
  const bool deck = deckStep > 0.0;
  if (this->TimeScheme == IMPLICIT || (this->TimeScheme == AUTOMATIC && deck))
  {
    options.Scheme = pamtk::hemo::TimeScheme::Implicit;
    options.TimeStep = this->ImplicitTimeStep > 0.0 ? this->ImplicitTimeStep
      : deck                                        ? deckStep
                                                    : 1e-3;
    options.Theta = this->ImplicitTheta;
  }
  return options;
}

std::unique_ptr<vtkNetworkHemodynamics::Simulation> vtkNetworkHemodynamics::SimulateDeck()
{
  auto sim = std::make_unique<Simulation>();
  sim->FromDeck = true;
  svoned::DeckModel model;
  try
  {
    model = svoned::ToNetwork(svoned::ReadDeckFile(this->DeckFileName));
    model.UntilPeriodic = this->DeckUntilPeriodic;
    model.PeriodicTolerance = 0.1 * this->ConvergenceTolerance;
    model.MaximumCycles = this->MaximumCycles;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("The svOneDSolver deck: " << e.what());
    return nullptr;
  }
  if (!model.Notes.empty())
  {
    std::ostringstream m;
    for (const std::string& n : model.Notes)
      m << "\n  " << n;
    vtkWarningMacro("The deck " << this->DeckFileName << " as pamtk's model:" << m.str());
  }
  try
  {
    NetworkSolver solver(model.Net, this->MakeSolverOptions(model.TimeStep), model.InitialPressure);
    sim->Deck =
      svoned::RunDeck(solver, model, [this](double f) { this->UpdateProgress(0.99 * f); });
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Hemodynamics of the deck " << this->DeckFileName << " failed: " << e.what());
    return nullptr;
  }
  sim->Cycle = svoned::LastCycle(sim->Deck, model);
  sim->Phases = model.UntilPeriodic && !model.Steady && model.Period > 0;
  sim->Period = model.Steady || !(model.Period > 0) ? model.EndTime : model.Period;
  sim->Net = std::move(model.Net);
  // The geometry: each segment's nodes along the line between its NODE cards, one point per
  // network node (the first segment end there places it).
  auto geometry = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> nodePoint(sim->Net.Nodes.size(), -1);
  for (std::size_t k = 0; k < sim->Net.Vessels.size(); ++k)
  {
    const Vessel& v = sim->Net.Vessels[k];
    const auto& x = model.Points[k];
    std::vector<vtkIdType> ids;
    std::vector<double> abscissa;
    for (int i = 0; i <= v.Cells; ++i)
    {
      vtkIdType* shared = i == 0 ? &nodePoint[v.StartNode]
        : i == v.Cells           ? &nodePoint[v.EndNode]
                                 : nullptr;
      if (shared && *shared >= 0)
        ids.push_back(*shared);
      else
      {
        ids.push_back(points->InsertNextPoint(x[i].data()));
        if (shared)
          *shared = ids.back();
      }
      abscissa.push_back(v.Length * i / v.Cells);
    }
    lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
    sim->EdgePoints.push_back(ids);
    sim->EdgeAbscissa.push_back(abscissa);
  }
  geometry->SetPoints(points);
  geometry->SetLines(lines);
  vtkNew<vtkStringArray> names;
  names->SetName("SegmentName");
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length");
  for (const Vessel& v : sim->Net.Vessels)
  {
    names->InsertNextValue(v.Name);
    length->InsertNextValue(v.Length);
  }
  geometry->GetCellData()->AddArray(names);
  geometry->GetCellData()->AddArray(length);
  sim->Geometry = geometry;
  return sim;
}

void vtkNetworkHemodynamics::WriteDeckTable(
  const Simulation& sim, vtkPolyData* output, vtkTable* table)
{
  const svoned::DeckResult& r = sim.Deck;
  const vtkIdType samples = vtkIdType(r.Times.size());
  table->Initialize();
  auto time = Named("Time", samples);
  for (vtkIdType s = 0; s < samples; ++s)
    time->SetValue(s, r.Times[s]);
  table->AddColumn(time);
  const std::size_t vessels = sim.Net.Vessels.size();
  vtkNew<vtkStringArray> names;
  names->SetName("SegmentName");
  vtkNew<vtkDoubleArray> stats;
  stats->SetName("SegmentEndStatistics");
  stats->SetNumberOfComponents(12);
  const char* labels[12] = { "InletPressureMean", "InletPressureMin", "InletPressureMax",
    "InletFlowMean", "InletFlowMin", "InletFlowMax", "OutletPressureMean", "OutletPressureMin",
    "OutletPressureMax", "OutletFlowMean", "OutletFlowMin", "OutletFlowMax" };
  for (int c = 0; c < 12; ++c)
    stats->SetComponentName(c, labels[c]);
  for (std::size_t k = 0; k < vessels; ++k)
  {
    const std::string& name = sim.Net.Vessels[k].Name;
    names->InsertNextValue(name);
    double row[12];
    for (int e = 0; e < 2; ++e)
    {
      const svoned::EndStatistics& st = r.Statistics[k][e];
      const double values[6] = { st.PressureMean, st.PressureMin, st.PressureMax, st.FlowMean,
        st.FlowMin, st.FlowMax };
      std::copy(values, values + 6, row + 6 * e);
      const char* end = e ? "_outlet" : "_inlet";
      auto p = Named(name + end + "_Pressure", samples), q = Named(name + end + "_Flow", samples);
      for (vtkIdType s = 0; s < samples; ++s)
      {
        p->SetValue(s, r.Ends[s][k][2 * e]);
        q->SetValue(s, r.Ends[s][k][2 * e + 1]);
      }
      table->AddColumn(p);
      table->AddColumn(q);
    }
    stats->InsertNextTuple(row);
  }
  output->GetFieldData()->AddArray(names);
  output->GetFieldData()->AddArray(stats);
  auto steps = Named("TimeSteps", 1);
  steps->SetValue(0, double(r.Steps));
  output->GetFieldData()->AddArray(steps);
}

void vtkNetworkHemodynamics::WriteState(const Simulation& sim,
  const std::vector<VesselState>& state, vtkPolyData* input, vtkPolyData* output)
{
  const vtkIdType n = input->GetNumberOfPoints();
  auto pressure = Named("Pressure", n), velocity = Named("Velocity", n), area = Named("Area", n),
       flow = Named("Flow", n);
  for (auto* a : { pressure.Get(), velocity.Get(), area.Get(), flow.Get() })
    a->Fill(0.0);
  std::vector<char> written(n, 0);
  for (std::size_t k = 0; k < sim.Net.Vessels.size(); ++k)
  {
    const Vessel& v = sim.Net.Vessels[k];
    const double h = v.Length / v.Cells;
    for (std::size_t i = 0; i < sim.EdgePoints[k].size(); ++i)
    {
      const vtkIdType p = sim.EdgePoints[k][i];
      if (written[p])
        continue;
      written[p] = 1;
      const double x = sim.EdgeAbscissa[k][i] / h;
      const int c = std::clamp(int(std::floor(x)), 0, v.Cells - 1);
      const double w = std::clamp(x - c, 0.0, 1.0);
      const double S = state[k].S[c] * (1.0 - w) + state[k].S[c + 1] * w;
      const double u = state[k].U[c] * (1.0 - w) + state[k].U[c + 1] * w;
      // A tapered vessel: each node's own wall law (its pressures interpolated).
      pressure->SetValue(p,
        v.NodeWalls.empty() ? v.Wall.Pressure(S)
                            : v.NodeWalls[c].Pressure(state[k].S[c]) * (1.0 - w) +
            v.NodeWalls[c + 1].Pressure(state[k].S[c + 1]) * w);
      velocity->SetValue(p, u);
      area->SetValue(p, S);
      flow->SetValue(p, S * u);
    }
  }
  for (auto* a : { pressure.Get(), velocity.Get(), area.Get(), flow.Get() })
    output->GetPointData()->AddArray(a);
  output->GetPointData()->SetActiveScalars("Pressure");
}

void vtkNetworkHemodynamics::WriteCycle(const Simulation& sim, vtkPolyData* output, vtkTable* table)
{
  const CycleResult& cycle = sim.Cycle;
  const int samples = int(cycle.Snapshots.size());
  // Per vessel statistics at the mid-point over the last cycle, and the probe table.
  const vtkIdType vessels = vtkIdType(sim.Net.Vessels.size());
  auto peakU = Named("PeakVelocity", vessels), meanU = Named("MeanVelocity", vessels),
       peakQ = Named("PeakFlow", vessels), meanQ = Named("MeanFlow", vessels),
       peakP = Named("PeakPressure", vessels), meanP = Named("MeanPressure", vessels);
  table->Initialize();
  auto time = Named("Time", samples);
  for (int s = 0; s < samples; ++s)
    time->SetValue(s, cycle.Times[s] - cycle.Times.back() + sim.Period);
  table->AddColumn(time);
  for (vtkIdType k = 0; k < vessels; ++k)
  {
    const Vessel& v = sim.Net.Vessels[k];
    const int mid = v.Cells / 2;
    auto P = Named("Pressure_" + std::to_string(k), samples),
         U = Named("Velocity_" + std::to_string(k), samples),
         Q = Named("Flow_" + std::to_string(k), samples);
    for (int s = 0; s < samples; ++s)
    {
      const double S = cycle.Snapshots[s][k].S[mid], u = cycle.Snapshots[s][k].U[mid];
      P->SetValue(s, (v.NodeWalls.empty() ? v.Wall : v.NodeWalls[mid]).Pressure(S));
      U->SetValue(s, u);
      Q->SetValue(s, S * u);
    }
    table->AddColumn(P);
    table->AddColumn(U);
    table->AddColumn(Q);
    // Peaks and means over every time step of the last cycle, not just the output samples.
    const CycleResult::MidPointStatistics& m = cycle.MidPoint[k];
    peakU->SetValue(k, m.PeakVelocity);
    meanU->SetValue(k, m.MeanVelocity);
    peakQ->SetValue(k, m.PeakFlow);
    meanQ->SetValue(k, m.MeanFlow);
    peakP->SetValue(k, m.PeakPressure);
    meanP->SetValue(k, m.MeanPressure);
  }
  vtkFieldData* fd = output->GetFieldData();
  for (auto* a : { peakU.Get(), meanU.Get(), peakQ.Get(), meanQ.Get(), peakP.Get(), meanP.Get() })
    fd->AddArray(a);
  auto scalar = [&](const char* name, double value)
  {
    auto a = Named(name, 1);
    a->SetValue(0, value);
    fd->AddArray(a);
  };
  scalar("CyclesRun", cycle.Cycles);
  scalar("ConvergenceNorm", cycle.Norm);
  scalar("WorstConvergenceVessel", cycle.WorstVessel);
  scalar("InflowVolume", cycle.InflowVolume);
  scalar("OutflowVolume", cycle.OutflowVolume);
  vtkNew<vtkStringArray> units;
  units->SetName("Units");
  for (const char* u :
    { "Pressure: Pa", "Velocity: m/s", "Area: m^2", "Flow: m^3/s", "PeakVelocity: m/s",
      "MeanVelocity: m/s", "PeakFlow: m^3/s", "MeanFlow: m^3/s", "PeakPressure: Pa",
      "MeanPressure: Pa", "InflowVolume: m^3", "OutflowVolume: m^3", "Time: s" })
    units->InsertNextValue(u);
  fd->AddArray(units);
}

int vtkNetworkHemodynamics::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* inletTable = vtkTable::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  if (this->DeckFileName && *this->DeckFileName)
    return this->RequestDeck(outputVector, output, table);
  if (!input || input->GetNumberOfLines() == 0)
  {
    vtkErrorMacro("The input has no vessels: connect a vascular graph or 1D mesh (one polyline per "
                  "vessel), e.g. vtkCenterlineGraphMesher's output.");
    return 0;
  }
  if (std::string error; !pamtk::FinitePoints(input->GetPoints(), error) ||
      !pamtk::FiniteParameters(
        { { "LengthUnit", this->LengthUnit }, { "Density", this->Density },
          { "Viscosity", this->Viscosity }, { "ReferencePressure", this->ReferencePressure },
          { "DefaultWaveSpeed", this->DefaultWaveSpeed },
          { "VelocityProfileGamma", this->VelocityProfileGamma },
          { "MomentumFluxCoefficient", this->MomentumFluxCoefficient },
          { "InletFlow", this->InletFlow }, { "OutletResistance", this->OutletResistance },
          { "WindkesselR1", this->WindkesselR1 }, { "WindkesselR2", this->WindkesselR2 },
          { "WindkesselC", this->WindkesselC }, { "VenousPressure", this->VenousPressure },
          { "OutletReflection", this->OutletReflection }, { "CellSize", this->CellSize },
          { "Courant", this->Courant }, { "CardiacPeriod", this->CardiacPeriod },
          { "ConvergenceTolerance", this->ConvergenceTolerance } },
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkMTimeType key = std::max(this->GetMTime(), input->GetMTime());
  if (inletTable)
    key = std::max(key, inletTable->GetMTime());

  // 1. The graph as a network, simulated until periodic (kept for the other time steps).
  if (!this->Result || this->ResultTime != key)
  {
    this->Result = this->Simulate(input, inletTable);
    if (!this->Result)
      return 0;
    this->ResultTime = key;
  }
  const Simulation& sim = *this->Result;
  const CycleResult& cycle = sim.Cycle;
  const int samples = int(cycle.Snapshots.size());

  // 2. The requested time within the cycle -> a snapshot (the last one is phase 0).
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double t = 0.0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  double phase = std::fmod(t, this->CardiacPeriod);
  if (phase < 0.0)
    phase += this->CardiacPeriod;
  const int j = int(std::lround(phase / this->CardiacPeriod * samples)) % samples;
  output->ShallowCopy(input);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->CardiacPeriod * j / samples);

  // 3. The snapshot on the graph's points, the cycle's statistics and probes.
  this->WriteState(sim, cycle.Snapshots[(j + samples - 1) % samples], input, output);
  this->WriteCycle(sim, output, table);
  this->UpdateProgress(1.0);
  return 1;
}

int vtkNetworkHemodynamics::RequestDeck(
  vtkInformationVector* outputVector, vtkPolyData* output, vtkTable* table)
{
  if (this->DeckOutputFileName && *this->DeckOutputFileName)
  {
    vtkErrorMacro("DeckOutputFileName writes a graph's network: with DeckFileName set there is no "
                  "graph (clear one of them).");
    return 0;
  }
  // 1. The deck's network, run to the deck's end (kept for the other time steps).
  const vtkMTimeType key = this->GetMTime();
  if (!this->Result || this->ResultTime != key || !this->Result->FromDeck)
  {
    this->Result = this->SimulateDeck();
    if (!this->Result)
      return 0;
    this->ResultTime = key;
  }
  const Simulation& sim = *this->Result;
  const CycleResult& cycle = sim.Cycle;
  // 2. The requested time -> the nearest saved sample of the last cycle.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double t = cycle.Times.back();
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  // Run until periodic, the times are the last cycle's phases (0, T].
  const double offset = sim.Phases ? cycle.Times.back() - sim.Period : 0.0;
  std::size_t j = 0;
  for (std::size_t i = 1; i < cycle.Times.size(); ++i)
    if (std::abs(cycle.Times[i] - offset - t) < std::abs(cycle.Times[j] - offset - t))
      j = i;
  output->ShallowCopy(sim.Geometry);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), cycle.Times[j] - offset);
  // 3. The sample on the segments' points, the cycle's statistics, every saved sample.
  this->WriteState(sim, cycle.Snapshots[j], sim.Geometry, output);
  this->WriteCycle(sim, output, table);
  this->WriteDeckTable(sim, output, table);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkNetworkHemodynamics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DeckFileName: " << (this->DeckFileName ? this->DeckFileName : "(none)") << "\n"
     << indent
     << "DeckOutputFileName: " << (this->DeckOutputFileName ? this->DeckOutputFileName : "(none)")
     << "\n"
     << indent << "DeckTimeStep: " << this->DeckTimeStep << "\n"
     << indent << "DeckUntilPeriodic: " << this->DeckUntilPeriodic << "\n";
  os << indent << "LengthUnit: " << this->LengthUnit << "\n"
     << indent << "Density: " << this->Density << "\n"
     << indent << "Viscosity: " << this->Viscosity << "\n"
     << indent << "WallLaw: " << this->WallLaw << "\n"
     << indent << "ReferencePressure: " << this->ReferencePressure << "\n"
     << indent << "DefaultWaveSpeed: " << this->DefaultWaveSpeed << "\n"
     << indent << "FrictionModel: " << this->FrictionModel << "\n"
     << indent << "VelocityProfileGamma: " << this->VelocityProfileGamma << "\n"
     << indent << "MomentumFluxCoefficient: " << this->MomentumFluxCoefficient << "\n"
     << indent << "InletFlow: " << this->InletFlow << "\n"
     << indent
     << "InletTimeArrayName: " << (this->InletTimeArrayName ? this->InletTimeArrayName : "(none)")
     << "\n"
     << indent
     << "InletFlowArrayName: " << (this->InletFlowArrayName ? this->InletFlowArrayName : "(none)")
     << "\n"
     << indent << "JunctionPressure: " << this->JunctionPressure << "\n"
     << indent << "OutletModel: " << this->OutletModel << "\n"
     << indent << "OutletResistance: " << this->OutletResistance << "\n"
     << indent << "WindkesselR1: " << this->WindkesselR1 << "\n"
     << indent << "WindkesselR2: " << this->WindkesselR2 << "\n"
     << indent << "WindkesselC: " << this->WindkesselC << "\n"
     << indent << "VenousPressure: " << this->VenousPressure << "\n"
     << indent << "OutletReflection: " << this->OutletReflection << "\n"
     << indent << "InletQuantity: " << this->InletQuantity << "\n"
     << indent << "CellSize: " << this->CellSize << "\n"
     << indent << "Courant: " << this->Courant << "\n"
     << indent << "TimeScheme: " << this->TimeScheme << "\n"
     << indent << "ImplicitTimeStep: " << this->ImplicitTimeStep << "\n"
     << indent << "ImplicitTheta: " << this->ImplicitTheta << "\n"
     << indent << "CardiacPeriod: " << this->CardiacPeriod << "\n"
     << indent << "MaximumCycles: " << this->MaximumCycles << "\n"
     << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n"
     << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
}
