#include "vtkNetworkHemodynamics.h"

#include "pamtkInputChecks.h"

#include "NetworkSolver.h"
#include "PeriodicSimulation.h"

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
#include "vtkPolyData.h"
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
};

vtkNetworkHemodynamics::vtkNetworkHemodynamics()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInletTimeArrayName("Time");
  this->SetInletFlowArrayName("Flow");
}

vtkNetworkHemodynamics::~vtkNetworkHemodynamics()
{
  this->SetInletTimeArrayName(nullptr);
  this->SetInletFlowArrayName(nullptr);
}

int vtkNetworkHemodynamics::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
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
  // The output times: NumberOfTimeSteps times within the last cardiac cycle.
  std::vector<double> times(this->NumberOfTimeSteps);
  for (int j = 0; j < this->NumberOfTimeSteps; ++j)
    times[j] = this->CardiacPeriod * j / this->NumberOfTimeSteps;
  vtkInformation* info = outputVector->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), int(times.size()));
  const double range[2] = { times.front(), times.back() };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

namespace
{
double CellValue(vtkPolyData* input, const char* name, vtkIdType cell, double fallback)
{
  vtkDataArray* a = input->GetCellData()->GetArray(name);
  return a ? a->GetTuple1(cell) : fallback;
}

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

int vtkNetworkHemodynamics::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* inletTable = vtkTable::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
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
          { "VelocityProfileGamma", this->VelocityProfileGamma }, { "InletFlow", this->InletFlow },
          { "OutletResistance", this->OutletResistance }, { "WindkesselR1", this->WindkesselR1 },
          { "WindkesselR2", this->WindkesselR2 }, { "WindkesselC", this->WindkesselC },
          { "VenousPressure", this->VenousPressure },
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

  if (!this->Result || this->ResultTime != key)
  {
    auto sim = std::make_unique<Simulation>();
    Network& net = sim->Net;
    net.Rho = this->Density;
    net.FrictionLaw.Type =
      this->FrictionModel == PROFILE_FRICTION ? FrictionType::Profile : FrictionType::Paper;
    net.FrictionLaw.Nu = this->Viscosity / this->Density;
    net.FrictionLaw.Gamma = this->VelocityProfileGamma;

    // Vessels from the polylines; nodes from their end points.
    std::map<vtkIdType, int> nodeOfPoint;
    std::vector<vtkIdType> pointOfNode;
    auto node = [&](vtkIdType p)
    {
      auto it = nodeOfPoint.find(p);
      if (it != nodeOfPoint.end())
        return it->second;
      nodeOfPoint[p] = int(pointOfNode.size());
      pointOfNode.push_back(p);
      return int(pointOfNode.size()) - 1;
    };
    vtkDataArray* radius = input->GetCellData()->GetArray("ReferenceRadius");
    if (!radius)
      radius = input->GetCellData()->GetArray("MeanRadius");
    if (!radius)
    {
      vtkErrorMacro(
        "The input has no cell array `ReferenceRadius` or `MeanRadius`: give each vessel "
        "its radius (vtkCenterlineGraphBuilder writes MeanRadius).");
      return 0;
    }
    vtkNew<vtkIdList> ids;
    vtkCellArray* lines = input->GetLines();
    lines->InitTraversal();
    for (vtkIdType cell = 0; lines->GetNextCell(ids); ++cell)
    {
      // Line cells come after vertex cells in vtkPolyData's cell ids.
      const vtkIdType cellId = input->GetNumberOfVerts() + cell;
      if (ids->GetNumberOfIds() < 2)
      {
        vtkErrorMacro("Vessel " << cell << " has fewer than 2 points.");
        return 0;
      }
      std::vector<vtkIdType> points(ids->begin(), ids->end());
      std::vector<double> s(1, 0.0);
      for (std::size_t i = 1; i < points.size(); ++i)
      {
        double a[3], b[3];
        input->GetPoint(points[i - 1], a);
        input->GetPoint(points[i], b);
        s.push_back(s.back() + std::sqrt(vtkMath::Distance2BetweenPoints(a, b)) * this->LengthUnit);
      }
      Vessel v;
      v.Name = "vessel " + std::to_string(cell);
      v.StartNode = node(points.front());
      v.EndNode = node(points.back());
      v.Length = CellValue(input, "Length", cellId, s.back() / this->LengthUnit) * this->LengthUnit;
      const double r = radius->GetTuple1(cellId) * this->LengthUnit;
      if (!(r > 0.0) || !std::isfinite(r) || !(v.Length > 0.0) || !std::isfinite(v.Length))
      {
        vtkErrorMacro("Vessel " << cell << " has radius " << r << " m and length " << v.Length
                                << " m: both must be positive and finite.");
        return 0;
      }
      const double diameterFactor = CellValue(input, "StenosisDiameterFactor", cellId, 1.0);
      v.Wall.S0 = M_PI * r * r * diameterFactor * diameterFactor;
      v.FrictionFactor = CellValue(input, "StenosisResistanceFactor", cellId, 1.0);
      double c0 = this->DefaultWaveSpeed;
      if (input->GetCellData()->GetArray("YoungModulus") &&
        input->GetCellData()->GetArray("WallThickness"))
      {
        // Moens-Korteweg: c = sqrt(E h / (rho d))
        const double E = CellValue(input, "YoungModulus", cellId, 0.0);
        const double h = CellValue(input, "WallThickness", cellId, 0.0) * this->LengthUnit;
        c0 = std::sqrt(E * h / (2.0 * this->Density * r));
      }
      v.Wall.C0 = CellValue(input, "WaveSpeed", cellId, c0);
      v.Wall.Rho = this->Density;
      v.Wall.P0 = this->ReferencePressure;
      v.Wall.Type = this->WallLaw == BETA ? WallLawType::Beta : WallLawType::ExpLn;
      v.Wall.BetaPa = CellValue(input, "Beta", cellId, 2.0 * this->Density * v.Wall.C0 * v.Wall.C0);
      v.StartResistance = CellValue(input, "StartResistance", cellId, 0.0);
      v.EndResistance = CellValue(input, "EndResistance", cellId, 0.0);
      if (diameterFactor < 1.0)
      {
        // The stenosis's expansion loss at its distal end (Young and Tsai 1973): flow leaving
        // the lumen S_s for the normal S_0 loses Kt rho / 2 (Q / S_s - Q / S_0)^2.
        const double kt = CellValue(input, "StenosisExpansionCoefficient", cellId, 1.52);
        const double s0 = M_PI * r * r;
        v.EndLoss = 0.5 * kt * this->Density * std::pow(1.0 / v.Wall.S0 - 1.0 / s0, 2);
      }
      v.Cells = std::max(2, int(std::ceil(v.Length / (this->CellSize * this->LengthUnit) - 1e-9)));
      for (double& x : s) // the polyline's abscissa scaled to the vessel's length
        x *= s.back() > 0.0 ? v.Length / s.back() : 0.0;
      net.Vessels.push_back(v);
      sim->EdgePoints.push_back(points);
      sim->EdgeAbscissa.push_back(s);
    }

    // Boundary conditions: inlets where vessels start, outlets where they end.
    std::vector<int> starts(pointOfNode.size(), 0), ends(pointOfNode.size(), 0);
    for (const Vessel& v : net.Vessels)
    {
      ++starts[v.StartNode];
      ++ends[v.EndNode];
    }
    PeriodicTable inflow;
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
        return 0;
      }
      for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
      {
        inflow.Times.push_back(t->GetTuple1(i));
        inflow.Values.push_back(q->GetTuple1(i));
      }
    }
    else
    {
      inflow.Times = { 0.0 };
      inflow.Values = { this->InletFlow };
    }
    inflow.Period = this->CardiacPeriod;
    net.Nodes.resize(pointOfNode.size());
    for (std::size_t n = 0; n < pointOfNode.size(); ++n)
    {
      NodeCondition& c = net.Nodes[n];
      if (starts[n] + ends[n] != 1)
      {
        c.TotalPressure = this->JunctionPressure == TOTAL_PRESSURE;
        continue; // a junction
      }
      const vtkIdType p = pointOfNode[n];
      if (starts[n] == 1)
      {
        c.Kind = this->InletQuantity == VELOCITY ? NodeKind::InletVelocity
          : this->InletQuantity == PRESSURE      ? NodeKind::InletPressure
                                                 : NodeKind::InletFlow;
        c.Table = inflow;
      }
      else if (this->OutletModel == REFLECTION)
      {
        c.Kind = NodeKind::OutletReflection;
        c.Reflection = PointValue(input, "ReflectionCoefficient", p, this->OutletReflection);
      }
      else if (this->OutletModel == WINDKESSEL)
      {
        c.Kind = NodeKind::OutletWindkessel;
        c.R1 = PointValue(input, "WindkesselR1", p, this->WindkesselR1);
        c.R2 = PointValue(input, "WindkesselR2", p, this->WindkesselR2);
        c.C = PointValue(input, "WindkesselC", p, this->WindkesselC);
      }
      else
      {
        c.Kind = NodeKind::OutletResistance;
        c.R1 = PointValue(input, "OutletResistance", p, this->OutletResistance);
      }
      c.VenousPressure = this->VenousPressure;
    }

    try
    {
      SolverOptions solverOptions;
      solverOptions.Courant = this->Courant;
      NetworkSolver solver(net, solverOptions, this->ReferencePressure);
      CycleOptions cycles;
      cycles.Period = this->CardiacPeriod;
      cycles.MaximumCycles = this->MaximumCycles;
      cycles.Tolerance = this->ConvergenceTolerance;
      cycles.SamplesPerCycle = this->NumberOfTimeSteps;
      this->UpdateProgress(0.05);
      sim->Cycle = RunCycles(solver, cycles);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("Hemodynamics failed: " << e.what());
      return 0;
    }
    if (!sim->Cycle.Converged)
    {
      vtkErrorMacro("The flow did not become periodic in "
        << sim->Cycle.Cycles << " cycles: the largest cycle-to-cycle pressure change is "
        << sim->Cycle.Norm << " of the pulse pressure, in vessel " << sim->Cycle.WorstVessel
        << ". Raise MaximumCycles or ConvergenceTolerance, or check the outlets.");
      return 0;
    }
    this->Result = std::move(sim);
    this->ResultTime = key;
  }
  const Simulation& sim = *this->Result;
  const CycleResult& cycle = sim.Cycle;
  const int samples = int(cycle.Snapshots.size());

  // The requested time within the cycle -> a snapshot (the last one is phase 0).
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double t = 0.0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  double phase = std::fmod(t, this->CardiacPeriod);
  if (phase < 0.0)
    phase += this->CardiacPeriod;
  const int j = int(std::lround(phase / this->CardiacPeriod * samples)) % samples;
  const std::vector<VesselState>& state = cycle.Snapshots[(j + samples - 1) % samples];
  output->ShallowCopy(input);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->CardiacPeriod * j / samples);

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
      pressure->SetValue(p, v.Wall.Pressure(S));
      velocity->SetValue(p, u);
      area->SetValue(p, S);
      flow->SetValue(p, S * u);
    }
  }
  for (auto* a : { pressure.Get(), velocity.Get(), area.Get(), flow.Get() })
    output->GetPointData()->AddArray(a);
  output->GetPointData()->SetActiveScalars("Pressure");

  // Per vessel statistics at the mid-point over the last cycle, and the probe table.
  const vtkIdType vessels = vtkIdType(sim.Net.Vessels.size());
  auto peakU = Named("PeakVelocity", vessels), meanU = Named("MeanVelocity", vessels),
       peakQ = Named("PeakFlow", vessels), meanQ = Named("MeanFlow", vessels),
       peakP = Named("PeakPressure", vessels), meanP = Named("MeanPressure", vessels);
  table->Initialize();
  auto time = Named("Time", samples);
  for (int s = 0; s < samples; ++s)
    time->SetValue(s, cycle.Times[s] - cycle.Times.back() + this->CardiacPeriod);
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
      P->SetValue(s, v.Wall.Pressure(S));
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
  this->UpdateProgress(1.0);
  return 1;
}

void vtkNetworkHemodynamics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LengthUnit: " << this->LengthUnit << "\n"
     << indent << "Density: " << this->Density << "\n"
     << indent << "Viscosity: " << this->Viscosity << "\n"
     << indent << "WallLaw: " << this->WallLaw << "\n"
     << indent << "ReferencePressure: " << this->ReferencePressure << "\n"
     << indent << "DefaultWaveSpeed: " << this->DefaultWaveSpeed << "\n"
     << indent << "FrictionModel: " << this->FrictionModel << "\n"
     << indent << "VelocityProfileGamma: " << this->VelocityProfileGamma << "\n"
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
     << indent << "CardiacPeriod: " << this->CardiacPeriod << "\n"
     << indent << "MaximumCycles: " << this->MaximumCycles << "\n"
     << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n"
     << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
}
