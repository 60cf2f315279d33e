// Speed and accuracy of the network solver on openBF's ADAN56 (77 vessels, 31 Windkessels):
// wall time per cardiac cycle, cell-updates per second, and every vessel's error against
// openBF's converged solution. A harness that prints figures (the run takes minutes).
//   pamtkBenchmarkHemodynamics [CELL_SIZE_M] [MODEL_FOLDER NAME] [--openbf-taper]
#include "OpenBFComparison.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  // --openbf-taper anywhere: vessels taper as openBF's solver builds them (hemo::TaperModel).
  std::vector<std::string> args;
  pamtk::hemo::TaperModel taper = pamtk::hemo::TaperModel::Linear;
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--openbf-taper")
      taper = pamtk::hemo::TaperModel::OpenBF;
    else
      args.emplace_back(argv[i]);
  }
  const double cellSize = args.size() > 0 ? std::atof(args[0].c_str()) : 2e-3;
  const std::string folder = args.size() > 2 ? args[1] : PAMTK_TEST_DATA_DIR "/openbf/adan56";
  const std::string name = args.size() > 2 ? args[2] : "adan56";
  // ADAN56 gives M per vessel (about 1 mm); the benchmark uses cellSize instead.
  const pamtk::testing::OpenBFRun run =
    pamtk::testing::RunOpenBF(folder, name, cellSize, 1e-5, 40, false, taper);
  long nodes = 0;
  for (const auto& v : run.Model.Net.Vessels)
    nodes += v.Cells + 1;
  std::printf("%s: %zu vessels, %ld nodes\n", name.c_str(), run.Model.Net.Vessels.size(), nodes);
  std::printf("wall time per cardiac cycle: %.3f s (one core)\n", run.Seconds / run.Cycle.Cycles);
  std::cout << pamtk::testing::FormatErrors(run);
  double worstP = 0, worstQ = 0;
  for (const auto& e : run.Errors)
  {
    worstP = std::max(worstP, e.Pressure);
    worstQ = std::max(worstQ, e.Flow);
  }
  std::printf("worst errors: pressure %.2f%%, flow %.2f%%; (in - out) / in over the cycle %.2e\n",
    100 * worstP, 100 * worstQ,
    (run.Cycle.InflowVolume - run.Cycle.OutflowVolume) / run.Cycle.InflowVolume);
  return 0;
}
