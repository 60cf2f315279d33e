// Boileau et al. 2015 benchmark cases against openBF's converged solutions (beta law, openBF's
// gamma and h0): relative RMS error over the last cycle at the five recorded cells.
#include "OpenBFModel.h"
#include "PeriodicSimulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace pamtk::hemo;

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
  EXPECT_TRUE(file.good()) << path;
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

/// Our value at phase t (periodic linear interpolation of the last cycle's samples).
double AtPhase(const CycleResult& run, double period, const std::vector<double>& ours, double t)
{
  const double t0 = run.Times.front() - period / run.Times.size(); // the cycle's start
  double phase = std::fmod(t - t0, period);
  if (phase < 0.0)
    phase += period;
  const double x = phase / period * run.Times.size(); // sample s at x = s + 1
  const int s = int(std::floor(x));
  const double w = x - s;
  const int n = int(ours.size());
  const double a = ours[(s - 1 + n) % n], b = ours[s % n];
  return a * (1.0 - w) + b * w;
}

struct Errors
{
  double Pressure = 0.0, Flow = 0.0;
};

/// Boileau's relative errors: pressure sqrt(mean(((P - Pref) / Pref)^2)); flow
/// sqrt(mean(((Q - Qref) / max |Qref|)^2)).
Errors Compare(const OpenBFModel& model, const CycleResult& run, const std::string& folder, int vessel)
{
  const Vessel& v = model.Net.Vessels[vessel];
  const std::vector<WallLaw> walls = ExpandNodeWalls(v, model.Net.Rho);
  const Reference P = ReadReference(folder + "/" + model.Labels[vessel] + "_P.csv");
  const Reference Q = ReadReference(folder + "/" + model.Labels[vessel] + "_Q.csv");
  const int nodes[5] = { 0, v.Cells / 4, v.Cells / 2, 3 * v.Cells / 4, v.Cells };
  Errors worst;
  for (int j = 0; j < 5; ++j)
  {
    std::vector<double> p, q;
    for (const auto& snapshot : run.Snapshots)
    {
      p.push_back(walls[nodes[j]].Pressure(snapshot[vessel].S[nodes[j]]));
      q.push_back(snapshot[vessel].S[nodes[j]] * snapshot[vessel].U[nodes[j]]);
    }
    double ep = 0.0, eq = 0.0, qmax = 0.0;
    for (double x : Q.Values[j])
      qmax = std::max(qmax, std::abs(x));
    for (std::size_t s = 0; s < P.Times.size(); ++s)
    {
      ep += std::pow((AtPhase(run, model.Period, p, P.Times[s]) - P.Values[j][s]) / P.Values[j][s], 2);
      eq += std::pow((AtPhase(run, model.Period, q, Q.Times[s]) - Q.Values[j][s]) / qmax, 2);
    }
    worst.Pressure = std::max(worst.Pressure, std::sqrt(ep / P.Times.size()));
    worst.Flow = std::max(worst.Flow, std::sqrt(eq / Q.Times.size()));
  }
  return worst;
}

void RunBenchmark(const std::string& name)
{
  const std::string folder = std::string(PAMTK_TEST_DATA_DIR) + "/openbf/" + name;
  const OpenBFModel model = ReadOpenBFModel(folder + "/" + name + ".yaml", 1e-3);
  NetworkSolver solver(model.Net, {}, model.Net.Vessels.front().Wall.P0); // start at p = Pext
  CycleOptions options;
  options.Period = model.Period;
  options.Tolerance = 1e-6; // a converged cycle: the stored volume returns to 4e-7 of the inflow
  options.MaximumCycles = 40;
  const CycleResult run = RunCycles(solver, options);
  std::printf("openBF %s: %d cycles (change %.2e), %ld steps\n", name.c_str(), run.Cycles, run.Norm, run.Steps);
  std::printf("  %-28s %12s %12s\n", "vessel", "P RMS [%]", "Q RMS [%]");
  for (std::size_t k = 0; k < model.Net.Vessels.size(); ++k)
  {
    const Errors e = Compare(model, run, folder, int(k));
    std::printf("  %-28s %12.3f %12.3f\n", model.Labels[k].c_str(), 100 * e.Pressure, 100 * e.Flow);
    EXPECT_LE(e.Pressure, 0.02) << model.Labels[k];
    EXPECT_LE(e.Flow, 0.05) << model.Labels[k];
  }
  EXPECT_TRUE(run.Converged);
  // Conservation over the converged cycle: what comes in goes out (the stored volume returns).
  const double imbalance = std::abs(run.InflowVolume - run.OutflowVolume) / run.InflowVolume;
  std::printf("  cycle volumes: in %.6e m^3, out %.6e m^3, (in - out) / in = %.2e, stored change %.2e m^3, "
              "worst junction imbalance %.2e\n",
    run.InflowVolume, run.OutflowVolume, imbalance, run.StoredVolumeChange, run.WorstJunctionImbalance);
  EXPECT_LE(imbalance, 1e-4);
  EXPECT_LE(run.WorstJunctionImbalance, 1e-10);
}
}

TEST(OpenBFBenchmark, CommonCarotid) { RunBenchmark("cca"); }
TEST(OpenBFBenchmark, AorticBifurcation) { RunBenchmark("ibif"); }
