#include "PeriodicSimulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pamtk::hemo
{
void BoundaryFlows(const NetworkSolver& solver, double& in, double& out)
{
  const Network& net = solver.Model();
  in = out = 0.0;
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    const Vessel& v = net.Vessels[k];
    for (bool atStart : { true, false })
    {
      const NodeKind kind = net.Nodes[atStart ? v.StartNode : v.EndNode].Kind;
      if (kind == NodeKind::Junction)
        continue;
      const double Q = solver.Flow(int(k), atStart ? 0 : v.Cells);
      const double outward = atStart ? -Q : Q; // out of the vessel through this end
      if (kind == NodeKind::InletFlow || kind == NodeKind::InletPressure ||
        kind == NodeKind::InletVelocity)
        in -= outward;
      else
        out += outward;
    }
  }
}

double NetworkVolume(const NetworkSolver& solver)
{
  double volume = 0.0;
  for (std::size_t k = 0; k < solver.Model().Vessels.size(); ++k)
  {
    const Vessel& v = solver.Model().Vessels[k];
    const std::vector<double>& S = solver.State()[k].S;
    const double h = v.Length / v.Cells;
    for (int i = 0; i < v.Cells; ++i)
      volume += 0.5 * h * (S[i] + S[i + 1]);
  }
  return volume;
}

CycleResult RunCycles(NetworkSolver& solver, const CycleOptions& o)
{
  if (!(o.Period > 0.0) || o.SamplesPerCycle < 2 || o.MaximumCycles < 1)
    throw std::invalid_argument("RunCycles: Period > 0, SamplesPerCycle >= 2, MaximumCycles >= 1");
  // The work asked for, before doing it.
  const double dt0 = solver.StableTimeStep();
  const double estimate = o.Period / dt0 * o.MaximumCycles;
  if (!(estimate <= o.MaximumSteps))
    throw std::invalid_argument("RunCycles: " + std::to_string(o.MaximumCycles) + " cycles of " +
      std::to_string(o.Period) + " s at the stable time step of " + std::to_string(dt0) +
      " s (CFL) need about " + std::to_string(estimate) + " steps, more than the limit of " +
      std::to_string(o.MaximumSteps) +
      ": check the period, the wave speed and the cell size (or shorten the run)");
  const std::size_t vessels = solver.Model().Vessels.size();
  CycleResult result;
  std::vector<std::vector<double>> previous; // mid-point pressure per vessel per sample
  for (int cycle = 0; cycle < o.MaximumCycles && !result.Converged; ++cycle)
  {
    const double start = solver.Time();
    std::vector<std::vector<double>> pressure(vessels);
    result.Times.clear();
    result.Snapshots.clear();
    result.InflowVolume = result.OutflowVolume = 0.0;
    result.WorstJunctionImbalance = 0.0;
    result.MidPoint.assign(vessels, {});
    const double volumeAtStart = NetworkVolume(solver);
    // Velocity, flow, pressure at each vessel's mid-point now.
    auto midPoint = [&](std::size_t k, double& u, double& q, double& p)
    {
      const int mid = solver.Model().Vessels[k].Cells / 2;
      u = solver.State()[k].U[mid];
      q = solver.Flow(int(k), mid);
      p = solver.Pressure(int(k), mid);
    };
    std::vector<double> u0(vessels), q0(vessels), p0(vessels);
    for (std::size_t k = 0; k < vessels; ++k)
      midPoint(k, u0[k], q0[k], p0[k]);
    double in0, out0;
    BoundaryFlows(solver, in0, out0);
    for (int s = 1; s <= o.SamplesPerCycle; ++s)
    {
      const double target = start + o.Period * s / o.SamplesPerCycle;
      while (solver.Time() < target - 1e-12 * o.Period)
      {
        const double dt = solver.Step(target - solver.Time());
        if (double(++result.Steps) > o.MaximumSteps)
          throw std::invalid_argument("RunCycles: more than " + std::to_string(o.MaximumSteps) +
            " time steps (the CFL step fell to " + std::to_string(dt) +
            " s): check the wave speed and the flow");
        double in1, out1;
        BoundaryFlows(solver, in1, out1);
        result.InflowVolume += 0.5 * dt * (in0 + in1);
        result.OutflowVolume += 0.5 * dt * (out0 + out1);
        in0 = in1;
        out0 = out1;
        for (std::size_t k = 0; k < vessels; ++k)
        {
          double u1, q1, p1;
          midPoint(k, u1, q1, p1);
          CycleResult::MidPointStatistics& m = result.MidPoint[k];
          m.PeakVelocity = std::max(m.PeakVelocity, u1);
          m.PeakFlow = std::max(m.PeakFlow, q1);
          m.PeakPressure = std::max(m.PeakPressure, p1);
          m.MeanVelocity += 0.5 * dt * (u0[k] + u1) / o.Period;
          m.MeanFlow += 0.5 * dt * (q0[k] + q1) / o.Period;
          m.MeanPressure += 0.5 * dt * (p0[k] + p1) / o.Period;
          u0[k] = u1, q0[k] = q1, p0[k] = p1;
        }
        result.WorstJunctionImbalance =
          std::max(result.WorstJunctionImbalance, solver.WorstJunctionImbalance());
      }
      result.Times.push_back(solver.Time());
      result.Snapshots.push_back(solver.State());
      for (std::size_t k = 0; k < vessels; ++k)
        pressure[k].push_back(solver.Pressure(int(k), solver.Model().Vessels[k].Cells / 2));
    }
    result.StoredVolumeChange = NetworkVolume(solver) - volumeAtStart;
    result.Cycles = cycle + 1;
    if (!previous.empty())
    {
      result.Norm = 0.0;
      for (std::size_t k = 0; k < vessels; ++k)
      {
        const auto [lo, hi] = std::minmax_element(pressure[k].begin(), pressure[k].end());
        // The pulse pressure; for a (nearly) steady flow 1% of the pressure instead.
        const double pulse = std::max(*hi - *lo, 1e-2 * std::max(std::abs(*hi), std::abs(*lo)));
        double change = 0.0;
        for (std::size_t s = 0; s < pressure[k].size(); ++s)
          change = std::max(change, std::abs(pressure[k][s] - previous[k][s]));
        if (change / pulse >= result.Norm)
        {
          result.Norm = change / pulse;
          result.WorstVessel = int(k);
        }
      }
      result.Converged = result.Norm < o.Tolerance;
    }
    previous = std::move(pressure);
    if (o.Progress)
      o.Progress(result.Cycles, o.MaximumCycles);
  }
  return result;
}
}
