// A reader of openBF's YAML network models (INSIGNEO/openBF; the inputs of the Boileau et al.
// 2015 benchmark), with openBF's conventions: beta law p = Pext + beta (sqrt(A/A0) - 1),
// beta = sqrt(pi / A0) h0 E / (1 - 0.25), A0 at zero transmural pressure, h0 from R0 when
// absent, friction 2 (gamma + 2) pi nu u / A, three-element Windkessel outlets (R1, R2, Cc),
// the inlet flow from `inlet_file` (t [s], Q [m^3/s], one period). Plain C++ (yaml-cpp).
#ifndef pamtk_OpenBFModel_h
#define pamtk_OpenBFModel_h

#include "NetworkModel.h"

#include <string>
#include <vector>

namespace pamtk::hemo
{
struct OpenBFModel
{
  Network Net;
  double Period = 0.0;             // of the inlet flow [s]
  std::vector<std::string> Labels; // per vessel
};

/// How a vessel's radius goes from Rp to Rd.
enum class TaperModel
{
  /// R0 linear from Rp at x = 0 to Rd at x = L (what the model describes).
  Linear,
  /// What openBF's solver builds (src/vessel.jl, and initialise.jl of older versions):
  /// R0(x) = Rp + (Rd - Rp) / (M - 1) x with x in metres and M = max(M, 5, ceil(L / 1 mm)), so
  /// that a vessel tapers by only (Rd - Rp) L / (M - 1), about (Rd - Rp) x 1 mm. Use it to compare
  /// with openBF's own solutions (measured: ADAN56's aortic and arm vessels then agree within
  /// 1.5-2% instead of 2.5-3%).
  OpenBF
};

/// Reads an openBF model. cellSize [m] sets each vessel's node spacing (at least 5 cells)
/// unless the vessel gives `M` and useModelCells. A tapered vessel (Rp, Rd) gets R0 along it
/// by `taper` and a wall law per node; an outlet's reflection coefficient Rt acts on the
/// characteristics linearised about A = A0. Throws std::invalid_argument naming the file and
/// vessel for a missing key.
OpenBFModel ReadOpenBFModel(const std::string& path, double cellSize = 1e-3,
  bool useModelCells = true, TaperModel taper = TaperModel::Linear);

/// openBF's wall thickness when a vessel gives none: h0 = R0 (0.2802 e^{-505.3 R0} + 0.1324
/// e^{-11.14 R0}).
double OpenBFWallThickness(double R0);
}

#endif
