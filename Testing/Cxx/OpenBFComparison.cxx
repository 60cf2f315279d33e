#include "OpenBFComparison.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pamtk::testing
{
namespace
{
struct Reference
{
  std::vector<double> Times;
  std::vector<std::vector<double>> Values; // [position 0..4][sample]
};

Reference ReadReference(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
    throw std::runtime_error("cannot read " + path);
  Reference r;
  r.Values.resize(5);
  std::string line;
  while (std::getline(file, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    std::stringstream row(line);
    std::string cell;
    std::getline(row, cell, ',');
    r.Times.push_back(std::stod(cell));
    for (int j = 0; j < 5 && std::getline(row, cell, ','); ++j)
      r.Values[j].push_back(std::stod(cell));
  }
  return r;
}

/// Our value at time t (periodic linear interpolation of the last cycle's samples).
double AtPhase(
  const hemo::CycleResult& run, double period, const std::vector<double>& ours, double t)
{
  const double t0 = run.Times.front() - period / run.Times.size(); // the cycle's start
  double phase = std::fmod(t - t0, period);
  if (phase < 0.0)
    phase += period;
  const double x = phase / period * run.Times.size(); // sample s sits at x = s + 1
  const int s = int(std::floor(x));
  const double w = x - s;
  const int n = int(ours.size());
  return ours[(s - 1 + n) % n] * (1.0 - w) + ours[s % n] * w;
}
}

OpenBFRun RunOpenBF(const std::string& folder, const std::string& name, double cellSize,
  double tolerance, int maximumCycles, bool useModelCells, hemo::TaperModel taper)
{
  OpenBFRun result;
  result.Model =
    hemo::ReadOpenBFModel(folder + "/" + name + ".yaml", cellSize, useModelCells, taper);
  const hemo::Network& net = result.Model.Net;
  const auto start = std::chrono::steady_clock::now();
  hemo::NetworkSolver solver(net, {}, net.Vessels.front().Wall.P0);
  hemo::CycleOptions options;
  options.Period = result.Model.Period;
  options.Tolerance = tolerance;
  options.MaximumCycles = maximumCycles;
  result.Cycle = hemo::RunCycles(solver, options);
  result.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long nodes = 0;
  for (const hemo::Vessel& v : net.Vessels)
    nodes += v.Cells + 1;
  result.CellUpdates = nodes * result.Cycle.Steps;

  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    const hemo::Vessel& v = net.Vessels[k];
    const std::vector<hemo::WallLaw> walls = hemo::ExpandNodeWalls(v, net.Rho);
    const std::string label = result.Model.Labels[k];
    const Reference P = ReadReference(folder + "/" + label + "_P.csv");
    const Reference Q = ReadReference(folder + "/" + label + "_Q.csv");
    const int cells[5] = { 0, v.Cells / 4, v.Cells / 2, 3 * v.Cells / 4, v.Cells };
    VesselError e{ label };
    for (int j = 0; j < 5; ++j)
    {
      std::vector<double> p, q;
      for (const auto& snapshot : result.Cycle.Snapshots)
      {
        p.push_back(walls[cells[j]].Pressure(snapshot[k].S[cells[j]]));
        q.push_back(snapshot[k].S[cells[j]] * snapshot[k].U[cells[j]]);
      }
      double ep = 0.0, eq = 0.0, qmax = 0.0;
      for (double x : Q.Values[j])
        qmax = std::max(qmax, std::abs(x));
      for (std::size_t s = 0; s < P.Times.size(); ++s)
      {
        const double period = result.Model.Period;
        ep += std::pow(
          (AtPhase(result.Cycle, period, p, P.Times[s]) - P.Values[j][s]) / P.Values[j][s], 2);
        eq += std::pow((AtPhase(result.Cycle, period, q, Q.Times[s]) - Q.Values[j][s]) / qmax, 2);
      }
      e.Pressure = std::max(e.Pressure, std::sqrt(ep / P.Times.size()));
      e.Flow = std::max(e.Flow, std::sqrt(eq / Q.Times.size()));
    }
    result.Errors.push_back(e);
  }
  return result;
}

std::string FormatErrors(const OpenBFRun& run)
{
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line,
    "%d cycles (change %.2e), %ld steps, %.2f s, %.1f M cell-updates/s\n", run.Cycle.Cycles,
    run.Cycle.Norm, run.Cycle.Steps, run.Seconds, 1e-6 * run.CellUpdates / run.Seconds);
  s << line;
  std::snprintf(line, sizeof line, "  %-32s %10s %10s\n", "vessel", "P RMS [%]", "Q RMS [%]");
  s << line;
  for (const VesselError& e : run.Errors)
  {
    std::snprintf(line, sizeof line, "  %-32s %10.3f %10.3f\n", e.Label.c_str(), 100 * e.Pressure,
      100 * e.Flow);
    s << line;
  }
  return s.str();
}
}
