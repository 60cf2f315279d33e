// The 1D network tests' pulse tube: a long inviscid tube, c_k = 5 m/s, a small smooth pulse of
// inflow (a Gaussian of 0.05 s at 0.2 s), an outlet at its characteristic impedance.
#ifndef pamtk_Testing_PulseTube_h
#define pamtk_Testing_PulseTube_h

#include "NetworkSolver.h"

#include <cmath>

namespace pamtk::hemo::testing
{
inline Network PulseTube(int cells, double length = 6.0)
{
  Network net;
  net.FrictionLaw.Nu = 0.0;
  Vessel v;
  v.StartNode = 0;
  v.EndNode = 1;
  v.Length = length;
  v.Cells = cells;
  v.Wall.S0 = 1e-4;
  v.Wall.C0 = 5.0;
  net.Vessels = { v };
  NodeCondition in;
  in.Kind = NodeKind::InletFlow;
  for (int i = 0; i <= 400; ++i)
  {
    const double t = 0.002 * i;
    in.Table.Times.push_back(t);
    in.Table.Values.push_back(1e-7 * std::exp(-std::pow((t - 0.2) / 0.05, 2)));
  }
  in.Table.Period = 100.0;
  NodeCondition out;
  out.Kind = NodeKind::OutletResistance;
  out.R1 = 1050.0 * 5.0 / 1e-4; // the characteristic impedance: little reflection
  net.Nodes = { in, out };
  return net;
}

/// The pulse's peaks at x = L/6 and L/2 over the first second (steps of at most 1 ms): the speed
/// between them and the ratio of their heights.
struct PulsePeaks
{
  double Speed, HeightRatio, FirstTime, SecondTime;
};
inline PulsePeaks MeasurePulse(NetworkSolver& solver)
{
  const int cells = solver.Model().Vessels[0].Cells, i1 = cells / 6, i2 = cells / 2;
  const double distance = solver.Model().Vessels[0].Length / 3.0;
  double best1 = 0, best2 = 0, t1 = 0, t2 = 0;
  while (solver.Time() < 1.0)
  {
    solver.Step(1e-3);
    const double p1 = solver.Pressure(0, i1), p2 = solver.Pressure(0, i2);
    if (p1 > best1)
      best1 = p1, t1 = solver.Time();
    if (p2 > best2)
      best2 = p2, t2 = solver.Time();
  }
  return { distance / (t2 - t1), best2 / best1, t1, t2 };
}
}

#endif
