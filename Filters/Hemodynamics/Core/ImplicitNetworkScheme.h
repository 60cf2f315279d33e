// The implicit time step of the 1D network model: the four-point box scheme (Preissmann's, as
// hydraulic network codes use it) on the conservation form in area S and flow Q,
//   dS/dt + dQ/dx = 0,
//   dQ/dt + d(alpha Q^2 / S)/dx + (S / rho) dp/dx = S f_fr(S, Q / S),
// with p(S, x) each node's own wall law (so that a tapered vessel at rest stays at rest). On
// each cell [x_i, x_i+1] both equations are averaged over the cell's two nodes in time
// differences and weighted theta (new) and 1 - theta (old) in space differences; the nodes'
// conditions hold at the new time: junctions (9.9, 9.10), inlets, outlets, Windkessels and
// coronary beds (their capacitors weighted theta as the cells). The nonlinear system of a step is
// solved by Newton's method on its sparse Jacobian (SuiteSparse's KLU, the pattern analysed
// once), starting from the linear extrapolation of the last two states.
//
// Properties: no CFL limit (the step is the user's: accuracy, not stability); mass is conserved
// exactly (the cells' continuity equations add up to the change of the trapezoidal volume =
// the theta-weighted boundary flows); steady states are the second-order discretisation of the
// steady ODE. theta = 1/2 is second order in time and does not damp; theta > 1/2 damps the
// shortest waves (the scheme's sawtooth mode decays as (1 - theta) / theta per step) at a
// first-order error (theta - 1/2) dt. Reflection outlets are not supported (an error).
#ifndef pamtk_ImplicitNetworkScheme_h
#define pamtk_ImplicitNetworkScheme_h

#include "NetworkModel.h"

#include <memory>
#include <vector>

namespace pamtk::hemo
{
struct VesselState;

class ImplicitNetworkScheme
{
public:
  /// walls: per vessel, per node. Throws std::invalid_argument for a reflection outlet or theta
  /// outside [1/2, 1].
  ImplicitNetworkScheme(
    const Network& net, const std::vector<std::vector<WallLaw>>& walls, double theta);
  ~ImplicitNetworkScheme();
  ImplicitNetworkScheme(const ImplicitNetworkScheme&) = delete;
  ImplicitNetworkScheme& operator=(const ImplicitNetworkScheme&) = delete;

  /// Advances the state (S, u per vessel and node), the Windkessel capacitor pressures or a
  /// coronary bed's Ca pressure (pc, per node) and a coronary bed's Cim node pressure (pc2) from
  /// t to t + dt. Newton stops when the update is below tolerance (relative to the
  /// area, and to the flow scale for Q); throws SimulationError naming the time when it does
  /// not converge in maxIterations or a state is not positive and finite.
  void Advance(double t, double dt, std::vector<VesselState>& state, std::vector<double>& pc,
    std::vector<double>& pc2, double tolerance, int maxIterations);

  /// Newton iterations of the last step.
  int Iterations() const { return this->LastIterations; }

private:
  struct Solver; // the Jacobian and its KLU factors, kept out of this header
  struct End     // a vessel end at a node
  {
    int Vessel;
    bool AtStart;
  };
  void Assemble(double t, double dt);

  Network Net;
  std::vector<std::vector<WallLaw>> Walls;
  double Theta;
  std::vector<std::vector<End>> NodeEnds;
  std::vector<int> Offset;     // per vessel: its first unknown (S_0, Q_0, S_1, ...)
  std::vector<int> FirstCell;  // per vessel: its first cell's index among all cells
  std::vector<int> Capacitor;  // per node: the unknown of its (first) capacitor pressure, or -1
  std::vector<int> Capacitor2; // per node: a coronary bed's Cim node pressure, or -1
  int Unknowns = 0, Cells = 0;
  std::vector<double> X, Old, F, Delta;         // new and old unknowns, residual, Newton update
  std::vector<double> Previous;                 // the unknowns a step before Old (the predictor's)
  std::vector<double> Guess;                    // the predictor's extrapolation (reused)
  double PreviousStep = 0.0, PreviousEnd = 0.0; // that step's length and end time
  std::vector<double> OldFlux;                  // per cell: the old space terms (continuity, flow)
  std::vector<double> OldCapacitor;             // per node: the old flow into the (first) capacitor
  std::vector<double> OldCapacitor2;            // per node: the old flow into a coronary Cim
  std::vector<std::pair<int, int>> Pattern;     // (row, column) of every Jacobian entry, in order
  std::vector<int> Slot;                        // each entry's place in the matrix's values
  std::unique_ptr<Solver> LU;
  int LastIterations = 0;
};
}

#endif
