#include "OpenBFModel.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pamtk::hemo
{
double OpenBFWallThickness(double R0)
{
  return R0 * (0.2802 * std::exp(-505.3 * R0) + 0.1324 * std::exp(-11.14 * R0));
}

namespace
{
PeriodicTable ReadInletFile(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
    throw std::invalid_argument("cannot read the inlet file " + path);
  PeriodicTable table;
  double t, q;
  while (file >> t >> q)
  {
    table.Times.push_back(t);
    table.Values.push_back(q);
  }
  if (table.Times.size() < 2)
    throw std::invalid_argument(
      path + ": an inlet file needs two columns t, Q and at least 2 rows");
  table.Period = table.Times.back() - table.Times.front();
  // openBF's file holds one period from t = 0 to t = T with Q(T) = Q(0): drop the repeated end.
  table.Times.pop_back();
  table.Values.pop_back();
  return table;
}
}

OpenBFModel ReadOpenBFModel(
  const std::string& path, double cellSize, bool useModelCells, TaperModel taper)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw std::invalid_argument("cannot read the openBF model " + path + ": " + e.what());
  }
  const std::string folder = path.substr(0, path.find_last_of('/') + 1);
  auto need = [&](const YAML::Node& node, const char* key, const std::string& where)
  {
    if (!node[key])
      throw std::invalid_argument(path + ": " + where + " has no `" + key + "`");
    return node[key];
  };
  OpenBFModel model;
  Network& net = model.Net;
  net.Rho = need(need(root, "blood", "the model"), "rho", "blood").as<double>();
  const double mu = need(root["blood"], "mu", "blood").as<double>();
  net.FrictionLaw.Type = FrictionType::Profile;
  net.FrictionLaw.Nu = mu / net.Rho;

  const YAML::Node vessels = need(root, "network", "the model");
  std::map<int, int> nodeIndex; // openBF node id -> ours
  auto node = [&](int id)
  {
    auto it = nodeIndex.find(id);
    if (it != nodeIndex.end())
      return it->second;
    const int index = int(net.Nodes.size());
    nodeIndex[id] = index;
    net.Nodes.emplace_back();
    return index;
  };
  double gamma = -1.0;
  std::string inletFile = root["inlet_file"] ? root["inlet_file"].as<std::string>() : "";
  int inletNode = -1;
  for (std::size_t k = 0; k < vessels.size(); ++k)
  {
    const YAML::Node y = vessels[k];
    const std::string label =
      y["label"] ? y["label"].as<std::string>() : "vessel " + std::to_string(k);
    Vessel v;
    v.Name = label;
    v.StartNode = node(need(y, "sn", label).as<int>());
    v.EndNode = node(need(y, "tn", label).as<int>());
    v.Length = need(y, "L", label).as<double>();
    const double Rp = y["R0"] ? y["R0"].as<double>() : need(y, "Rp", label).as<double>();
    double Rd = y["R0"] ? Rp : need(y, "Rd", label).as<double>();
    if (taper == TaperModel::OpenBF)
    {
      const int given = y["M"] ? y["M"].as<int>() : 5;
      const int M = std::max({ given, 5, int(std::ceil(v.Length * 1e3)) });
      Rd = Rp + (Rd - Rp) / (M - 1) * v.Length;
    }
    const double E = need(y, "E", label).as<double>();
    const double Pext = y["Pext"] ? y["Pext"].as<double>() : 0.0;
    v.Cells =
      y["M"] && useModelCells ? y["M"].as<int>() : std::max(5, int(std::ceil(v.Length / cellSize)));
    // beta = sqrt(pi / A0) h0 E / (1 - 0.25), A0 at zero transmural pressure (p = Pext).
    auto wall = [&](double R0)
    {
      WallLaw w;
      w.Type = WallLawType::Beta;
      w.S0 = M_PI * R0 * R0;
      const double h0 = y["h0"] ? y["h0"].as<double>() : OpenBFWallThickness(R0);
      w.BetaPa = std::sqrt(M_PI / w.S0) * h0 * E / (1.0 - 0.25);
      w.P0 = Pext;
      return w;
    };
    v.Wall = wall(Rp);
    if (std::abs(Rp - Rd) > 1e-12 * Rp) // tapered: R0 linear from Rp to Rd
    {
      for (int i = 0; i <= v.Cells; ++i)
        v.NodeWalls.push_back(wall(Rp + (Rd - Rp) * double(i) / v.Cells));
    }
    const double g = y["gamma_profile"] ? y["gamma_profile"].as<double>() : 9.0;
    if (gamma >= 0.0 && g != gamma)
      throw std::invalid_argument(path + ": " + label +
        " has another gamma_profile than the other vessels (one per model is supported)");
    gamma = g;
    if (y["Rt"]) // linearised about the state at zero transmural pressure (A = A0)
    {
      NodeCondition& out = net.Nodes[v.EndNode];
      out.Kind = NodeKind::OutletReflection;
      out.Reflection = y["Rt"].as<double>();
      out.VenousPressure = Pext;
    }
    if (y["R1"] || y["R2"] || y["Cc"])
    {
      NodeCondition& out = net.Nodes[v.EndNode];
      out.Kind = NodeKind::OutletWindkessel;
      out.R1 = y["R1"] ? y["R1"].as<double>() : 0.0;
      out.R2 = need(y, "R2", label).as<double>();
      out.C = need(y, "Cc", label).as<double>();
      out.VenousPressure = y["Pout"] ? y["Pout"].as<double>() : 0.0;
    }
    if (y["inlet"])
    {
      inletNode = v.StartNode;
      if (y["inlet file"])
        inletFile = y["inlet file"].as<std::string>();
    }
    model.Labels.push_back(label);
    net.Vessels.push_back(v);
  }
  net.FrictionLaw.Gamma = gamma < 0.0 ? 9.0 : gamma;
  if (inletNode < 0)
    inletNode = net.Vessels.front().StartNode;
  if (inletFile.empty())
    throw std::invalid_argument(path + ": no inlet file");
  // openBF joins two vessels by total pressure (conjunctions.jl), three by static pressure
  // (bifurcations.jl).
  std::vector<int> degree(net.Nodes.size(), 0);
  for (const Vessel& v : net.Vessels)
  {
    ++degree[v.StartNode];
    ++degree[v.EndNode];
  }
  for (std::size_t n = 0; n < net.Nodes.size(); ++n)
    net.Nodes[n].TotalPressure = degree[n] == 2 && net.Nodes[n].Kind == NodeKind::Junction;
  NodeCondition& in = net.Nodes[inletNode];
  in.Kind = NodeKind::InletFlow;
  in.Table = ReadInletFile(inletFile[0] == '/' ? inletFile : folder + inletFile);
  model.Period = in.Table.Period;
  net.Validate();
  return model;
}
}
