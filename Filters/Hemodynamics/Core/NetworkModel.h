// The 1D network model of Sect. 9.2 of the paper (eqs 9.6-9.12): vessels, junctions and
// boundary conditions, in SI units. Plain C++, no VTK.
#ifndef pamtk_NetworkModel_h
#define pamtk_NetworkModel_h

#include "WallLaw.h"

#include <string>
#include <vector>

namespace pamtk::hemo
{
/// A periodic function given by samples (t_i, v_i), interpolated linearly and repeated with
/// Period (the last sample's time if Period <= 0). A single sample is a constant.
struct PeriodicTable
{
  std::vector<double> Times;
  std::vector<double> Values;
  double Period = 0.0;
  double operator()(double t) const;
  /// Throws std::invalid_argument if empty, unsorted, not finite, starting before t = 0 or
  /// spanning more than Period (when Period > 0).
  void Validate(const std::string& what) const;
};

struct Vessel
{
  std::string Name;
  int StartNode = -1;
  int EndNode = -1;
  double Length = 0.0; // [m]
  int Cells = 10;      // node spacing h = Length / Cells
  WallLaw Wall;
  /// R_k^l of (9.9) at the vessel's start (x = 0) and end (x = L) [Pa s / m^3].
  double StartResistance = 0.0;
  double EndResistance = 0.0;
  /// A flow-dependent loss K |Q| Q added to R_k^l Q at each end [Pa s^2 / m^6]: the
  /// expansion loss of a stenosis, K = Kt rho / 2 (1 / S_s - 1 / S_0)^2 (Young and Tsai 1973).
  /// It applies at junctions and resistance or Windkessel outlets.
  double StartLoss = 0.0;
  double EndLoss = 0.0;
  /// Multiplies the friction f_fr: a stenosis's resistance factor (the paper: x3).
  double FrictionFactor = 1.0;
  /// A tapered vessel: one wall law per node (Cells + 1 of them); empty: Wall everywhere.
  std::vector<WallLaw> NodeWalls;
};

/// The wall law at each node of a vessel (NodeWalls, or Wall repeated), density rho.
std::vector<WallLaw> ExpandNodeWalls(const Vessel& vessel, double rho);

enum class NodeKind
{
  Junction,         // (9.9, 9.10): two or more vessels
  InletFlow,        // Q(t) into the network [m^3/s]
  InletVelocity,    // u(t) into the network [m/s]
  InletPressure,    // p(t) [Pa]
  OutletResistance, // p - Pv = R Q
  OutletWindkessel, // three-element Windkessel: R1, then C parallel to R2 to Pv
  OutletReflection, // a reflection coefficient Rt of the incoming to the outgoing wave
  /// A coronary bed (Kim et al. 2010, svOneDSolver's CORONARY): R1 (Ra), then C (Ca) to 0,
  /// then R2 (Ram), then C2 (Cim) to the intramyocardial pressure Table(t), then R3 (Rv) to
  /// VenousPressure.
  OutletCoronary
};

struct NodeCondition
{
  NodeKind Kind = NodeKind::Junction;
  PeriodicTable Table; // Q(t) or p(t) of an inlet; a coronary outlet's intramyocardial p(t)
  double R1 = 0.0;     // resistance [Pa s / m^3] (OutletResistance: R)
  double R2 = 0.0;
  double C = 0.0;  // compliance [m^3 / Pa]
  double R3 = 0.0; // OutletCoronary: the venous resistance Rv [Pa s / m^3]
  double C2 = 0.0; // OutletCoronary: the intramyocardial compliance Cim [m^3 / Pa]
  double VenousPressure = 0.0;
  /// OutletReflection: the linearised incoming characteristic is -Rt times the outgoing one
  /// about the state at VenousPressure (Rt = 0: non-reflecting, 1: closed, -1: open end).
  double Reflection = 0.0;
  /// Junction: the pressure of (9.9) is the static p_k (the paper's) or the total
  /// p_k + rho u_k^2 / 2 (Bernoulli across the junction: Sherwin et al. 2003, and openBF at its
  /// one-to-one conjunctions).
  bool TotalPressure = false;
};

struct Network
{
  std::vector<Vessel> Vessels;
  std::vector<NodeCondition> Nodes;
  Friction FrictionLaw;
  double Rho = pamtk::BloodDensity;
  /// The momentum-flux (Coriolis) coefficient alpha of the velocity profile, d(alpha Q^2 / S)/dx
  /// in the momentum equation: 1 (default: a flat profile in the convective term, openBF's and
  /// the paper's), 4/3 for Poiseuille's, 1 + 1 / (n + 1) for svOneDSolver's profile exponent n.
  /// In the velocity form it is the source -(alpha - 1) u (du/dx + dQ/dx / S).
  double MomentumFluxCoefficient = 1.0;
  /// Throws std::invalid_argument naming the vessel or node for L <= 0, non-positive areas or
  /// wave speeds, bad node ids, a boundary condition on a junction or the reverse, no inlet,
  /// a connected part without an inlet (naming its vessels), an inlet table with negative
  /// times or spanning more than its period.
  void Validate() const;
};
}

#endif
