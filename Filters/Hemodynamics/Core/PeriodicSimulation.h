// Cardiac cycles until the cycle-to-cycle change of pressure is below a tolerance, with the
// last cycle recorded: plain C++.
#ifndef pamtk_PeriodicSimulation_h
#define pamtk_PeriodicSimulation_h

#include "NetworkSolver.h"

#include <functional>
#include <vector>

namespace pamtk::hemo
{
struct CycleOptions
{
  double Period = 1.0; // [s]
  int MaximumCycles = 30;
  /// Converged when, for every vessel, the largest change of its mid-point pressure between two
  /// consecutive cycles is below Tolerance x its pulse pressure (max - min over the cycle; 1% of
  /// the pressure when the flow is nearly steady and the pulse smaller).
  double Tolerance = 1e-3;
  int SamplesPerCycle = 100;
  /// The most time steps the run may take (1e8: hours of work): a period or wave speed that
  /// asks for more (the CFL step dt = CFL h / (|u| + c) estimated at the start) is an error
  /// naming the figures rather than a run that does not end.
  double MaximumSteps = 1e8;
  /// Called after each cycle with the cycles run and MaximumCycles (a bound: the run stops
  /// when the flow is periodic).
  std::function<void(int cycles, int maximumCycles)> Progress;
};

struct CycleResult
{
  int Cycles = 0;
  bool Converged = false;
  double Norm = 0.0;                   // the last cycle-to-cycle change (relative, see Tolerance)
  int WorstVessel = -1;                // where it is largest
  double WorstJunctionImbalance = 0.0; // over the last cycle (see NetworkSolver)
  /// The last cycle: sample times (absolute) and the states at them.
  std::vector<double> Times;
  std::vector<std::vector<VesselState>> Snapshots;
  /// Over the last cycle: volume in at the inlets, out at the outlets, and the change of the
  /// volume held by the vessels [m^3] (trapezoidal rule on every time step).
  double InflowVolume = 0.0;
  double OutflowVolume = 0.0;
  double StoredVolumeChange = 0.0;
  long Steps = 0; // time steps taken in all
  /// Per vessel, at its mid-point over every time step of the last cycle: the largest velocity,
  /// flow and pressure, and their time means (trapezoidal rule).
  struct MidPointStatistics
  {
    double PeakVelocity = -1e300, PeakFlow = -1e300, PeakPressure = -1e300;
    double MeanVelocity = 0.0, MeanFlow = 0.0, MeanPressure = 0.0;
  };
  std::vector<MidPointStatistics> MidPoint;
};

/// Runs the solver from its current time, whole cycles, until converged or MaximumCycles.
CycleResult RunCycles(NetworkSolver& solver, const CycleOptions& options);

/// Net flow into the network at its inlets (in) and out at its outlets (out) now [m^3/s].
void BoundaryFlows(const NetworkSolver& solver, double& in, double& out);

/// The volume held by the vessels now (trapezoidal rule along each vessel) [m^3].
double NetworkVolume(const NetworkSolver& solver);
}

#endif
