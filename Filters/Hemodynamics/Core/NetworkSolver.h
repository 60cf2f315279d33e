// Explicit solver of the 1D network model (Sect. 9.2 of the paper).
//
// Per vessel, on nodes x_i = i h, the system (9.6, 9.7) in the conservation form
//   d/dt (S, u) + d/dx (S u, u^2/2 + p(S)/rho) = (0, f_fr(S, u))
// is advanced by a hybrid scheme: the second-order two-step Lax-Wendroff (Richtmyer) update
// where it is smooth, and the first-order monotone Rusanov update at nodes where the
// second-order one would create a new extremum. At vessel ends the compatibility condition
// along the outgoing characteristic (du +- c/S dS = f dt along dx/dt = u +- c, taken at the
// foot of the characteristic: the grid-characteristic method) gives u = a + b S; junctions solve
// (9.9, 9.10) with these relations by Newton, inlets and outlets their boundary condition.
// dt = CFL min h / (|u| + c(S)), recomputed every step. With SolverOptions::Scheme Implicit the
// steps are ImplicitNetworkScheme's instead (the box scheme at a given dt; same model, same
// state and interface).
#ifndef pamtk_NetworkSolver_h
#define pamtk_NetworkSolver_h

#include "ImplicitNetworkScheme.h"
#include "NetworkModel.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pamtk::hemo
{
/// A failure of the simulation (negative area, Newton failure, unstable step), with the vessel
/// or junction and the time in its message.
class SimulationError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct VesselState
{
  std::vector<double> S; // area at the nodes [m^2]
  std::vector<double> U; // velocity [m/s]
};

/// Explicit: the hybrid Lax-Wendroff / Rusanov scheme above, its step the CFL's. Implicit: the
/// box scheme of ImplicitNetworkScheme.h, its step TimeStep (no stability limit; mass conserved
/// exactly), for stiff networks whose shortest cells would make the CFL step tiny.
enum class TimeScheme
{
  Explicit,
  Implicit
};

struct SolverOptions
{
  TimeScheme Scheme = TimeScheme::Explicit;
  double TimeStep = 0.0;           ///< the implicit scheme's step [s] (required, > 0)
  double Theta = 0.55;             ///< the implicit scheme's time weight, in [1/2, 1]
  double ImplicitTolerance = 1e-9; ///< the implicit Newton's relative update
  double Courant = 0.9;
  double NewtonTolerance = 1e-12; // relative residual
  int NewtonIterations = 50;
};

class NetworkSolver
{
public:
  /// Validates the network (throws std::invalid_argument) and starts from rest: S = S0
  /// (or the area at the initial pressure), u = 0.
  NetworkSolver(Network network, SolverOptions options = {}, double initialPressure = 0.0);

  /// Replaces the state (its shape the vessels' nodes; areas > 0, everything finite): a start
  /// other than rest. Throws std::invalid_argument naming the vessel otherwise.
  void SetState(std::vector<VesselState> state);

  /// One step of at most maxDt (and at most the CFL step, or the implicit TimeStep); returns the
  /// step taken.
  double Step(double maxDt);
  /// Advances to time t exactly (the last step is shortened).
  void AdvanceTo(double t);

  double Time() const { return this->T; }
  const Network& Model() const { return this->Net; }
  const std::vector<VesselState>& State() const { return this->States; }
  double Pressure(int vessel, int node) const;
  double Flow(int vessel, int node) const;
  /// The largest stable step now: CFL min h / (|u| + c).
  double StableTimeStep() const;
  /// Largest |sum eps S u| over the junctions after the last step, relative to the largest
  /// flow there (or to 1e-6 S c when the flows are smaller: the round-off floor of the
  /// characteristic relations is 1e-16 S c). The implicit scheme: the same measure of its
  /// Newton-solved junctions.
  double WorstJunctionImbalance() const { return this->JunctionImbalance; }
  /// The implicit scheme's Newton iterations over every step so far (0 for the explicit one).
  long ImplicitIterations() const { return this->NewtonCount; }
  /// The wall law at a node of a vessel.
  const WallLaw& Wall(int vessel, int node) const { return this->Walls[vessel][node]; }
  /// Windkessel capacitor pressure of a node, or a coronary bed's Ca (capacitor 0) and Cim
  /// (capacitor 1) node pressures (0 for other nodes).
  double CapacitorPressure(int node, int capacitor = 0) const
  {
    return capacitor == 0 ? this->Pc[node] : this->Pc2[node];
  }

private:
  /// u = U + B (S - Sf) at a vessel end, from the outgoing characteristic (Sf: the area at its
  /// foot). Written about the foot, not as u = A + B S, so that u (and the junction's mass
  /// balance) keeps full precision when u << c.
  struct EndRelation
  {
    double Sf, U, B;
    double Velocity(double S) const { return this->U + this->B * (S - this->Sf); }
    /// d(S u)/dS
    double FlowSlope(double S) const { return this->Velocity(S) + this->B * S; }
  };
  struct Connection // a vessel end at a node
  {
    int Vessel;
    bool AtStart; // x = 0 (outgoing, eps = -1) or x = L (incoming, eps = +1)
  };
  EndRelation Compatibility(int vessel, bool atStart, double dt) const;
  void UpdateInterior(int vessel, double dt, VesselState& next);
  void SolveJunction(
    int node, const std::vector<EndRelation>& relations, std::vector<VesselState>& next);
  /// |sum of the flows into a junction| in `states`, relative to the largest of them (or to 1e-6
  /// of the characteristic flux S c when the flows are smaller).
  double JunctionBalance(int node, const std::vector<VesselState>& states) const;
  void SolveBoundary(
    int node, const EndRelation& relation, double dt, std::vector<VesselState>& next);
  std::string Where(int vessel) const;
  [[noreturn]] void ThrowBadState(int vessel, int node) const;

  Network Net;
  SolverOptions Options;
  double T = 0.0;
  std::vector<VesselState> States;
  std::vector<std::vector<WallLaw>> Walls; // per vessel, per node
  std::vector<std::vector<Connection>> NodeConnections;
  std::vector<double> Pc;  // Windkessel capacitor pressures, a coronary bed's Ca pressure
  std::vector<double> Pc2; // a coronary bed's Cim node pressure
  double JunctionImbalance = 0.0;
  std::unique_ptr<ImplicitNetworkScheme> Implicit; // the implicit scheme, or null
  long NewtonCount = 0;
  std::vector<VesselState> Next;      // the state being computed (kept to reuse its buffers)
  std::vector<EndRelation> Relations; // the end relations at one node (reused)
  struct NodeValues // per vessel and node this step: momentum flux, wave speed, friction
  {
    std::vector<double> G, C, F;
  };
  std::vector<NodeValues> Nodes;
  void EvaluateNodes();
  /// -(alpha - 1) u (du/dx + dQ/dx / S) at a node (the momentum-flux coefficient's source).
  double MomentumFluxSource(int vessel, int node) const;
  /// The wall law and friction at a vessel's nodes (or half-points) as arrays with their
  /// reciprocals precomputed: the hot loops' form of WallLaw::PressureAndWaveSpeed and Friction,
  /// one division and two roots per point (vectorised for the beta law). Same formulas, the
  /// same results to round-off. One wall law type per vessel.
  struct PointLaws
  {
    WallLawType Type = WallLawType::ExpLn;
    std::vector<double> InvS0, S0, P0;
    std::vector<double> A; // beta (Beta), E (Olufsen) or rho c_k^2 (ExpLn)
    std::vector<double> B; // beta / (2 rho) (Beta), E / (2 rho) (Olufsen) or c_k^2 (ExpLn)
    double Viscous = 0.0;  // -4 pi nu (paper friction) or -2 (gamma + 2) pi nu (profile)
    double Paper = 0.0;    // 1 for the paper's friction (9.8), 0 for the profile law
    PointLaws(const std::vector<WallLaw>& walls, const Friction& friction, double factor);
    /// p / rho and, if c is not null, c at areas S[0, n); f_fr at (S, u).
    void Evaluate(int n, const double* S, const double* u, double invRho, double* pRho, double* c,
      double* f) const;
  };
  std::vector<PointLaws> NodeLaws; // per vessel, at nodes
  std::vector<PointLaws> HalfLaws; // per vessel, between nodes j and j + 1
  struct Scratch                   // per-step work arrays of UpdateInterior, reused
  {
    std::vector<double> HS, HU, HFS, HFU, HF;
  } Work;
  struct JunctionScratch // per-junction work arrays of SolveJunction, reused
  {
    std::vector<double> S, Eps, R, K, J, G, Res;
  } JunctionWork;
};
}

#endif
