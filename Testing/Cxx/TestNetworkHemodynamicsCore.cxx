// Known answers of the 1D network solver: svOneDSolver's steady cases, wave speed, spatial
// convergence, conservation at junctions, bad input.
#include "NetworkSolver.h"
#include "PulseTube.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

using namespace pamtk::hemo;

namespace
{
// CGS -> SI: 1 dyn/cm^2 = 0.1 Pa; 1 mL/s = 1e-6 m^3/s; 1 dyn s/cm^5 = 1e5 Pa s/m^3.
constexpr double Pa = 0.1, mLs = 1e-6, Rcgs = 1e5;

Vessel StiffVessel(int start, int end, double lengthCm, double areaCm2, int cells)
{
  Vessel v;
  v.StartNode = start;
  v.EndNode = end;
  v.Length = lengthCm * 1e-2;
  v.Cells = cells;
  v.Wall.S0 = areaCm2 * 1e-4;
  v.Wall.C0 = 50.0; // stiff: S~ - 1 ~ 1e-4, so the drop is Poiseuille's 8 pi mu L Q / S0^2
  return v;
}

NodeCondition ConstantInflow(double Q)
{
  NodeCondition c;
  c.Kind = NodeKind::InletFlow;
  c.Table.Times = { 0.0 };
  c.Table.Values = { Q };
  return c;
}

NodeCondition Resistance(double R)
{
  NodeCondition c;
  c.Kind = NodeKind::OutletResistance;
  c.R1 = R;
  return c;
}

Network SvOneDFluid()
{
  Network net;
  net.Rho = 1060.0;                    // 1.06 g/cm^3
  net.FrictionLaw.Nu = 0.004 / 1060.0; // mu = 0.04 poise
  return net;
}
}

TEST(NetworkHemodynamics, SteadyTubeMatchesSvOneDSolver)
{
  // svOneDSolver tube_r.in: L = 10 cm, A = 1 cm^2, Q = 100 mL/s, R = 100 dyn s/cm^5.
  Network net = SvOneDFluid();
  net.Vessels = { StiffVessel(0, 1, 10.0, 1.0, 50) };
  net.Nodes = { ConstantInflow(100.0 * mLs), Resistance(100.0 * Rcgs) };
  NetworkSolver solver(net);
  solver.AdvanceTo(1.5);
  EXPECT_NEAR(solver.Pressure(0, 0), 11005.30965 * Pa, 0.005 * 11005.30965 * Pa);
  EXPECT_NEAR(solver.Pressure(0, 50), 10000.0 * Pa, 0.005 * 10000.0 * Pa);
  EXPECT_NEAR(solver.Flow(0, 25), 100.0 * mLs, 1e-4 * 100.0 * mLs);
  std::cout << "measured: tube_r Pin " << solver.Pressure(0, 0) / Pa << " dyn/cm^2 (svOneDSolver "
            << "11005.30965), Pout " << solver.Pressure(0, 50) / Pa << "\n";
}

TEST(NetworkHemodynamics, SteadyBifurcationMatchesSvOneDSolver)
{
  // svOneDSolver bifurcation_R.in: parent 8.6 cm, 2.3235 cm^2; daughters 8.5 cm, 1.131 cm^2,
  // R = 991.36 dyn s/cm^5 each; Q = 7.985 mL/s.
  Network net = SvOneDFluid();
  net.Vessels = { StiffVessel(0, 1, 8.6, 2.32352192659501, 50),
    StiffVessel(1, 2, 8.5, 1.13097335529233, 50), StiffVessel(1, 3, 8.5, 1.13097335529233, 50) };
  net.Nodes = { ConstantInflow(7.985 * mLs), NodeCondition{}, Resistance(991.36 * Rcgs),
    Resistance(991.36 * Rcgs) };
  NetworkSolver solver(net);
  double worstImbalance = 0.0;
  while (solver.Time() < 1.0)
  {
    solver.Step(1.0);
    worstImbalance = std::max(worstImbalance, solver.WorstJunctionImbalance());
  }
  EXPECT_NEAR(solver.Pressure(0, 0), 3997.46433 * Pa, 0.005 * 3997.46433 * Pa);
  EXPECT_NEAR(solver.Pressure(0, 50), 3984.67701 * Pa, 0.005 * 3984.67701 * Pa);
  EXPECT_NEAR(solver.Pressure(1, 50), 3958.0048 * Pa, 0.005 * 3958.0048 * Pa);
  EXPECT_NEAR(solver.Pressure(2, 50), 3958.0048 * Pa, 0.005 * 3958.0048 * Pa);
  EXPECT_NEAR(solver.Flow(1, 50), 3.9925 * mLs, 0.005 * 3.9925 * mLs);
  EXPECT_NEAR(solver.Flow(2, 50), 3.9925 * mLs, 0.005 * 3.9925 * mLs);
  EXPECT_LE(worstImbalance, 1e-10) << "(9.10) after every Newton solve";
  std::cout << "measured: bifurcation_R inlet " << solver.Pressure(0, 0) / Pa << ", junction "
            << solver.Pressure(0, 50) / Pa << ", outlets " << solver.Pressure(1, 50) / Pa << " / "
            << solver.Pressure(2, 50) / Pa << " dyn/cm^2, daughter flows "
            << solver.Flow(1, 50) / mLs << " / " << solver.Flow(2, 50) / mLs
            << " mL/s, worst junction imbalance " << worstImbalance << "\n";
}

TEST(NetworkHemodynamics, StenosisExpansionLossAtJunctionAndOutlet)
{
  // Normal -> narrowed -> normal, inviscid and stiff, steady Q: the pressure falls by exactly
  // K Q^2 across the narrowed vessel's end (the Young-Tsai expansion loss, K = Kt rho / 2
  // (1 / S_s - 1 / S_0)^2), and at an outlet the end loss adds to R Q.
  Network net = SvOneDFluid();
  net.FrictionLaw.Nu = 0.0;
  net.Vessels = { StiffVessel(0, 1, 4.0, 0.5, 20), StiffVessel(1, 2, 1.0, 0.08, 10),
    StiffVessel(2, 3, 4.0, 0.5, 20) };
  const double S0 = 0.5e-4, Ss = 0.08e-4, Q = 5.0 * mLs, R = 1e8;
  const double K = 0.5 * 1.52 * net.Rho * std::pow(1.0 / Ss - 1.0 / S0, 2);
  net.Vessels[1].EndLoss = K;
  net.Vessels[2].EndLoss = 0.5 * K;
  net.Nodes = { ConstantInflow(Q), NodeCondition{}, NodeCondition{}, Resistance(R) };
  NetworkSolver solver(net);
  solver.AdvanceTo(0.5);
  const double drop = solver.Pressure(1, 10) - solver.Pressure(2, 0);
  EXPECT_NEAR(drop, K * Q * Q, 1e-3 * K * Q * Q);
  // Static pressure is continuous at the entry (no loss there).
  EXPECT_NEAR(solver.Pressure(0, 20), solver.Pressure(1, 0), 1e-6 * K * Q * Q);
  EXPECT_NEAR(solver.Pressure(2, 20), (R + 0.5 * K * Q) * Q, 1e-3 * (R + 0.5 * K * Q) * Q);
  EXPECT_NEAR(solver.Flow(2, 20), Q, 1e-6 * Q);
  std::cout << "measured: stenosis expansion loss " << drop << " Pa (K Q^2 = " << K * Q * Q
            << ")\n";
}

TEST(NetworkHemodynamics, TotalPressureJunctionKeepsBernoulli)
{
  // A wide vessel into a narrow one, inviscid and stiff, steady Q: a TotalPressure junction
  // keeps p + rho u^2 / 2 across it (the static one keeps p).
  for (bool total : { false, true })
  {
    Network net = SvOneDFluid();
    net.FrictionLaw.Nu = 0.0;
    net.Vessels = { StiffVessel(0, 1, 4.0, 1.0, 20), StiffVessel(1, 2, 4.0, 0.25, 20) };
    const double Q = 20.0 * mLs;
    net.Nodes = { ConstantInflow(Q), NodeCondition{}, Resistance(1e8) };
    net.Nodes[1].TotalPressure = total;
    NetworkSolver solver(net);
    solver.AdvanceTo(0.5);
    const double u1 = solver.Flow(0, 20) / solver.State()[0].S[20];
    const double u2 = solver.Flow(1, 0) / solver.State()[1].S[0];
    const double jump = solver.Pressure(0, 20) - solver.Pressure(1, 0);
    const double bernoulli = 0.5 * net.Rho * (u2 * u2 - u1 * u1);
    EXPECT_NEAR(jump, total ? bernoulli : 0.0, 1e-6 * bernoulli) << (total ? "total" : "static");
    EXPECT_NEAR(solver.Flow(1, 0), Q, 1e-6 * Q);
    if (total)
      std::cout << "measured: total-pressure junction, static jump " << jump
                << " Pa (rho/2 (u2^2 - u1^2) = " << bernoulli << ")\n";
  }
}

using pamtk::hemo::testing::PulseTube;

TEST(NetworkHemodynamics, SmallPulseTravelsAtTheWaveSpeed)
{
  NetworkSolver solver(PulseTube(1200)); // h = 5 mm
  const pamtk::hemo::testing::PulsePeaks peaks = pamtk::hemo::testing::MeasurePulse(solver);
  EXPECT_NEAR(peaks.Speed, 5.0, 0.01 * 5.0)
    << "peak at 1 m at " << peaks.FirstTime << " s, at 3 m at " << peaks.SecondTime << " s";
  std::cout << "measured: pulse speed " << peaks.Speed << " m/s (c_k = 5)\n";
}

TEST(NetworkHemodynamics, SecondOrderInSpaceOnASmoothProblem)
{
  // Pressure along the tube at t = 0.5 s on h, h/2, h/4 at the same CFL number; order from the
  // ratio of successive differences at the coarse nodes.
  std::vector<std::vector<double>> p;
  for (int cells : { 150, 300, 600 })
  {
    NetworkSolver solver(PulseTube(cells, 3.0));
    solver.AdvanceTo(0.5);
    std::vector<double> coarse;
    for (int i = 0; i <= 150; ++i)
      coarse.push_back(solver.Pressure(0, i * cells / 150));
    p.push_back(coarse);
  }
  double e1 = 0.0, e2 = 0.0;
  for (int i = 0; i <= 150; ++i)
  {
    e1 += std::pow(p[0][i] - p[1][i], 2);
    e2 += std::pow(p[1][i] - p[2][i], 2);
  }
  const double order = std::log2(std::sqrt(e1 / e2));
  EXPECT_GE(order, 1.8) << "observed order " << order;
  std::cout << "measured: spatial order " << order << "\n";
}

TEST(NetworkHemodynamics, SteepFrontStaysMonotone)
{
  // An inflow that rises within a few time steps: the hybrid scheme must not ring.
  Network net = PulseTube(600, 3.0);
  NodeCondition& in = net.Nodes[0];
  in.Table.Times = { 0.0, 0.002, 100.0 };
  in.Table.Values = { 0.0, 2e-6, 2e-6 };
  in.Table.Period = 200.0;
  NetworkSolver solver(net);
  solver.AdvanceTo(0.3); // the front is at about 1.5 m
  double plateau = solver.Pressure(0, 100), highest = -1e300, lowest = 1e300;
  for (int i = 0; i <= 600; ++i)
  {
    highest = std::max(highest, solver.Pressure(0, i));
    lowest = std::min(lowest, solver.Pressure(0, i));
  }
  EXPECT_GT(plateau, 0.0);
  EXPECT_LE(highest, plateau * 1.01) << "overshoot behind the front";
  EXPECT_GE(lowest, -0.01 * plateau) << "undershoot ahead of the front";
}

namespace
{
/// Peak pressure at x = 4 m of the 6 m pulse tube: the incident pulse, then the one reflected
/// by the outlet.
std::pair<double, double> IncidentAndReflected(const NodeCondition& outlet)
{
  Network net = PulseTube(1200);
  net.Nodes[1] = outlet;
  NetworkSolver solver(net);
  double incident = 0.0, reflected = 0.0;
  while (solver.Time() < 2.2)
  {
    solver.Step(1e-3);
    const double p = solver.Pressure(0, 800), t = solver.Time();
    if (t > 0.7 && t < 1.3)
      incident = std::max(incident, std::abs(p));
    if (t > 1.5 && t < 2.1)
      reflected = std::max(reflected, std::abs(p));
  }
  return { incident, reflected };
}
}

TEST(NetworkHemodynamics, ReflectionCoefficientOutlet)
{
  NodeCondition out;
  out.Kind = NodeKind::OutletReflection;
  for (double Rt : { 0.0, 0.5, 1.0 })
  {
    out.Reflection = Rt;
    const auto [incident, reflected] = IncidentAndReflected(out);
    EXPECT_NEAR(reflected / incident, Rt, 0.03) << "Rt = " << Rt;
    std::cout << "measured: Rt = " << Rt << ", reflected / incident pressure "
              << reflected / incident << "\n";
  }
}

TEST(NetworkHemodynamics, VelocityInletGivesItsFlow)
{
  Network net = SvOneDFluid();
  net.Vessels = { StiffVessel(0, 1, 10.0, 1.0, 50) };
  NodeCondition in;
  in.Kind = NodeKind::InletVelocity;
  in.Table.Times = { 0.0 };
  in.Table.Values = { 0.5 }; // m/s
  net.Nodes = { in, Resistance(100.0 * Rcgs) };
  NetworkSolver solver(net);
  solver.AdvanceTo(1.0);
  EXPECT_NEAR(solver.State()[0].U[0], 0.5, 1e-9);
  EXPECT_NEAR(solver.Flow(0, 50), 0.5 * solver.State()[0].S[0], 1e-3 * 0.5e-4);
}

TEST(NetworkHemodynamics, BadInputIsRejected)
{
  Network net = SvOneDFluid();
  net.Vessels = { StiffVessel(0, 1, 10.0, 1.0, 50) };
  net.Nodes = { ConstantInflow(1e-4), Resistance(1e7) };
  auto message = [](const Network& n)
  {
    try
    {
      NetworkSolver solver(n);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Network bad = net;
  bad.Vessels[0].Length = 0.0;
  EXPECT_NE(message(bad).find("vessel 0"), std::string::npos);
  bad = net;
  bad.Vessels[0].Wall.C0 = -1.0;
  EXPECT_NE(message(bad).find("wave speed"), std::string::npos);
  bad = net;
  bad.Vessels[0].Wall.S0 = std::nan("");
  EXPECT_NE(message(bad).find("area"), std::string::npos);
  bad = net;
  bad.Nodes[0] = Resistance(1e7);
  EXPECT_NE(message(bad).find("no inlet"), std::string::npos);
  bad = net;
  bad.Nodes[0].Table.Values[0] = std::nan("");
  EXPECT_NE(message(bad).find("non-finite"), std::string::npos);
  EXPECT_EQ(message(net), "no error");

  // An inlet table spanning more than its period (-0.3 .. 0.9 s, T = 1 s would be cut at
  // t0 + T), or starting before t = 0: errors naming the figures.
  bad = net;
  bad.Nodes[0].Table.Times = { 0.0, 0.5, 1.2 };
  bad.Nodes[0].Table.Values = { 1e-4, 2e-4, 1e-4 };
  bad.Nodes[0].Table.Period = 1.0;
  EXPECT_NE(message(bad).find("spans 1.2"), std::string::npos) << message(bad);
  EXPECT_NE(message(bad).find("period of 1.0"), std::string::npos) << message(bad);
  bad.Nodes[0].Table.Times = { -0.3, 0.3, 0.9 };
  EXPECT_NE(message(bad).find("t = -0.3"), std::string::npos) << message(bad);
  bad.Nodes[0].Table.Times = { 0.0, 0.5, 1.0 }; // exactly one period: accepted
  EXPECT_EQ(message(bad), "no error");

  // Two disconnected parts, the second without an inlet: an error naming its vessels.
  bad = net;
  bad.Vessels.push_back(StiffVessel(2, 3, 5.0, 1.0, 10));
  bad.Vessels.back().Name = "left leg";
  bad.Nodes.push_back(Resistance(1e7));
  bad.Nodes.push_back(Resistance(1e7));
  EXPECT_NE(message(bad).find("no inlet and would stay at rest"), std::string::npos)
    << message(bad);
  EXPECT_NE(message(bad).find("1 (left leg)"), std::string::npos) << message(bad);
  bad.Nodes[2] = ConstantInflow(1e-5); // its own inlet: accepted
  EXPECT_EQ(message(bad), "no error");

  // A flow the vessel cannot carry: an error naming the vessel and the time, no crash.
  Network violent = net;
  violent.Vessels[0].Wall.C0 = 0.5;
  violent.Nodes[0] = ConstantInflow(-5e-3); // sucking 5 L/s out of a 1 cm^2 tube
  NetworkSolver solver(violent);
  try
  {
    solver.AdvanceTo(1.0);
    ADD_FAILURE() << "no error";
  }
  catch (const SimulationError& e)
  {
    EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos) << e.what();
  }
}
