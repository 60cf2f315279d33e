#include "NetworkModel.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace pamtk::hemo
{
double PeriodicTable::operator()(double t) const
{
  if (this->Values.size() == 1)
    return this->Values[0];
  const double t0 = this->Times.front();
  const double period = this->Period > 0.0 ? this->Period : this->Times.back() - t0;
  double x = std::fmod(t - t0, period);
  if (x < 0.0)
    x += period;
  x += t0;
  if (x >= this->Times.back()) // between the last sample and the first of the next period
  {
    const double span = t0 + period - this->Times.back();
    const double w = span > 0.0 ? (x - this->Times.back()) / span : 0.0;
    return this->Values.back() * (1.0 - w) + this->Values.front() * w;
  }
  const auto hi = std::upper_bound(this->Times.begin(), this->Times.end(), x);
  const std::size_t j = std::size_t(hi - this->Times.begin());
  const double w = (x - this->Times[j - 1]) / (this->Times[j] - this->Times[j - 1]);
  return this->Values[j - 1] * (1.0 - w) + this->Values[j] * w;
}

void PeriodicTable::Validate(const std::string& what) const
{
  if (this->Values.empty() || this->Times.size() != this->Values.size())
    throw std::invalid_argument(
      what + ": the table needs one time per value and at least one value");
  for (std::size_t i = 0; i < this->Times.size(); ++i)
  {
    if (!std::isfinite(this->Times[i]) || !std::isfinite(this->Values[i]))
      throw std::invalid_argument(
        what + ": the table has a non-finite entry at row " + std::to_string(i));
    if (i > 0 && !(this->Times[i] > this->Times[i - 1]))
      throw std::invalid_argument(
        what + ": the table's times must increase (row " + std::to_string(i) + ")");
  }
  if (this->Values.size() > 1 && !(this->Period > 0.0) &&
    !(this->Times.back() > this->Times.front()))
    throw std::invalid_argument(what + ": the table has no period");
  if (this->Values.size() > 1 && this->Times.front() < 0.0)
    throw std::invalid_argument(what +
      ": the table starts at t = " + std::to_string(this->Times.front()) +
      " s: times must be >= 0 (one cycle from t = 0; shift a table that starts earlier)");
  // One cycle at most: samples past t0 + Period would never be used (rounding allowed).
  const double span = this->Times.back() - this->Times.front();
  if (this->Values.size() > 1 && this->Period > 0.0 && span > this->Period * (1.0 + 1e-9))
    throw std::invalid_argument(what + ": the table spans " + std::to_string(span) +
      " s (t = " + std::to_string(this->Times.front()) + " .. " +
      std::to_string(this->Times.back()) + " s), more than the period of " +
      std::to_string(this->Period) + " s: give one cycle, or set the period to the cycle's length");
}

std::vector<WallLaw> ExpandNodeWalls(const Vessel& vessel, double rho)
{
  std::vector<WallLaw> walls = vessel.NodeWalls.empty()
    ? std::vector<WallLaw>(vessel.Cells + 1, vessel.Wall)
    : vessel.NodeWalls;
  for (WallLaw& w : walls)
    w.Rho = rho;
  return walls;
}

namespace
{
bool IsInlet(NodeKind kind)
{
  return kind == NodeKind::InletFlow || kind == NodeKind::InletPressure ||
    kind == NodeKind::InletVelocity;
}

/// A connected part of the network with no inlet would stay at rest: an error naming its
/// vessels (the first few) rather than a silent zero flow there.
void ThrowOnComponentWithoutInlet(const Network& net)
{
  // Union-find over the nodes, joined by the vessels.
  std::vector<int> parent(net.Nodes.size());
  for (std::size_t n = 0; n < parent.size(); ++n)
    parent[n] = int(n);
  const auto root = [&parent](int n)
  {
    while (parent[std::size_t(n)] != n)
      n = parent[std::size_t(n)] = parent[std::size_t(parent[std::size_t(n)])]; // path halving
    return n;
  };
  for (const Vessel& v : net.Vessels)
    parent[std::size_t(root(v.StartNode))] = root(v.EndNode);
  std::vector<bool> fed(net.Nodes.size(), false);
  for (std::size_t n = 0; n < net.Nodes.size(); ++n)
    if (IsInlet(net.Nodes[n].Kind))
      fed[std::size_t(root(int(n)))] = true;
  std::map<int, std::vector<std::size_t>> unfed; // component root -> its vessels
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
    if (!fed[std::size_t(root(net.Vessels[k].StartNode))])
      unfed[root(net.Vessels[k].StartNode)].push_back(k);
  if (unfed.empty())
    return;
  const std::vector<std::size_t>& vessels = unfed.begin()->second;
  std::string names;
  for (std::size_t i = 0; i < vessels.size() && i < 10; ++i)
  {
    const Vessel& v = net.Vessels[vessels[i]];
    names +=
      (i ? ", " : "") + std::to_string(vessels[i]) + (v.Name.empty() ? "" : " (" + v.Name + ")");
  }
  if (vessels.size() > 10)
    names += ", ...";
  throw std::invalid_argument(std::to_string(unfed.size()) +
    " connected part(s) of the network have no inlet and would stay at rest; the first has " +
    std::to_string(vessels.size()) + " vessel(s): " + names +
    ". Connect them to the inlet's tree, give them an inlet, or remove them");
}
}

void Network::Validate() const
{
  if (this->Vessels.empty())
    throw std::invalid_argument("the network has no vessels");
  if (!(this->Rho > 0.0) || !(this->FrictionLaw.Nu >= 0.0))
    throw std::invalid_argument("blood density must be > 0 and viscosity >= 0");
  if (!(this->MomentumFluxCoefficient >= 1.0 && this->MomentumFluxCoefficient <= 2.0))
    throw std::invalid_argument("the momentum-flux coefficient must be in [1, 2] (1: a flat "
                                "profile, 4/3: Poiseuille's)");
  std::vector<int> degree(this->Nodes.size(), 0);
  for (std::size_t k = 0; k < this->Vessels.size(); ++k)
  {
    const Vessel& v = this->Vessels[k];
    const std::string name =
      "vessel " + std::to_string(k) + (v.Name.empty() ? "" : " (" + v.Name + ")");
    if (v.StartNode < 0 || v.EndNode < 0 || v.StartNode >= int(this->Nodes.size()) ||
      v.EndNode >= int(this->Nodes.size()))
      throw std::invalid_argument(name + ": its start or end node is not a node of the network");
    if (!(v.Length > 0.0) || !std::isfinite(v.Length))
      throw std::invalid_argument(
        name + ": length must be positive (L = " + std::to_string(v.Length) + " m)");
    if (v.Cells < 2)
      throw std::invalid_argument(name + ": at least 2 cells are needed");
    if (!(v.Wall.S0 > 0.0) || !std::isfinite(v.Wall.S0))
      throw std::invalid_argument(name + ": reference area S0 must be positive");
    if (v.Wall.Type == WallLawType::ExpLn && !(v.Wall.C0 > 0.0))
      throw std::invalid_argument(
        name + ": wave speed c must be positive (c = " + std::to_string(v.Wall.C0) + " m/s)");
    if (v.Wall.Type != WallLawType::ExpLn && !(v.Wall.BetaPa > 0.0))
      throw std::invalid_argument(
        name + ": the wall's stiffness (beta, or E of Olufsen's law) must be positive");
    if (!v.NodeWalls.empty() && int(v.NodeWalls.size()) != v.Cells + 1)
      throw std::invalid_argument(
        name + ": a tapered vessel needs one wall law per node (Cells + 1)");
    for (const WallLaw& w : v.NodeWalls)
    {
      if (!(w.S0 > 0.0) || (w.Type != WallLawType::ExpLn && !(w.BetaPa > 0.0)) ||
        (w.Type == WallLawType::ExpLn && !(w.C0 > 0.0)))
        throw std::invalid_argument(
          name + ": a node's wall law has a non-positive area, beta or wave speed");
    }
    if (!(v.FrictionFactor >= 0.0) || !std::isfinite(v.FrictionFactor))
      throw std::invalid_argument(name + ": the friction factor must be >= 0");
    if (!(v.StartResistance >= 0.0) || !(v.EndResistance >= 0.0))
      throw std::invalid_argument(name + ": junction resistances must be >= 0");
    if (!(v.StartLoss >= 0.0) || !(v.EndLoss >= 0.0) || !std::isfinite(v.StartLoss) ||
      !std::isfinite(v.EndLoss))
      throw std::invalid_argument(name + ": end loss coefficients must be finite and >= 0");
    ++degree[v.StartNode];
    ++degree[v.EndNode];
  }
  bool inlet = false;
  for (std::size_t n = 0; n < this->Nodes.size(); ++n)
  {
    const NodeCondition& c = this->Nodes[n];
    const std::string name = "node " + std::to_string(n);
    if (degree[n] == 0)
      throw std::invalid_argument(name + " joins no vessel");
    if (degree[n] == 1 && c.Kind == NodeKind::Junction)
      throw std::invalid_argument(
        name + " is the end of one vessel only: give it an inlet or outlet condition");
    if (degree[n] > 1 && c.Kind != NodeKind::Junction)
      throw std::invalid_argument(name + " joins " + std::to_string(degree[n]) +
        " vessels: a boundary condition needs a free vessel end");
    if (IsInlet(c.Kind))
    {
      inlet = true;
      c.Table.Validate(name + " (inlet)");
    }
    if (c.Kind == NodeKind::OutletResistance && !(c.R1 >= 0.0))
      throw std::invalid_argument(name + ": outlet resistance must be >= 0");
    if (c.Kind == NodeKind::OutletWindkessel && (!(c.R1 >= 0.0) || !(c.R2 > 0.0) || !(c.C > 0.0)))
      throw std::invalid_argument(name + ": Windkessel needs R1 >= 0, R2 > 0 and C > 0");
    if (c.Kind == NodeKind::OutletCoronary)
    {
      if (!(c.R1 >= 0.0) || !(c.R2 > 0.0) || !(c.R3 > 0.0) || !(c.C > 0.0) || !(c.C2 > 0.0) ||
        !std::isfinite(c.R1 + c.R2 + c.R3 + c.C + c.C2 + c.VenousPressure))
        throw std::invalid_argument(
          name + ": a coronary outlet needs Ra >= 0, Ram, Rv, Ca and Cim > 0, all finite");
      c.Table.Validate(name + " (intramyocardial pressure)");
    }
  }
  for (std::size_t n = 0; n < this->Nodes.size(); ++n)
  {
    const double Rt = this->Nodes[n].Reflection;
    if (this->Nodes[n].Kind == NodeKind::OutletReflection && !(Rt >= -1.0 && Rt <= 1.0))
      throw std::invalid_argument(
        "node " + std::to_string(n) + ": a reflection coefficient must be in [-1, 1]");
  }
  if (!inlet)
    throw std::invalid_argument(
      "the network has no inlet: give one node an inlet flow or pressure");
  ThrowOnComponentWithoutInlet(*this);
}
}
