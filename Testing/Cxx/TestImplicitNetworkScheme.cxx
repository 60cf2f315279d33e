// Known answers of the implicit (box) scheme of the 1D network: a tapered vessel at rest stays
// at rest, every step conserves the volume exactly, steady Windkessel and resistance outlets,
// the pulse's travel time, second order in time at theta = 1/2, agreement with the explicit
// scheme, bad input.
#include "NetworkSolver.h"
#include "PeriodicSimulation.h"
#include "PulseTube.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

using namespace pamtk::hemo;
using pamtk::hemo::testing::PulseTube;

namespace
{
SolverOptions Implicit(double dt, double theta = 0.55)
{
  SolverOptions o;
  o.Scheme = TimeScheme::Implicit;
  o.TimeStep = dt;
  o.Theta = theta;
  return o;
}

/// A tapered vessel (2 -> 1 cm^2, Olufsen's wall) with a pulsatile inflow into a Windkessel.
Network TaperedWindkessel()
{
  Network net;
  net.FrictionLaw.Type = FrictionType::Profile;
  net.FrictionLaw.Gamma = 2.0;
  net.MomentumFluxCoefficient = 4.0 / 3.0;
  Vessel v;
  v.StartNode = 0;
  v.EndNode = 1;
  v.Length = 0.2;
  v.Cells = 40;
  for (int i = 0; i <= v.Cells; ++i)
  {
    WallLaw w;
    w.Type = WallLawType::Olufsen;
    w.S0 = 2e-4 - 1e-4 * i / v.Cells;
    w.BetaPa = 2e5;
    w.P0 = 1e4;
    v.NodeWalls.push_back(w);
  }
  v.Wall = v.NodeWalls[0];
  net.Vessels = { v };
  NodeCondition in;
  in.Kind = NodeKind::InletFlow;
  for (int i = 0; i <= 100; ++i)
  {
    const double t = 0.008 * i;
    in.Table.Times.push_back(t);
    in.Table.Values.push_back(5e-5 * std::max(0.0, std::sin(2.0 * M_PI * t / 0.8)) + 1e-5);
  }
  NodeCondition out;
  out.Kind = NodeKind::OutletWindkessel;
  out.R1 = 1e7;
  out.R2 = 1e8;
  out.C = 1e-9;
  out.VenousPressure = 1e3;
  net.Nodes = { in, out };
  return net;
}

}

TEST(ImplicitNetworkScheme, TaperedVesselAtRestStaysAtRest)
{
  Network net = TaperedWindkessel();
  net.Nodes[0].Table.Times = { 0.0 };
  net.Nodes[0].Table.Values = { 0.0 };
  net.Nodes[1].VenousPressure = 1e4;
  NetworkSolver solver(net, Implicit(1e-2), 1e4);
  for (int s = 0; s < 50; ++s)
    solver.Step(1e-2);
  double worstQ = 0.0, worstP = 0.0;
  for (int i = 0; i <= 40; ++i)
  {
    worstQ = std::max(worstQ, std::abs(solver.Flow(0, i)));
    worstP = std::max(worstP, std::abs(solver.Pressure(0, i) - 1e4));
  }
  EXPECT_LT(worstQ, 1e-16);
  EXPECT_LT(worstP, 1e-8);
}

TEST(ImplicitNetworkScheme, EveryStepConservesTheVolume)
{
  // V^{n+1} - V^n = dt [theta (in - out)^{n+1} + (1 - theta) (in - out)^n], V the trapezoidal
  // volume: the cells' continuity equations add up to it.
  const double theta = 0.55, dt = 2e-3;
  NetworkSolver solver(TaperedWindkessel(), Implicit(dt, theta), 1e4);
  double in0, out0;
  BoundaryFlows(solver, in0, out0);
  double v0 = NetworkVolume(solver), worst = 0.0, moved = 0.0;
  for (int s = 0; s < 400; ++s)
  {
    solver.Step(dt);
    double in1, out1;
    BoundaryFlows(solver, in1, out1);
    const double v1 = NetworkVolume(solver);
    const double expected = dt * (theta * (in1 - out1) + (1.0 - theta) * (in0 - out0));
    worst = std::max(worst, std::abs(v1 - v0 - expected));
    moved += dt * std::abs(in1);
    in0 = in1, out0 = out1, v0 = v1;
  }
  std::cout << "largest volume error of a step " << worst << " m^3, " << worst / moved
            << " of the volume moved\n";
  EXPECT_LT(worst / moved, 1e-12);
}

TEST(ImplicitNetworkScheme, SteadyWindkesselIsItsResistances)
{
  Network net = TaperedWindkessel();
  net.Nodes[0].Table.Times = { 0.0 };
  net.Nodes[0].Table.Values = { 2e-5 };
  NetworkSolver solver(net, Implicit(0.05), 1e4);
  for (int s = 0; s < 400; ++s)
    solver.Step(0.05);
  const double Q = 2e-5;
  EXPECT_NEAR(solver.Flow(0, 40), Q, 1e-9 * Q);
  EXPECT_NEAR(solver.CapacitorPressure(1), 1e3 + 1e8 * Q, 1e-6);
  EXPECT_NEAR(solver.Pressure(0, 40), 1e3 + 1.1e8 * Q, 1e-6);
}

TEST(ImplicitNetworkScheme, SmallPulseTravelsAtTheWaveSpeed)
{
  NetworkSolver solver(PulseTube(1200), Implicit(1e-3, 0.5));
  const pamtk::hemo::testing::PulsePeaks peaks = pamtk::hemo::testing::MeasurePulse(solver);
  std::cout << "implicit: pulse speed " << peaks.Speed << " m/s (c_k = 5), peak ratio "
            << peaks.HeightRatio << "\n";
  EXPECT_NEAR(peaks.Speed, 5.0, 0.01 * 5.0);
  EXPECT_NEAR(peaks.HeightRatio, 1.0, 0.02); // inviscid, matched: the pulse keeps its height
}

TEST(ImplicitNetworkScheme, SecondOrderInTimeAtHalfTheta)
{
  // The pressure along the tube (h = 2 cm) at t = 0.5 s with dt = 2, 1, 1/2 ms (Courant 0.5 to
  // 0.125) and theta = 1/2: the largest difference to dt = 1/32 ms on the same cells falls by
  // about 4 per halving.
  const auto run = [](double dt)
  {
    NetworkSolver solver(PulseTube(300), Implicit(dt, 0.5));
    solver.AdvanceTo(0.5);
    std::vector<double> p;
    for (int i = 0; i <= 300; ++i)
      p.push_back(solver.Pressure(0, i));
    return p;
  };
  const std::vector<double> reference = run(1e-3 / 32.0);
  const auto error = [&](double dt)
  {
    const std::vector<double> p = run(dt);
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      worst = std::max(worst, std::abs(p[i] - reference[i]));
    return worst;
  };
  const double e1 = error(2e-3), e2 = error(1e-3), e3 = error(0.5e-3);
  std::cout << "implicit, theta 1/2: errors " << e1 << " " << e2 << " " << e3 << " Pa, orders "
            << std::log2(e1 / e2) << ", " << std::log2(e2 / e3) << "\n";
  EXPECT_GT(std::log2(e1 / e2), 1.8);
  EXPECT_GT(std::log2(e2 / e3), 1.8);
}

TEST(ImplicitNetworkScheme, AgreesWithTheExplicitScheme)
{
  // The tapered Windkessel's inlet pressure over the second cycle: implicit (dt 1 ms) and
  // explicit (the CFL step) within 1% of the pulse pressure.
  NetworkSolver implicit(TaperedWindkessel(), Implicit(1e-3), 1e4);
  NetworkSolver explicitSolver(TaperedWindkessel(), {}, 1e4);
  double worst = 0.0, lo = 1e300, hi = -1e300;
  for (int s = 1; s <= 1600; ++s)
  {
    implicit.AdvanceTo(s * 1e-3);
    explicitSolver.AdvanceTo(s * 1e-3);
    if (s <= 800)
      continue;
    const double p = explicitSolver.Pressure(0, 0);
    worst = std::max(worst, std::abs(implicit.Pressure(0, 0) - p));
    lo = std::min(lo, p), hi = std::max(hi, p);
  }
  std::cout << "implicit against explicit: largest inlet pressure difference " << worst << " Pa, "
            << worst / (hi - lo) << " of the pulse pressure\n";
  EXPECT_LT(worst / (hi - lo), 0.01);
}

TEST(ImplicitNetworkScheme, JunctionsBalanceTheirFlows)
{
  // A pulse through a bifurcation: the junction's sum of flows, relative to its largest flow.
  Network net = PulseTube(60);
  net.Vessels[0].EndNode = 2;
  Vessel a = net.Vessels[0], b = net.Vessels[0];
  a.StartNode = b.StartNode = 2;
  a.EndNode = 1;
  b.EndNode = 3;
  a.Length = b.Length = 1.0;
  a.Wall.S0 = b.Wall.S0 = 0.5e-4;
  net.Vessels.push_back(a);
  net.Vessels.push_back(b);
  NodeCondition junction;
  net.Nodes.push_back(junction);
  net.Nodes.push_back(net.Nodes[1]);
  NetworkSolver solver(net, Implicit(1e-3));
  double worst = 0.0;
  for (int s = 0; s < 1500; ++s)
  {
    solver.Step(1e-3);
    worst = std::max(worst, solver.WorstJunctionImbalance());
  }
  std::cout << "implicit: worst junction imbalance " << worst << "\n";
  EXPECT_GT(std::abs(solver.Flow(1, 0)), 0.0);
  EXPECT_LT(worst, 1e-9);
}

TEST(ImplicitNetworkScheme, BadInputIsRejected)
{
  Network net = PulseTube(10);
  EXPECT_THROW(NetworkSolver(net, Implicit(0.0)), std::invalid_argument);       // no step
  EXPECT_THROW(NetworkSolver(net, Implicit(1e-3, 0.4)), std::invalid_argument); // theta < 1/2
  net.Nodes[1].Kind = NodeKind::OutletReflection;
  try
  {
    NetworkSolver solver(net, Implicit(1e-3));
    ADD_FAILURE() << "a reflection outlet should be an error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("reflection"), std::string::npos) << e.what();
  }
  // Draining a vessel faster than it holds: no state, a SimulationError (not a hang).
  Network drain = PulseTube(10);
  drain.Nodes[0].Table.Times = { 0.0 };
  drain.Nodes[0].Table.Values = { -1.0 };
  NetworkSolver solver(drain, Implicit(0.1));
  EXPECT_THROW(
    {
      for (int s = 0; s < 100; ++s)
        solver.Step(0.1);
    },
    SimulationError);
}
