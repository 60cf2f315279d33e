// A vascular graph (one polyline per vessel, vessels meeting at shared end points, as
// vtkCenterlineGraphBuilder / vtkCenterlineGraphMesher write it) as a 1D network of the paper's
// Sect. 9.2: each vessel's length, lumen, wave speed (given, or Moens-Korteweg from the wall's
// Young modulus and thickness) and stenosis model (diameter and friction factors, the
// Young-Tsai expansion loss), inlets where vessels start at a free end, outlets where they end
// at one. The openBF reader (OpenBFModel.h) is the other way into a Network. Plain C++, SI.
#ifndef pamtk_GraphNetwork_h
#define pamtk_GraphNetwork_h

#include "NetworkModel.h"

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pamtk::hemo
{
/// One vessel of the graph: its polyline (the graph's point ids and their positions [m]) and
/// the per-vessel values it carries, by the cell-array names vtkNetworkHemodynamics documents
/// ("Length" [m], "Radius" [m] (required), "StenosisDiameterFactor", "StenosisResistanceFactor",
/// "YoungModulus" [Pa] with "WallThickness" [m], "WaveSpeed" [m/s], "Beta" [Pa],
/// "StartResistance", "EndResistance" [Pa s/m^3], "StenosisExpansionCoefficient").
struct GraphVessel
{
  std::vector<long long> Points;
  std::vector<std::array<double, 3>> Positions;
  std::map<std::string, double> Values;
};

enum class InletQuantity
{
  Flow,
  Velocity,
  Pressure
};
enum class OutletModel
{
  Resistance,
  Windkessel,
  Reflection
};

struct GraphNetworkOptions
{
  double Density = pamtk::BloodDensity; ///< [kg/m^3]
  Friction FrictionLaw;                 ///< the friction law (its Nu: viscosity / density)
  WallLawType Wall = WallLawType::ExpLn;
  double ReferencePressure = 0.0;            ///< [Pa]
  double DefaultWaveSpeed = 5.0;             ///< [m/s] where no wave speed is given
  double CellSize = 1e-3;                    ///< [m] the largest node spacing
  double DefaultExpansionCoefficient = 1.52; ///< Young & Tsai's Kt
  InletQuantity Inlet = InletQuantity::Flow;
  PeriodicTable InletTable; ///< Q(t), u(t) or p(t) of every inlet
  OutletModel Outlet = OutletModel::Resistance;
  /// The defaults of the outlets' values; `OutletValue(point, name, default)` overrides them
  /// per end point ("OutletResistance", "WindkesselR1", "WindkesselR2", "WindkesselC",
  /// "ReflectionCoefficient").
  double OutletResistance = 0.0, WindkesselR1 = 0.0, WindkesselR2 = 0.0, WindkesselC = 0.0;
  double OutletReflection = 0.0;
  double VenousPressure = 0.0; ///< [Pa]
  bool TotalPressureJunctions = false;
  std::function<double(long long point, const std::string& name, double fallback)> OutletValue;
};

/// The network and, per vessel, the abscissa of its polyline's points scaled to the vessel's
/// length [m] (to sample the solution back onto the graph's points).
struct GraphNetwork
{
  Network Net;
  std::vector<std::vector<double>> Abscissa;
};

/// Throws std::invalid_argument naming the vessel for fewer than 2 points, a radius or length
/// that is not positive and finite; the network is validated by the solver.
GraphNetwork BuildGraphNetwork(
  const std::vector<GraphVessel>& vessels, const GraphNetworkOptions& options);
}

#endif
