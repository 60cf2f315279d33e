#include "GraphNetwork.h"

#include "Vec3.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pamtk::hemo
{
namespace
{
double Value(const GraphVessel& v, const char* name, double fallback)
{
  const auto it = v.Values.find(name);
  return it == v.Values.end() ? fallback : it->second;
}
}

GraphNetwork BuildGraphNetwork(
  const std::vector<GraphVessel>& vessels, const GraphNetworkOptions& o)
{
  GraphNetwork out;
  Network& net = out.Net;
  net.Rho = o.Density;
  net.FrictionLaw = o.FrictionLaw;

  // Nodes from the vessels' end points.
  std::map<long long, int> nodeOfPoint;
  std::vector<long long> pointOfNode;
  auto node = [&](long long p)
  {
    const auto [it, added] = nodeOfPoint.emplace(p, int(pointOfNode.size()));
    if (added)
      pointOfNode.push_back(p);
    return it->second;
  };
  for (std::size_t k = 0; k < vessels.size(); ++k)
  {
    const GraphVessel& g = vessels[k];
    if (g.Points.size() < 2 || g.Positions.size() != g.Points.size())
      throw std::invalid_argument("Vessel " + std::to_string(k) + " has fewer than 2 points.");
    std::vector<double> s(1, 0.0);
    for (std::size_t i = 1; i < g.Positions.size(); ++i)
      s.push_back(s.back() + Distance(g.Positions[i - 1], g.Positions[i]));
    Vessel v;
    v.Name = "vessel " + std::to_string(k);
    v.StartNode = node(g.Points.front());
    v.EndNode = node(g.Points.back());
    v.Length = Value(g, "Length", s.back());
    const double r = Value(g, "Radius", 0.0);
    if (!(r > 0.0) || !std::isfinite(r) || !(v.Length > 0.0) || !std::isfinite(v.Length))
    {
      std::ostringstream m;
      m << "Vessel " << k << " has radius " << r << " m and length " << v.Length
        << " m: both must be positive and finite.";
      throw std::invalid_argument(m.str());
    }
    const double diameterFactor = Value(g, "StenosisDiameterFactor", 1.0);
    v.Wall.S0 = M_PI * r * r * diameterFactor * diameterFactor;
    v.FrictionFactor = Value(g, "StenosisResistanceFactor", 1.0);
    double c0 = o.DefaultWaveSpeed;
    if (g.Values.count("YoungModulus") && g.Values.count("WallThickness"))
    {
      // Moens-Korteweg: c = sqrt(E h / (rho d))
      const double E = Value(g, "YoungModulus", 0.0), h = Value(g, "WallThickness", 0.0);
      c0 = std::sqrt(E * h / (2.0 * o.Density * r));
    }
    v.Wall.C0 = Value(g, "WaveSpeed", c0);
    v.Wall.Rho = o.Density;
    v.Wall.P0 = o.ReferencePressure;
    v.Wall.Type = o.Wall;
    v.Wall.BetaPa = Value(g, "Beta", 2.0 * o.Density * v.Wall.C0 * v.Wall.C0);
    v.StartResistance = Value(g, "StartResistance", 0.0);
    v.EndResistance = Value(g, "EndResistance", 0.0);
    if (diameterFactor < 1.0)
    {
      // The stenosis's expansion loss at its distal end (Young and Tsai 1973): flow leaving
      // the lumen S_s for the normal S_0 loses Kt rho / 2 (Q / S_s - Q / S_0)^2.
      const double kt = Value(g, "StenosisExpansionCoefficient", o.DefaultExpansionCoefficient);
      const double s0 = M_PI * r * r;
      v.EndLoss = 0.5 * kt * o.Density * std::pow(1.0 / v.Wall.S0 - 1.0 / s0, 2);
    }
    v.Cells = std::max(2, int(std::ceil(v.Length / o.CellSize - 1e-9)));
    for (double& x : s) // the polyline's abscissa scaled to the vessel's length
      x *= s.back() > 0.0 ? v.Length / s.back() : 0.0;
    net.Vessels.push_back(v);
    out.Abscissa.push_back(s);
  }

  // Boundary conditions: inlets where vessels start, outlets where they end.
  std::vector<int> starts(pointOfNode.size(), 0), ends(pointOfNode.size(), 0);
  for (const Vessel& v : net.Vessels)
  {
    ++starts[std::size_t(v.StartNode)];
    ++ends[std::size_t(v.EndNode)];
  }
  auto outlet = [&](long long p, const char* name, double fallback)
  { return o.OutletValue ? o.OutletValue(p, name, fallback) : fallback; };
  net.Nodes.resize(pointOfNode.size());
  for (std::size_t n = 0; n < pointOfNode.size(); ++n)
  {
    NodeCondition& c = net.Nodes[n];
    if (starts[n] + ends[n] != 1)
    {
      c.TotalPressure = o.TotalPressureJunctions;
      continue; // a junction
    }
    const long long p = pointOfNode[n];
    if (starts[n] == 1)
    {
      c.Kind = o.Inlet == InletQuantity::Velocity ? NodeKind::InletVelocity
        : o.Inlet == InletQuantity::Pressure      ? NodeKind::InletPressure
                                                  : NodeKind::InletFlow;
      c.Table = o.InletTable;
    }
    else if (o.Outlet == OutletModel::Reflection)
    {
      c.Kind = NodeKind::OutletReflection;
      c.Reflection = outlet(p, "ReflectionCoefficient", o.OutletReflection);
    }
    else if (o.Outlet == OutletModel::Windkessel)
    {
      c.Kind = NodeKind::OutletWindkessel;
      c.R1 = outlet(p, "WindkesselR1", o.WindkesselR1);
      c.R2 = outlet(p, "WindkesselR2", o.WindkesselR2);
      c.C = outlet(p, "WindkesselC", o.WindkesselC);
    }
    else
    {
      c.Kind = NodeKind::OutletResistance;
      c.R1 = outlet(p, "OutletResistance", o.OutletResistance);
    }
    c.VenousPressure = o.VenousPressure;
  }
  return out;
}
}
