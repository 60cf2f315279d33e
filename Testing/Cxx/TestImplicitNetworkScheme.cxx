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
  // A pulse through a symmetric bifurcation whose daughters' admittances add up to the parent's
  // (no reflection; inviscid): the junction's sum of flows relative to its largest flow, the
  // three ends' pressures (the junction's other condition, static pressure here), the two
  // daughters' equal share, and each daughter's peak flow: half the inflow's 1e-7 m^3/s, as the
  // explicit scheme's (measured: 4.998e-8 and 4.986e-8 at 600 cells, theta 1/2).
  Network net = PulseTube(600);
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
  NetworkSolver solver(net, Implicit(1e-3, 0.5)); // theta 1/2: no damping of the pulse
  NetworkSolver explicitSolver(net);
  const int parentEnd = net.Vessels[0].Cells;
  double worst = 0.0, pressures = 0.0, shares = 0.0, peak = 0.0, peakExplicit = 0.0;
  for (int s = 0; s < 1500; ++s)
  {
    solver.Step(1e-3);
    while (explicitSolver.Time() < solver.Time() - 1e-12)
      explicitSolver.Step(solver.Time() - explicitSolver.Time());
    worst = std::max(worst, solver.WorstJunctionImbalance());
    const double p = solver.Pressure(0, parentEnd);
    pressures = std::max({ pressures, std::abs(solver.Pressure(1, 0) - p) / std::abs(p),
      std::abs(solver.Pressure(2, 0) - p) / std::abs(p) });
    shares = std::max(shares,
      std::abs(solver.Flow(1, 0) - solver.Flow(2, 0)) /
        std::max(std::abs(solver.Flow(1, 0)), 1e-12));
    peak = std::max(peak, solver.Flow(1, 0));
    peakExplicit = std::max(peakExplicit, explicitSolver.Flow(1, 0));
  }
  std::cout << "implicit: worst junction imbalance " << worst << ", pressures apart " << pressures
            << " of the parent's, daughters' flows apart " << shares
            << " of theirs, daughter's peak flow " << peak << " against the explicit "
            << peakExplicit << " m^3/s\n";
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(pressures, 1e-9);
  EXPECT_LT(shares, 1e-9);
  EXPECT_NEAR(peak, 0.5e-7, 0.01 * 0.5e-7);
  EXPECT_NEAR(peak, peakExplicit, 0.01 * peakExplicit);
}

namespace
{
/// A short, almost rigid tube (its outflow is its inflow Q0 to 1e-6) into a coronary bed whose
/// intramyocardial pressure is a sine of period 0.8 s.
Network CoronaryTube(double Q0)
{
  Network net = TaperedWindkessel();
  Vessel& v = net.Vessels[0];
  v.Length = 0.02;
  v.Cells = 10;
  v.NodeWalls.clear();
  v.Wall.Type = WallLawType::Olufsen;
  v.Wall.S0 = 1e-5;
  v.Wall.BetaPa = 1e10;
  v.Wall.P0 = 0.0;
  net.Nodes[0].Table.Times = { 0.0 };
  net.Nodes[0].Table.Values = { Q0 };
  NodeCondition& c = net.Nodes[1];
  c.Kind = NodeKind::OutletCoronary;
  c.R1 = 1e10, c.R2 = 1.6e10, c.R3 = 5e9, c.C = 8e-12, c.C2 = 7e-11, c.VenousPressure = 500.0;
  c.Table = {};
  for (int i = 0; i <= 80; ++i)
  {
    c.Table.Times.push_back(0.01 * i);
    c.Table.Values.push_back(4e3 * (1.0 - std::cos(2.0 * M_PI * 0.01 * i / 0.8)));
  }
  return net;
}

/// The coronary circuit driven by a constant outflow Q0 from (P1, P2) at t = 0, integrated by
/// RK4 in steps of 1e-5 s: Ca P1' = Q0 - (P1 - P2) / Ram, Cim (P2 - Pim)' = (P1 - P2) / Ram - (P2 -
/// Pv) / Rv, with Pim' the table's (piecewise-constant) slope.
std::pair<double, double> CoronaryCircuit(
  const NodeCondition& c, double Q0, double p1, double p2, double end)
{
  const auto slope = [&](double t)
  {
    const double h = 1e-7;
    return (c.Table(t + h) - c.Table(t - h)) / (2.0 * h);
  };
  const auto rates = [&](double t, double a, double b, double& da, double& db)
  {
    const double micro = (a - b) / c.R2;
    da = (Q0 - micro) / c.C;
    db = (micro - (b - c.VenousPressure) / c.R3) / c.C2 + slope(t);
  };
  const double h = 1e-5;
  for (double t = 0.0; t < end - 0.5 * h; t += h)
  {
    double a1, b1, a2, b2, a3, b3, a4, b4;
    rates(t, p1, p2, a1, b1);
    rates(t + h / 2, p1 + h / 2 * a1, p2 + h / 2 * b1, a2, b2);
    rates(t + h / 2, p1 + h / 2 * a2, p2 + h / 2 * b2, a3, b3);
    rates(t + h, p1 + h * a3, p2 + h * b3, a4, b4);
    p1 += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    p2 += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
  }
  return { p1, p2 };
}
}

TEST(ImplicitNetworkScheme, CoronaryOutletSteadyIsItsResistances)
{
  // Constant inflow and intramyocardial pressure: p = Pv + Q (Ra + Ram + Rv), by both schemes.
  const double Q0 = 1e-6;
  Network net = CoronaryTube(Q0);
  net.Nodes[1].Table.Times = { 0.0 };
  net.Nodes[1].Table.Values = { 3e3 };
  net.Nodes[1].C2 = 7e-12;          // time constants of about 0.2 s
  net.Vessels[0].Wall.BetaPa = 1e7; // a compliant tube: a longer explicit step
  for (const bool implicit : { false, true })
  {
    NetworkSolver solver(net, implicit ? Implicit(0.01) : SolverOptions{}, 500.0);
    solver.AdvanceTo(5.0);
    const NodeCondition& c = net.Nodes[1];
    EXPECT_NEAR(solver.Pressure(0, 10), c.VenousPressure + Q0 * (c.R1 + c.R2 + c.R3), 1e-3)
      << (implicit ? "implicit" : "explicit");
    EXPECT_NEAR(solver.CapacitorPressure(1, 0), c.VenousPressure + Q0 * (c.R2 + c.R3), 1e-3);
    EXPECT_NEAR(solver.CapacitorPressure(1, 1), c.VenousPressure + Q0 * c.R3, 1e-3);
  }
}

TEST(ImplicitNetworkScheme, CoronaryOutletFollowsItsCircuit)
{
  // A rigid tube's outflow is its inflow: the bed's two pressures over a cycle of the
  // intramyocardial pressure, against the circuit integrated by RK4, within 0.2% of their range
  // (implicit at dt 0.5 ms and its default theta, explicit at the CFL step); the outlet's
  // p - P1 = Ra q at every sample. The implicit error is first order in dt (1.4e-3 at 1 ms,
  // 3.5e-4 at 0.25 ms, for theta 0.55 and 0.5 alike): the start from rest does not meet the
  // outlet's condition, a jump its first step takes.
  const double Q0 = 1e-6;
  const Network net = CoronaryTube(Q0);
  const NodeCondition& c = net.Nodes[1];
  for (const bool implicit : { false, true })
  {
    NetworkSolver solver(net, implicit ? Implicit(5e-4) : SolverOptions{}, 500.0);
    double worst = 0.0, lo = 1e300, hi = -1e300;
    for (int s = 1; s <= 8; ++s)
    {
      const double t = 0.1 * s;
      solver.AdvanceTo(t);
      const auto [p1, p2] = CoronaryCircuit(c, Q0, 500.0, 500.0, t);
      worst = std::max({ worst, std::abs(solver.CapacitorPressure(1, 0) - p1),
        std::abs(solver.CapacitorPressure(1, 1) - p2) });
      lo = std::min({ lo, p1, p2 }), hi = std::max({ hi, p1, p2 });
      const double q = solver.Flow(0, 10);
      EXPECT_NEAR(
        solver.Pressure(0, 10) - solver.CapacitorPressure(1, 0), c.R1 * q, 1e-6 * c.R1 * Q0);
    }
    std::cout << (implicit ? "implicit" : "explicit")
              << " coronary bed against its circuit: " << worst << " Pa, " << worst / (hi - lo)
              << " of the range\n";
    EXPECT_LT(worst / (hi - lo), 2e-3);
  }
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
  // A coronary outlet without a capacitance, or with a bad intramyocardial table.
  Network coronary = CoronaryTube(1e-6);
  coronary.Nodes[1].C2 = 0.0;
  EXPECT_THROW(NetworkSolver(coronary, Implicit(1e-3)), std::invalid_argument);
  coronary = CoronaryTube(1e-6);
  coronary.Nodes[1].Table.Values[3] = std::nan("");
  EXPECT_THROW(NetworkSolver(coronary, Implicit(1e-3)), std::invalid_argument);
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
