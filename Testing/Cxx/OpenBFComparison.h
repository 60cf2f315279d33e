// Runs an openBF model with pamtk's solver and compares it with openBF's converged solution
// (Boileau et al. 2015's relative errors), for the tests and the benchmarks.
#ifndef pamtk_OpenBFComparison_h
#define pamtk_OpenBFComparison_h

#include "OpenBFModel.h"
#include "PeriodicSimulation.h"

#include <string>
#include <vector>

namespace pamtk::testing
{
struct VesselError
{
  std::string Label;
  double Pressure = 0.0; // max over the 5 recorded cells of sqrt(mean(((P - Pref) / Pref)^2))
  double Flow = 0.0;     // ... of sqrt(mean(((Q - Qref) / max |Qref|)^2))
};

struct OpenBFRun
{
  hemo::OpenBFModel Model;
  hemo::CycleResult Cycle;
  std::vector<VesselError> Errors;
  double Seconds = 0.0; // wall time of the run
  long CellUpdates = 0; // nodes x steps
};

/// Reads folder/name.yaml (cells of cellSize, or the model's M if useModelCells), runs cycles
/// to `tolerance` (from p = Pext), compares with folder/<label>_P.csv and _Q.csv. `taper`: see
/// hemo::TaperModel.
OpenBFRun RunOpenBF(const std::string& folder, const std::string& name, double cellSize,
  double tolerance, int maximumCycles = 40, bool useModelCells = true,
  hemo::TaperModel taper = hemo::TaperModel::Linear);

/// The error table as text.
std::string FormatErrors(const OpenBFRun& run);
}

#endif
