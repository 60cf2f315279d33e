// Boileau et al. 2015 benchmark cases against openBF's converged solutions (beta law, openBF's
// gamma and h0): relative RMS error over the last cycle at the five recorded cells, and
// conservation over the converged cycle.
#include "OpenBFComparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
void ExpectWithinBoileauTolerances(const std::string& name)
{
  // Tolerance 1e-6: a converged cycle, the stored volume returns to within 4e-7 of the inflow.
  const pamtk::testing::OpenBFRun run = pamtk::testing::RunOpenBF(
    std::string(PAMTK_TEST_DATA_DIR) + "/openbf/" + name, name, 1e-3, 1e-6);
  std::cout << "openBF " << name << ": " << pamtk::testing::FormatErrors(run);
  for (const auto& e : run.Errors)
  {
    EXPECT_LE(e.Pressure, 0.02) << e.Label;
    EXPECT_LE(e.Flow, 0.05) << e.Label;
  }
  EXPECT_TRUE(run.Cycle.Converged);
  const double imbalance =
    std::abs(run.Cycle.InflowVolume - run.Cycle.OutflowVolume) / run.Cycle.InflowVolume;
  std::cout << "  cycle volumes: in " << run.Cycle.InflowVolume << " m^3, out "
            << run.Cycle.OutflowVolume << " m^3, (in - out) / in = " << imbalance
            << ", worst junction imbalance " << run.Cycle.WorstJunctionImbalance << "\n";
  EXPECT_LE(imbalance, 1e-4);
  EXPECT_LE(run.Cycle.WorstJunctionImbalance, 1e-10);
}
}

TEST(OpenBFBenchmark, CommonCarotid)
{
  ExpectWithinBoileauTolerances("cca");
}

TEST(OpenBFBenchmark, AorticBifurcation)
{
  ExpectWithinBoileauTolerances("ibif");
}

TEST(OpenBFBenchmark, ADAN56)
{
  // 77 vessels, 31 Windkessels, 2 mm cells, vessels tapered as openBF builds them and its
  // conjunctions joined by total pressure (see hemo::TaperModel); the benchmark's tolerance.
  const pamtk::testing::OpenBFRun run =
    pamtk::testing::RunOpenBF(std::string(PAMTK_TEST_DATA_DIR) + "/openbf/adan56", "adan56", 2e-3,
      1e-5, 40, false, pamtk::hemo::TaperModel::OpenBF);
  std::cout << "openBF adan56: " << pamtk::testing::FormatErrors(run);
  for (const auto& e : run.Errors)
  {
    EXPECT_LE(e.Pressure, 0.02) << e.Label;
    EXPECT_LE(e.Flow, 0.05) << e.Label;
  }
  EXPECT_TRUE(run.Cycle.Converged);
  EXPECT_LE(run.Cycle.WorstJunctionImbalance, 1e-10);
  // Not the 1e-4 of the two-vessel cases: the characteristic vessel ends of 77 short vessels
  // leave 4.3e-4 at 2 mm (2.2e-4 at 1 mm), measured.
  const double imbalance =
    std::abs(run.Cycle.InflowVolume - run.Cycle.OutflowVolume) / run.Cycle.InflowVolume;
  std::cout << "  (in - out) / in = " << imbalance << "\n";
  EXPECT_LE(imbalance, 1e-3);
}
