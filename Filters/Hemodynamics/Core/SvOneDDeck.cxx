#include "SvOneDDeck.h"

#include "PeriodicSimulation.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace pamtk::hemo::svoned
{
namespace
{
// CGS -> SI
constexpr double Cm = 1e-2, Cm2 = 1e-4, DynPerCm2 = 0.1, MlPerS = 1e-6;
constexpr double Resistance = DynPerCm2 / MlPerS; // dyn s / cm^5 -> Pa s / m^3
constexpr double Compliance = MlPerS / DynPerCm2; // cm^5 / dyn -> m^3 / Pa
constexpr double GPerCm3 = 1e3, Poise = 0.1;
constexpr double YoungTsaiKt = 1.52; // svOneDSolver's turbulent loss coefficient

std::string Upper(std::string s)
{
  for (char& c : s)
    c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> Split(const std::string& line)
{
  std::vector<std::string> fields;
  std::string field;
  for (char c : line)
  {
    if (c == '#')
      break;
    if (c == ' ' || c == '\t' || c == ',' || c == '\r')
    {
      if (!field.empty())
        fields.push_back(field), field.clear();
    }
    else
      field += c;
  }
  if (!field.empty())
    fields.push_back(field);
  return fields;
}

struct Reader
{
  std::string Source;
  int Line = 0;
  [[noreturn]] void Fail(const std::string& what) const
  {
    throw DeckError(this->Source + ", line " + std::to_string(this->Line) + ": " + what);
  }
  double Number(const std::vector<std::string>& f, std::size_t i) const
  {
    const char* s = f[i].c_str();
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !std::isfinite(v))
      this->Fail(f[0] + ": field " + std::to_string(i) + " '" + f[i] + "' is not a finite number");
    return v;
  }
  long Integer(const std::vector<std::string>& f, std::size_t i) const
  {
    const double v = this->Number(f, i);
    if (v != std::floor(v))
      this->Fail(f[0] + ": field " + std::to_string(i) + " '" + f[i] + "' is not an integer");
    return long(v);
  }
  void Count(const std::vector<std::string>& f, std::size_t least, std::size_t most,
    const std::string& fields) const
  {
    if (f.size() < least || f.size() > most)
      this->Fail(f[0] + " has " + std::to_string(f.size() - 1) + " fields; it takes " + fields);
  }
};

std::string Where(const std::string& card, const std::string& name, int line)
{
  return card + " " + name + " (line " + std::to_string(line) + ")";
}
}

const DataTable* Deck::FindTable(const std::string& name) const
{
  for (const DataTable& t : this->Tables)
    if (Upper(t.Name) == Upper(name))
      return &t;
  return nullptr;
}

Deck ReadDeck(std::istream& in, const std::string& source)
{
  Deck deck;
  Reader r{ source };
  bool model = false;
  std::string line;
  while (std::getline(in, line))
  {
    ++r.Line;
    const std::vector<std::string> f = Split(line);
    if (f.empty())
      continue;
    const std::string card = Upper(f[0]);
    if (card == "MODEL")
    {
      if (model)
        r.Fail("a second MODEL card");
      r.Count(f, 2, 2, "1 (the model's name)");
      deck.ModelName = f[1];
      model = true;
    }
    else if (card == "NODE")
    {
      r.Count(f, 5, 5, "4 (name x y z)");
      deck.Nodes.push_back({ f[1], r.Number(f, 2), r.Number(f, 3), r.Number(f, 4) });
    }
    else if (card == "JOINT")
    {
      r.Count(f, 5, 5, "4 (name node inletList outletList)");
      deck.Joints.push_back({ f[1], f[2], f[3], f[4], r.Line });
    }
    else if (card == "JOINTINLET" || card == "JOINTOUTLET")
    {
      r.Count(f, 3, 1u << 20, "a name, a count and that many segment ids");
      SegmentList list{ f[1], {}, r.Line };
      const long n = r.Integer(f, 2);
      if (n < 0 || std::size_t(n) + 3 != f.size())
        r.Fail(f[0] + " " + f[1] + " announces " + f[2] + " segments and lists " +
          std::to_string(f.size() - 3));
      for (std::size_t i = 3; i < f.size(); ++i)
        list.Segments.push_back(int(r.Integer(f, i)));
      (card == "JOINTINLET" ? deck.JointInlets : deck.JointOutlets).push_back(list);
    }
    else if (card == "SEGMENT")
    {
      r.Count(f, 17, 17,
        "16 (name id length elements inNode outNode inletArea outletArea initialFlow material "
        "lossType branchAngle upstreamSegment branchSegment boundary dataTable)");
      Segment s;
      s.Name = f[1];
      s.Id = int(r.Integer(f, 2));
      s.Length = r.Number(f, 3);
      s.Elements = int(r.Integer(f, 4));
      s.InNode = int(r.Integer(f, 5));
      s.OutNode = int(r.Integer(f, 6));
      s.InletArea = r.Number(f, 7);
      s.OutletArea = r.Number(f, 8);
      s.InitialFlow = r.Number(f, 9);
      s.Material = f[10];
      s.Loss = f[11];
      s.BranchAngle = r.Number(f, 12);
      s.UpstreamSegment = int(r.Integer(f, 13));
      s.BranchSegment = int(r.Integer(f, 14));
      s.Boundary = f[15];
      s.Table = f[16];
      s.Line = r.Line;
      deck.Segments.push_back(s);
    }
    else if (card == "DATATABLE")
    {
      r.Count(f, 3, 3, "2 (name LIST)");
      DataTable t{ f[1], f[2], {}, {}, r.Line };
      if (Upper(t.Type) != "LIST")
        r.Fail("DATATABLE " + t.Name + ": type " + t.Type + " (only LIST exists)");
      std::vector<double> values;
      bool end = false;
      while (!end && std::getline(in, line))
      {
        ++r.Line;
        const std::vector<std::string> g = Split(line);
        if (g.empty())
          continue;
        if (Upper(g[0]) == "ENDDATATABLE")
          end = true;
        else
          for (std::size_t i = 0; i < g.size(); ++i)
            values.push_back(r.Number(g, i));
      }
      if (!end)
        r.Fail(
          "DATATABLE " + t.Name + " (line " + std::to_string(t.Line) + ") has no ENDDATATABLE");
      if (values.empty() || values.size() % 2)
        r.Fail("DATATABLE " + t.Name + " (line " + std::to_string(t.Line) + ") has " +
          std::to_string(values.size()) + " numbers: it takes (time, value) pairs");
      for (std::size_t i = 0; i < values.size(); i += 2)
      {
        t.Times.push_back(values[i]);
        t.Values.push_back(values[i + 1]);
      }
      deck.Tables.push_back(t);
    }
    else if (card == "MATERIAL")
    {
      r.Count(f, 8, 10, "name type density viscosity pRef exponent and its parameters");
      Material m;
      m.Name = f[1];
      m.Type = Upper(f[2]);
      m.Density = r.Number(f, 3);
      m.Viscosity = r.Number(f, 4);
      m.ReferencePressure = r.Number(f, 5);
      m.Exponent = r.Number(f, 6);
      m.Line = r.Line;
      if (m.Type == "OLUFSEN")
        r.Count(f, 10, 10, "9 for OLUFSEN (name type density viscosity pRef exponent k1 k2 k3)");
      else if (m.Type == "LINEAR")
        r.Count(f, 8, 8, "7 for LINEAR (name type density viscosity pRef exponent EHR)");
      else
        r.Fail("MATERIAL " + m.Name + ": type " + f[2] + " (OLUFSEN or LINEAR)");
      for (std::size_t i = 7; i < f.size(); ++i)
        m.Parameters.push_back(r.Number(f, i));
      deck.Materials.push_back(m);
    }
    else if (card == "SOLVEROPTIONS")
    {
      if (deck.HasOptions)
        r.Fail("a second SOLVEROPTIONS card");
      r.Count(f, 10, 10,
        "9 (dt saveIncrement steps quadraturePoints inletTable inletType tolerance formulation "
        "stabilization)");
      SolverOptions& o = deck.Options;
      o.TimeStep = r.Number(f, 1);
      o.SaveIncrement = r.Integer(f, 2);
      o.Steps = r.Integer(f, 3);
      o.QuadraturePoints = int(r.Integer(f, 4));
      o.InletTable = f[5];
      o.InletType = Upper(f[6]);
      o.Tolerance = r.Number(f, 7);
      o.Formulation = int(r.Integer(f, 8));
      o.Stabilization = int(r.Integer(f, 9));
      o.Line = r.Line;
      if (!(o.TimeStep > 0) || o.SaveIncrement < 1 || o.Steps < 1)
        r.Fail("SOLVEROPTIONS: dt must be > 0, saveIncrement and steps >= 1");
      deck.HasOptions = true;
    }
    else if (card == "OUTPUT")
    {
      r.Count(f, 2, 3, "1 or 2 (TEXT, VTK or BOTH; the VTK type)");
      deck.Output = Upper(f[1]);
      if (deck.Output != "TEXT" && deck.Output != "VTK" && deck.Output != "BOTH")
        r.Fail("OUTPUT " + f[1] + " (TEXT, VTK or BOTH)");
    }
    else
      r.Fail("unknown card '" + f[0] +
        "' (MODEL, NODE, JOINT, JOINTINLET, JOINTOUTLET, SEGMENT, DATATABLE, MATERIAL, "
        "SOLVEROPTIONS, OUTPUT)");
  }
  if (!model)
    throw DeckError(source + ": no MODEL card: is this an svOneDSolver deck?");
  if (!deck.HasOptions)
    throw DeckError(source + ": no SOLVEROPTIONS card");
  if (deck.Segments.empty())
    throw DeckError(source + ": no SEGMENT card");
  return deck;
}

Deck ReadDeckFile(const std::string& fileName)
{
  std::ifstream in(fileName);
  if (!in)
    throw DeckError("cannot open the deck " + fileName);
  return ReadDeck(in, fileName);
}

namespace
{
std::string Num(double v)
{
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}
}

void WriteDeck(const Deck& d, std::ostream& out)
{
  out << "# svOneDSolver deck written by pamtk (CGS units: cm, g, s, dyn/cm^2, mL/s)\n";
  out << "MODEL " << d.ModelName << "\n\n";
  for (const Node& n : d.Nodes)
    out << "NODE " << n.Name << ' ' << Num(n.X) << ' ' << Num(n.Y) << ' ' << Num(n.Z) << '\n';
  out << '\n';
  for (const Joint& j : d.Joints)
    out << "JOINT " << j.Name << ' ' << j.NodeName << ' ' << j.InletList << ' ' << j.OutletList
        << '\n';
  for (const auto* lists : { &d.JointInlets, &d.JointOutlets })
    for (const SegmentList& l : *lists)
    {
      out << (lists == &d.JointInlets ? "JOINTINLET " : "JOINTOUTLET ") << l.Name << ' '
          << l.Segments.size();
      for (int s : l.Segments)
        out << ' ' << s;
      out << '\n';
    }
  out << '\n';
  for (const Segment& s : d.Segments)
    out << "SEGMENT " << s.Name << ' ' << s.Id << ' ' << Num(s.Length) << ' ' << s.Elements << ' '
        << s.InNode << ' ' << s.OutNode << ' ' << Num(s.InletArea) << ' ' << Num(s.OutletArea)
        << ' ' << Num(s.InitialFlow) << ' ' << s.Material << ' ' << s.Loss << ' '
        << Num(s.BranchAngle) << ' ' << s.UpstreamSegment << ' ' << s.BranchSegment << ' '
        << s.Boundary << ' ' << s.Table << '\n';
  for (const DataTable& t : d.Tables)
  {
    out << "\nDATATABLE " << t.Name << ' ' << t.Type << '\n';
    for (std::size_t i = 0; i < t.Times.size(); ++i)
      out << Num(t.Times[i]) << ' ' << Num(t.Values[i]) << '\n';
    out << "ENDDATATABLE\n";
  }
  const SolverOptions& o = d.Options;
  out << "\nSOLVEROPTIONS " << Num(o.TimeStep) << ' ' << o.SaveIncrement << ' ' << o.Steps << ' '
      << o.QuadraturePoints << ' ' << o.InletTable << ' ' << o.InletType << ' ' << Num(o.Tolerance)
      << ' ' << o.Formulation << ' ' << o.Stabilization << "\n\n";
  for (const Material& m : d.Materials)
  {
    out << "MATERIAL " << m.Name << ' ' << m.Type << ' ' << Num(m.Density) << ' '
        << Num(m.Viscosity) << ' ' << Num(m.ReferencePressure) << ' ' << Num(m.Exponent);
    for (double p : m.Parameters)
      out << ' ' << Num(p);
    out << '\n';
  }
  out << "\nOUTPUT " << d.Output << '\n';
}

void WriteDeckFile(const Deck& deck, const std::string& fileName)
{
  std::ofstream out(fileName);
  if (!out)
    throw DeckError("cannot write the deck " + fileName);
  WriteDeck(deck, out);
  if (!out)
    throw DeckError("writing the deck " + fileName + " failed");
}

namespace
{
/// A table's single value: every row must hold the same one (a time-varying value is a
/// feature of svOneDSolver's that pamtk's outlets lack).
bool Constant(const DataTable& t)
{
  return std::all_of(
    t.Values.begin(), t.Values.end(), [&](double v) { return v == t.Values.front(); });
}

/// (4/3) E h / r0 [dyn/cm^2] of a material at reference radius r0 [cm].
double Stiffness(const Material& m, double r0)
{
  if (m.Type == "OLUFSEN")
    return 4.0 / 3.0 * (m.Parameters[0] * std::exp(m.Parameters[1] * r0) + m.Parameters[2]);
  return 4.0 / 3.0 * m.Parameters[0]; // LINEAR, as svOneDSolver multiplies its EHR by 4/3
}
}

DeckModel ToNetwork(const Deck& d)
{
  DeckModel model;
  if (d.Materials.empty())
    throw DeckError("the deck has no MATERIAL card");
  const Material& blood = d.Materials.front();
  for (const Material& m : d.Materials)
  {
    if (m.Density != blood.Density || m.Viscosity != blood.Viscosity ||
      m.Exponent != blood.Exponent || m.ReferencePressure != blood.ReferencePressure)
      throw DeckError(Where("MATERIAL", m.Name, m.Line) +
        ": its density, viscosity, profile exponent or reference pressure differs from " +
        blood.Name + "'s; pamtk's network has one blood and starts from one pressure");
    if (!(m.Density > 0) || !(m.Viscosity >= 0) || !(m.Exponent >= 0))
      throw DeckError(Where("MATERIAL", m.Name, m.Line) +
        ": density must be > 0, viscosity and the profile exponent >= 0");
  }
  Network& net = model.Net;
  net.Rho = blood.Density * GPerCm3;
  net.FrictionLaw.Type = FrictionType::Profile;
  net.FrictionLaw.Gamma = blood.Exponent;
  net.FrictionLaw.Nu = blood.Viscosity * Poise / net.Rho;
  model.InitialPressure = blood.ReferencePressure * DynPerCm2;
  // The profile's momentum flux (1 + 1 / (n + 1)) Q^2 / S and friction -2 (n + 2) pi nu Q / S.
  net.MomentumFluxCoefficient = 1.0 + 1.0 / (1.0 + blood.Exponent);

  const SolverOptions& o = d.Options;
  model.TimeStep = o.TimeStep;
  model.EndTime = o.TimeStep * double(o.Steps);
  model.SaveInterval = o.TimeStep * double(o.SaveIncrement);

  // The topology is the JOINT cards' (as svOneDSolver's): a junction node per JOINT, joining
  // the ends of its JOINTINLET segments and the starts of its JOINTOUTLET segments; a free node
  // at every other segment end. The NODE cards place the segments' ends in space only.
  const int segments = int(d.Segments.size());
  std::map<int, int> indexOfId;
  for (int k = 0; k < segments; ++k)
  {
    const Segment& s = d.Segments[k];
    if (!indexOfId.emplace(s.Id, k).second)
      throw DeckError(Where("SEGMENT", s.Name, s.Line) + ": its id " + std::to_string(s.Id) +
        " is another segment's too");
    for (int n : { s.InNode, s.OutNode })
      if (n < 0 || n >= int(d.Nodes.size()))
        throw DeckError(Where("SEGMENT", s.Name, s.Line) + ": node " + std::to_string(n) +
          " is not one of the deck's " + std::to_string(d.Nodes.size()) +
          " NODE cards (numbered from 0)");
  }
  std::vector<int> startNode(segments, -1), endNode(segments, -1);
  const auto findList = [](const std::vector<SegmentList>& lists, const std::string& name)
  {
    const SegmentList* found = nullptr;
    for (const SegmentList& l : lists)
      if (Upper(l.Name) == Upper(name))
        found = &l;
    return found;
  };
  for (std::size_t j = 0; j < d.Joints.size(); ++j)
  {
    const Joint& joint = d.Joints[j];
    const std::string where = Where("JOINT", joint.Name, joint.Line);
    const SegmentList* in = findList(d.JointInlets, joint.InletList);
    const SegmentList* out = findList(d.JointOutlets, joint.OutletList);
    if (!in || !out)
      throw DeckError(
        where + ": no JOINTINLET " + joint.InletList + " or no JOINTOUTLET " + joint.OutletList);
    for (const auto& [list, ends] : { std::pair{ in, &endNode }, std::pair{ out, &startNode } })
      for (int id : list->Segments)
      {
        const auto k = indexOfId.find(id);
        if (k == indexOfId.end())
          throw DeckError(where + ": no SEGMENT has id " + std::to_string(id));
        int& node = (*ends)[k->second];
        if (node >= 0)
          throw DeckError(where + ": segment " + d.Segments[k->second].Name + "'s " +
            (ends == &endNode ? "outlet" : "inlet") + " is in JOINT " + d.Joints[node].Name +
            " already");
        node = int(j);
      }
  }
  int nodes = int(d.Joints.size());
  for (int k = 0; k < segments; ++k)
  {
    if (startNode[k] < 0)
      startNode[k] = nodes++;
    if (endNode[k] < 0)
      endNode[k] = nodes++;
  }
  std::vector<int> starts(nodes, 0), ends(nodes, 0);
  for (int k = 0; k < segments; ++k)
  {
    ++starts[startNode[k]];
    ++ends[endNode[k]];
  }
  net.Nodes.assign(nodes, NodeCondition{});

  // The inlet: the one segment start in no JOINT.
  int inlet = -1;
  for (int k = 0; k < segments; ++k)
    if (starts[startNode[k]] == 1 && ends[startNode[k]] == 0)
    {
      if (inlet >= 0)
        throw DeckError("segments " + d.Segments[inlet].Name + " and " + d.Segments[k].Name +
          " both start in no JOINT: svOneDSolver's decks have one inlet");
      inlet = k;
    }
  if (inlet < 0)
    throw DeckError("every segment starts in a JOINT: the deck has no inlet");
  model.InletSegment = inlet;
  inlet = startNode[inlet];
  const DataTable* inletTable = d.FindTable(o.InletTable);
  if (!inletTable)
    throw DeckError("SOLVEROPTIONS (line " + std::to_string(o.Line) + "): no DATATABLE " +
      o.InletTable + " for the inlet");
  NodeCondition& in = net.Nodes[inlet];
  if (o.InletType == "FLOW")
    in.Kind = NodeKind::InletFlow;
  else if (o.InletType == "PRESSURE_WAVE")
    in.Kind = NodeKind::InletPressure;
  else
    throw DeckError("SOLVEROPTIONS (line " + std::to_string(o.Line) + "): the inlet type " +
      o.InletType + " is not in pamtk's model (FLOW or PRESSURE_WAVE)");
  const double scale = in.Kind == NodeKind::InletFlow ? MlPerS : DynPerCm2;
  in.Table.Times = inletTable->Times;
  for (double v : inletTable->Values)
    in.Table.Values.push_back(v * scale);
  const double span = inletTable->Times.back() - inletTable->Times.front();
  model.Steady = Constant(*inletTable);
  model.Period = model.Steady ? 0.0 : span;
  if (inletTable->Times.size() > 1 && span > 0 && inletTable->Times.front() != 0.0 && !model.Steady)
    throw DeckError("DATATABLE " + inletTable->Name + ": the inlet table starts at t = " +
      Num(inletTable->Times.front()) + " s; pamtk repeats a table from t = 0");
  if (model.Steady)
  {
    in.Table.Times = { 0.0 };
    in.Table.Values = { in.Table.Values.front() };
  }

  for (int k = 0; k < segments; ++k)
  {
    const Segment& s = d.Segments[k];
    const std::string where = Where("SEGMENT", s.Name, s.Line);
    const Material* mat = nullptr;
    for (const Material& m : d.Materials)
      if (Upper(m.Name) == Upper(s.Material))
        mat = &m;
    if (!mat)
      throw DeckError(where + ": no MATERIAL " + s.Material);
    if (!(s.Length > 0) || s.Elements < 2 || !(s.InletArea > 0) || !(s.OutletArea > 0))
      throw DeckError(where + ": length and areas must be > 0, elements >= 2");
    model.InitialFlow.push_back(s.InitialFlow * MlPerS);
    Vessel v;
    v.Name = s.Name;
    v.StartNode = startNode[k];
    v.EndNode = endNode[k];
    v.Length = s.Length * Cm;
    v.Cells = s.Elements;
    // The radius varies linearly along the segment (svOneDSolver's Getr1), the wall with it.
    const double r0 = std::sqrt(s.InletArea / M_PI), r1 = std::sqrt(s.OutletArea / M_PI);
    for (int i = 0; i <= s.Elements; ++i)
    {
      const double r = r0 + (r1 - r0) * double(i) / s.Elements; // [cm]
      WallLaw w;
      w.Type = WallLawType::Olufsen;
      w.S0 = M_PI * r * r * Cm2;
      w.P0 = model.InitialPressure;
      w.BetaPa = Stiffness(*mat, r) * DynPerCm2;
      w.Rho = net.Rho;
      if (!(w.BetaPa > 0) || !std::isfinite(w.BetaPa))
        throw DeckError(where + ": MATERIAL " + mat->Name + " gives a stiffness of " +
          Num(w.BetaPa) + " Pa at r0 = " + Num(r) + " cm: it must be > 0");
      v.NodeWalls.push_back(w);
    }
    v.Wall = v.NodeWalls.front();
    const std::string loss = Upper(s.Loss);
    if (loss == "STENOSIS")
    {
      // Young and Tsai (1973) as svOneDSolver applies it: the segment's friction replaced by
      // dp = Kv mu u0 / D0 + Kt rho / 2 (S0 / S1 - 1)^2 u0^2, u0 = Q / S0, S0 the upstream
      // segment's outlet area, S1 this one's inlet area, Kv = 32 La / D0 (S0 / S1)^2, La =
      // 0.83 L + 1.64 D1: a resistance Kv mu / (D0 S0) and a loss Kt rho / 2 (1/S1 - 1/S0)^2
      // at the segment's start (its junction with the upstream segment).
      const Segment* up = nullptr;
      const auto upIndex = indexOfId.find(s.UpstreamSegment);
      if (upIndex != indexOfId.end())
        up = &d.Segments[upIndex->second];
      if (!up || endNode[upIndex->second] != startNode[k])
        throw DeckError(where + ": STENOSIS needs its upstream segment (field 13, id " +
          std::to_string(s.UpstreamSegment) + ") to end where it starts");
      const double S0 = up->OutletArea * Cm2, S1 = s.InletArea * Cm2;
      const double D0 = std::sqrt(4.0 * S0 / M_PI), D1 = std::sqrt(4.0 * S1 / M_PI);
      const double L = s.Length * Cm, La = 0.83 * L + 1.64 * D1;
      if (La < L)
        throw DeckError(where +
          ": a STENOSIS longer than 9.65 diameters, where svOneDSolver "
          "falls back to Poiseuille's friction at low flow: not in "
          "pamtk's model");
      const double Kv = 32.0 * La / D0 * (S0 / S1) * (S0 / S1);
      v.FrictionFactor = 0.0;
      v.StartResistance = Kv * blood.Viscosity * Poise / (D0 * S0);
      v.StartLoss = YoungTsaiKt * net.Rho / 2.0 * std::pow(1.0 / S1 - 1.0 / S0, 2);
      model.Notes.push_back("STENOSIS " + s.Name +
        ": Young and Tsai's loss with the reference areas and for both flow directions "
        "(svOneDSolver: the current areas, forward flow only)");
    }
    else if (loss != "NONE")
      throw DeckError(
        where + ": the minor loss " + s.Loss + " is not in pamtk's model (NONE or STENOSIS)");

    // The outlet's boundary condition.
    const std::string bound = Upper(s.Boundary);
    if (bound == "NOBOUND")
    {
      if (starts[v.EndNode] + ends[v.EndNode] == 1)
        throw DeckError(where +
          ": its outlet is in no JOINT and its boundary is NOBOUND: give "
          "the outlet a boundary condition or join it");
    }
    else
    {
      if (starts[v.EndNode] + ends[v.EndNode] != 1)
        throw DeckError(
          where + ": the boundary condition " + s.Boundary + " on an outlet that is in a JOINT");
      const DataTable* t = d.FindTable(s.Table);
      if (!t)
        throw DeckError(where + ": no DATATABLE " + s.Table);
      NodeCondition& c = net.Nodes[v.EndNode];
      const std::string table = "DATATABLE " + t->Name + " (line " + std::to_string(t->Line) + ")";
      // svOneDSolver reads RESISTANCE and RCR tables as lists of values, not of times: R [,
      // Pd] and Rp, C, Rd [, Pd].
      const std::vector<double>& x = t->Values;
      if (bound == "RESISTANCE")
      {
        if (x.size() > 2)
          throw DeckError(where + ": RESISTANCE takes R and Pd (2 rows); " + table + " has " +
            std::to_string(x.size()));
        c.Kind = NodeKind::OutletResistance;
        c.R1 = x[0] * Resistance;
        c.VenousPressure = x.size() > 1 ? x[1] * DynPerCm2 : 0.0;
      }
      else if (bound == "RCR")
      {
        if (x.size() < 3 || x.size() > 4)
          throw DeckError(where + ": RCR takes Rp, C, Rd and Pd (3 or 4 rows); " + table + " has " +
            std::to_string(x.size()));
        c.VenousPressure = x.size() > 3 ? x[3] * DynPerCm2 : 0.0;
        if (x[1] == 0.0) // no capacitor: the resistances in series
        {
          c.Kind = NodeKind::OutletResistance;
          c.R1 = (x[0] + x[2]) * Resistance;
        }
        else
        {
          c.Kind = NodeKind::OutletWindkessel;
          c.R1 = x[0] * Resistance;
          c.C = x[1] * Compliance;
          c.R2 = x[2] * Resistance;
        }
      }
      else if (bound == "PRESSURE")
      {
        if (!Constant(*t))
          throw DeckError(
            where + ": a time-varying outlet PRESSURE (" + table + ") is not in pamtk's model");
        c.Kind = NodeKind::OutletResistance;
        c.R1 = 0.0;
        c.VenousPressure = x[0] * DynPerCm2;
      }
      else if (bound == "CORONARY")
      {
        // Ra, Ram, Ca, Cim, Rv, Pv at time -1, then the intramyocardial pressure Pim(t), which
        // repeats with its last time. svOneDSolver's coronary model ends its veins at 0: it
        // reads Pv but does not use it, and pamtk does the same (a note says so).
        std::size_t params = 0;
        while (params < t->Times.size() && t->Times[params] < 0.0)
          ++params;
        if (params != 6 || t->Times.size() < 7)
          throw DeckError(where +
            ": CORONARY takes Ra, Ram, Ca, Cim, Rv and Pv at time -1, then "
            "the intramyocardial pressure over time; " +
            table + " has " + std::to_string(params) + " values at negative times and " +
            std::to_string(t->Times.size() - params) + " over time");
        c.Kind = NodeKind::OutletCoronary;
        c.R1 = x[0] * Resistance;
        c.R2 = x[1] * Resistance;
        c.C = x[2] * Compliance;
        c.C2 = x[3] * Compliance;
        c.R3 = x[4] * Resistance;
        c.VenousPressure = 0.0;
        c.Table.Times.assign(t->Times.begin() + 6, t->Times.end());
        for (std::size_t i = 6; i < x.size(); ++i)
          c.Table.Values.push_back(x[i] * DynPerCm2);
        if (x[5] != 0.0)
          model.Notes.push_back("CORONARY " + s.Name + ": Pv = " + Num(x[5]) +
            " dyn/cm^2 is not used, as in svOneDSolver (its coronary veins end at 0)");
      }
      else
        throw DeckError(where + ": the boundary condition " + s.Boundary +
          " is not in pamtk's model (NOBOUND, RESISTANCE, RCR, CORONARY, PRESSURE)");
    }
    net.Vessels.push_back(v);

    // The segment's points between its nodes' coordinates.
    const Node &a = d.Nodes[s.InNode], &b = d.Nodes[s.OutNode];
    std::vector<std::array<double, 3>> points;
    for (int i = 0; i <= s.Elements; ++i)
    {
      const double w = double(i) / s.Elements;
      points.push_back({ (a.X + w * (b.X - a.X)) * Cm, (a.Y + w * (b.Y - a.Y)) * Cm,
        (a.Z + w * (b.Z - a.Z)) * Cm });
    }
    model.Points.push_back(points);
  }
  try
  {
    net.Validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw DeckError(std::string("the deck's network: ") + e.what());
  }
  return model;
}

namespace
{
void EndValues(const NetworkSolver& solver, std::vector<std::array<double, 4>>& ends)
{
  const Network& net = solver.Model();
  ends.resize(net.Vessels.size());
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    const int last = net.Vessels[k].Cells;
    ends[k] = { solver.Pressure(int(k), 0), solver.Flow(int(k), 0), solver.Pressure(int(k), last),
      solver.Flow(int(k), last) };
  }
}

}

std::vector<VesselState> InitialState(const NetworkSolver& solver, const DeckModel& model)
{
  std::vector<VesselState> state = solver.State();
  for (std::size_t k = 0; k < state.size(); ++k)
    for (std::size_t i = 0; i < state[k].S.size(); ++i)
    {
      state[k].S[i] = solver.Wall(int(k), int(i)).Area(model.InitialPressure);
      state[k].U[i] = k < model.InitialFlow.size() ? model.InitialFlow[k] / state[k].S[i] : 0.0;
    }
  return state;
}

DeckResult RunDeck(
  NetworkSolver& solver, const DeckModel& model, const std::function<void(double)>& progress)
{
  DeckResult result;
  if (solver.Time() == 0.0)
    solver.SetState(InitialState(solver, model));
  const double end = model.EndTime, save = model.SaveInterval;
  const long samples = std::max(1L, long(std::llround(end / save)));
  const bool pulsatile = !model.Steady && model.Period > 0;
  // The samples a cycle holds; to run until periodic they must tile the period.
  const double perPeriod = pulsatile ? model.Period / save : 1.0;
  const long cycleSamples = std::max(1L, long(std::llround(perPeriod)));
  if (model.UntilPeriodic && pulsatile &&
    std::abs(perPeriod - double(cycleSamples)) > 1e-6 * perPeriod)
    throw SimulationError("to run until periodic the deck's save interval (" + Num(save) +
      " s) must divide its period (" + Num(model.Period) + " s)");
  // The last cycle at the deck's end: the samples after end - period.
  long lastCount = 1;
  if (pulsatile && !model.UntilPeriodic)
  {
    lastCount = 0;
    for (long s = 1; s <= samples; ++s)
      lastCount += end * double(s) / double(samples) > end - model.Period + 1e-12 * end;
  }
  else if (pulsatile)
    lastCount = cycleSamples;
  long long nodes = 0;
  for (const Vessel& v : solver.Model().Vessels)
    nodes += v.Cells + 1;
  std::vector<std::array<double, 4>> ends;
  EndValues(solver, ends);
  result.Times.push_back(solver.Time());
  result.Ends.push_back(ends);
  std::vector<double> inVolume{ 0.0 }, outVolume{ 0.0 }; // per sample interval
  std::deque<std::vector<VesselState>> last;
  double in0, out0;
  BoundaryFlows(solver, in0, out0);
  // A steady deck runs on past its end time, a save interval at a time, until its end values
  // change by less than SteadyTolerance between two samples twice in a row (svOneDSolver's
  // implicit steps damp the start-up waves its decks' rigid walls reflect; pamtk's explicit
  // ones resolve them), at most MaximumSteadyTime. Run until periodic, a pulsatile deck goes on
  // in whole cycles until the end values of two cycles differ by less than PeriodicTolerance x
  // their range, at most MaximumCycles.
  const auto scales = [&](const std::vector<std::array<double, 4>>& b, double& p, double& q)
  {
    p = q = 0.0;
    for (const auto& v : b)
    {
      p = std::max(
        { p, std::abs(v[0] - model.InitialPressure), std::abs(v[2] - model.InitialPressure) });
      q = std::max({ q, std::abs(v[1]), std::abs(v[3]) });
    }
  };
  const auto changed =
    [&](const std::vector<std::array<double, 4>>& a, const std::vector<std::array<double, 4>>& b)
  {
    double pScale, qScale;
    scales(b, pScale, qScale);
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(a[k][c] - b[k][c]) / (c % 2 ? qScale : pScale));
    return worst;
  };
  // The largest change between the last two cycles at matching samples, relative to the range
  // of each quantity over the last cycle (1% of its size where the range is smaller).
  const auto cycleChange = [&]()
  {
    const std::size_t n = result.Ends.size(), m = std::size_t(cycleSamples);
    double worst = 0.0;
    for (std::size_t k = 0; k < result.Ends.back().size(); ++k)
      for (int c = 0; c < 4; ++c)
      {
        double lo = 1e300, hi = -1e300, change = 0.0;
        for (std::size_t i = n - m; i < n; ++i)
        {
          const double x = result.Ends[i][k][c];
          lo = std::min(lo, x), hi = std::max(hi, x);
          change = std::max(change, std::abs(x - result.Ends[i - m][k][c]));
        }
        const double size = std::max(std::abs(lo), std::abs(hi));
        worst = std::max(worst, change / std::max(hi - lo, 1e-2 * size + 1e-300));
      }
    return worst;
  };
  int steadyChecks = 0;
  for (long s = 1;; ++s)
  {
    if (s > samples)
    {
      if (model.Steady)
      {
        if (steadyChecks >= 2)
          break;
      }
      else if (!model.UntilPeriodic || !pulsatile)
        break;
      else if ((s - 1) % cycleSamples == 0 && s - 1 >= 2 * cycleSamples)
      {
        result.PeriodicChange = cycleChange();
        if (result.PeriodicChange < model.PeriodicTolerance)
          break;
        if (double(s - 1) / double(cycleSamples) >= model.MaximumCycles)
          throw SimulationError("the deck's flow is not periodic after " +
            std::to_string((s - 1) / cycleSamples) + " cycles (the last two differ by " +
            Num(result.PeriodicChange) + " of their range): raise the cycles or check the outlets");
      }
    }
    const double target =
      s <= samples ? end * double(s) / double(samples) : end + save * double(s - samples);
    if (s > samples && model.Steady && target > model.MaximumSteadyTime)
      throw SimulationError("the steady deck's flow is not steady at t = " + Num(solver.Time()) +
        " s (the end values still change by " +
        Num(changed(result.Ends[result.Ends.size() - 2], result.Ends.back())) +
        " between samples): check the outlets");
    double inStep = 0.0, outStep = 0.0;
    while (solver.Time() < target - 1e-12 * std::max(1.0, target))
    {
      const double dt = solver.Step(target - solver.Time());
      ++result.Steps;
      double in1, out1;
      BoundaryFlows(solver, in1, out1);
      inStep += 0.5 * dt * (in0 + in1);
      outStep += 0.5 * dt * (out0 + out1);
      in0 = in1, out0 = out1;
    }
    EndValues(solver, ends);
    if (model.Steady)
      steadyChecks =
        changed(result.Ends.back(), ends) < model.SteadyTolerance ? steadyChecks + 1 : 0;
    result.Times.push_back(solver.Time());
    result.Ends.push_back(ends);
    inVolume.push_back(inStep);
    outVolume.push_back(outStep);
    last.push_back(solver.State());
    while (long(last.size()) > lastCount)
      last.pop_front();
    if (progress && s <= samples)
      progress(double(s) / double(samples));
  }
  const std::size_t first = result.Times.size() - last.size();
  result.LastCycle.assign(last.begin(), last.end());
  result.LastCycleTimes.assign(result.Times.begin() + long(first), result.Times.end());
  if (model.Steady || !pulsatile) // the final state's flows, over no time
  {
    result.InflowVolume = in0;
    result.OutflowVolume = out0;
  }
  else
    for (std::size_t i = first; i < result.Times.size(); ++i)
    {
      result.InflowVolume += inVolume[i];
      result.OutflowVolume += outVolume[i];
    }
  result.NodeUpdates = result.Steps * nodes;
  // Mean, min, max over the last cycle's saved samples.
  const std::size_t vessels = solver.Model().Vessels.size();
  result.Statistics.assign(vessels, {});
  for (std::size_t k = 0; k < vessels; ++k)
    for (int e = 0; e < 2; ++e)
    {
      EndStatistics& st = result.Statistics[k][e];
      st.PressureMin = st.FlowMin = 1e300;
      st.PressureMax = st.FlowMax = -1e300;
      const std::size_t n = result.Times.size() - first;
      for (std::size_t i = first; i < result.Times.size(); ++i)
      {
        const double p = result.Ends[i][k][2 * e], q = result.Ends[i][k][2 * e + 1];
        st.PressureMean += p / double(n);
        st.FlowMean += q / double(n);
        st.PressureMin = std::min(st.PressureMin, p);
        st.PressureMax = std::max(st.PressureMax, p);
        st.FlowMin = std::min(st.FlowMin, q);
        st.FlowMax = std::max(st.FlowMax, q);
      }
    }
  return result;
}

CycleResult LastCycle(const DeckResult& r, const DeckModel& model)
{
  CycleResult c;
  c.Times = r.LastCycleTimes;
  c.Snapshots = r.LastCycle;
  c.Converged = true;
  c.Cycles =
    model.Steady || !(model.Period > 0) ? 1 : int(std::floor(r.Times.back() / model.Period + 1e-9));
  c.Norm = r.PeriodicChange;
  c.InflowVolume = r.InflowVolume;
  c.OutflowVolume = r.OutflowVolume;
  c.Steps = r.Steps;
  const std::size_t vessels = model.Net.Vessels.size();
  c.MidPoint.assign(vessels, {});
  const double n = double(c.Snapshots.size());
  for (std::size_t k = 0; k < vessels; ++k)
  {
    const int mid = model.Net.Vessels[k].Cells / 2;
    const std::vector<WallLaw> walls = ExpandNodeWalls(model.Net.Vessels[k], model.Net.Rho);
    CycleResult::MidPointStatistics& m = c.MidPoint[k];
    for (const std::vector<VesselState>& state : c.Snapshots)
    {
      const double S = state[k].S[mid], u = state[k].U[mid], p = walls[mid].Pressure(S);
      m.PeakVelocity = std::max(m.PeakVelocity, u);
      m.PeakFlow = std::max(m.PeakFlow, S * u);
      m.PeakPressure = std::max(m.PeakPressure, p);
      m.MeanVelocity += u / n;
      m.MeanFlow += S * u / n;
      m.MeanPressure += p / n;
    }
  }
  return c;
}

Deck FromNetwork(const Network& net, const DeckWriteOptions& o, std::vector<std::string>* notes)
{
  net.Validate();
  Deck d;
  d.ModelName = o.ModelName;
  const auto note = [&](const std::string& s)
  {
    if (notes)
      notes->push_back(s);
  };
  const int nodes = int(net.Nodes.size());
  if (!o.NodePositions.empty() && int(o.NodePositions.size()) != nodes)
    throw DeckError("FromNetwork: " + std::to_string(o.NodePositions.size()) +
      " node positions for " + std::to_string(nodes) + " nodes");
  for (int n = 0; n < nodes; ++n)
  {
    std::array<double, 3> x =
      o.NodePositions.empty() ? std::array<double, 3>{ 0, 0, double(n) } : o.NodePositions[n];
    d.Nodes.push_back({ std::to_string(n), x[0] / Cm, x[1] / Cm, x[2] / Cm });
  }
  int inlets = 0;
  for (int n = 0; n < nodes; ++n)
  {
    const NodeCondition& c = net.Nodes[n];
    if (c.Kind == NodeKind::InletVelocity)
      throw DeckError("node " + std::to_string(n) +
        ": an inlet velocity has no svOneDSolver card (give a flow or a pressure)");
    if (c.Kind == NodeKind::OutletReflection)
      throw DeckError(
        "node " + std::to_string(n) + ": a reflection-coefficient outlet has no svOneDSolver card");
    if (c.Kind == NodeKind::InletFlow || c.Kind == NodeKind::InletPressure)
    {
      if (++inlets > 1)
        throw DeckError("the network has more than one inlet; an svOneDSolver deck has one");
      const bool flow = c.Kind == NodeKind::InletFlow;
      DataTable t{ "INLET", "LIST", {}, {}, 0 };
      const double scale = flow ? MlPerS : DynPerCm2;
      for (std::size_t i = 0; i < c.Table.Values.size(); ++i)
      {
        t.Times.push_back(c.Table.Times[i]);
        t.Values.push_back(c.Table.Values[i] / scale);
      }
      // One cycle from 0 to the period (svOneDSolver's period is the table's last time).
      const double period = c.Table.Period > 0 ? c.Table.Period : c.Table.Times.back();
      if (t.Times.size() == 1)
      {
        t.Times = { 0.0, std::max(o.EndTime, 1.0) };
        t.Values = { t.Values[0], t.Values[0] };
      }
      else if (t.Times.back() < period * (1 - 1e-12) || t.Times.front() > 0)
      {
        if (t.Times.front() > 0)
          throw DeckError("the inlet table starts at t > 0: an svOneDSolver table starts at 0");
        t.Times.push_back(period);
        t.Values.push_back(t.Values.front());
      }
      d.Tables.push_back(t);
      d.Options.InletTable = "INLET";
      d.Options.InletType = flow ? "FLOW" : "PRESSURE_WAVE";
    }
  }
  // One material: the network's blood, each vessel's wall from its stiffness (k3 = 3/4 E).
  Material m;
  m.Name = "BLOOD";
  m.Type = "OLUFSEN";
  m.Density = net.Rho / GPerCm3;
  m.Viscosity = net.FrictionLaw.Nu * net.Rho / Poise;
  m.ReferencePressure = o.ReferencePressure / DynPerCm2;
  if (net.FrictionLaw.Type != FrictionType::Profile)
    note("friction: the network's paper law (9.8) is written as svOneDSolver's Poiseuille "
         "profile (n = 2), equal at the reference area");
  m.Exponent = net.FrictionLaw.Type == FrictionType::Profile ? net.FrictionLaw.Gamma : 2.0;
  if (std::abs(net.MomentumFluxCoefficient - (1.0 + 1.0 / (1.0 + m.Exponent))) > 1e-12)
    note("momentum flux: the network's coefficient " + Num(net.MomentumFluxCoefficient) +
      " is svOneDSolver's 1 + 1/(n + 1) = " + Num(1.0 + 1.0 / (1.0 + m.Exponent)) +
      " for its profile exponent n = " + Num(m.Exponent));
  m.Parameters = { 0.0, 0.0, 0.0 };
  // Each vessel its own material (k3 per vessel: the Olufsen stiffness of a straight wall).
  std::map<std::string, int> junctionOf;
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    const Vessel& v = net.Vessels[k];
    const std::vector<WallLaw> walls = ExpandNodeWalls(v, net.Rho);
    const WallLaw &w0 = walls.front(), &w1 = walls.back();
    double E = 0.0;
    for (const WallLaw& w : walls)
    {
      // E of an Olufsen wall with the same wave speed at the reference area: c^2 = E / (2 rho).
      const double e =
        w.Type == WallLawType::Olufsen ? w.BetaPa : 2.0 * net.Rho * std::pow(w.WaveSpeed(w.S0), 2);
      if (E > 0 && std::abs(e - E) > 1e-9 * E)
        throw DeckError("vessel " + std::to_string(k) +
          ": its stiffness varies along it; a deck's MATERIAL has one per segment");
      E = e;
      if (std::abs(w.P0 - o.ReferencePressure) > 1e-9 * std::max(1.0, std::abs(w.P0)))
        throw DeckError("vessel " + std::to_string(k) + ": its wall's reference pressure " +
          Num(w.P0) + " Pa differs from the deck's " + Num(o.ReferencePressure) + " Pa");
    }
    if (w0.Type != WallLawType::Olufsen)
      note("vessel " + std::to_string(k) +
        ": its wall law is written as Olufsen's with the same "
        "wave speed at the reference area");
    Material mk = m;
    mk.Name = "MAT" + std::to_string(k);
    mk.Parameters = { 0.0, 0.0, 0.75 * E / DynPerCm2 };
    d.Materials.push_back(mk);
    Segment s;
    s.Name = v.Name.empty() ? "vessel_" + std::to_string(k) : v.Name;
    for (char& c : s.Name)
      if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '#')
        c = '_';
    s.Id = int(k);
    s.Length = v.Length / Cm;
    s.Elements = v.Cells;
    s.InNode = v.StartNode;
    s.OutNode = v.EndNode;
    s.InletArea = w0.S0 / Cm2;
    s.OutletArea = w1.S0 / Cm2;
    s.Material = mk.Name;
    if (v.EndResistance != 0 || v.EndLoss != 0 || v.StartResistance != 0 || v.StartLoss != 0 ||
      v.FrictionFactor != 1.0)
      throw DeckError("vessel " + std::to_string(k) +
        ": junction resistances, losses or a friction factor have no svOneDSolver card other "
        "than STENOSIS, which pamtk does not write");
    const NodeCondition& c = net.Nodes[v.EndNode];
    if (c.Kind == NodeKind::OutletCoronary)
    {
      if (c.VenousPressure != 0.0)
        throw DeckError("vessel " + std::to_string(k) + ": a coronary outlet's venous pressure " +
          Num(c.VenousPressure) + " Pa: svOneDSolver's CORONARY ends its veins at 0");
      const PeriodicTable& pim = c.Table;
      if (pim.Period > 0.0 && std::abs(pim.Period - pim.Times.back()) > 1e-12 * pim.Period)
        throw DeckError("vessel " + std::to_string(k) +
          ": svOneDSolver repeats a coronary outlet's intramyocardial pressure with its last "
          "time; this one's period differs");
      DataTable t{ "OUT" + std::to_string(k), "LIST", {}, {}, 0 };
      t.Times.assign(6, -1.0);
      t.Values = { c.R1 / Resistance, c.R2 / Resistance, c.C / Compliance, c.C2 / Compliance,
        c.R3 / Resistance, 0.0 };
      for (std::size_t i = 0; i < pim.Times.size(); ++i)
      {
        t.Times.push_back(pim.Times[i]);
        t.Values.push_back(pim.Values[i] / DynPerCm2);
      }
      s.Boundary = "CORONARY";
      s.Table = t.Name;
      d.Tables.push_back(t);
    }
    if (c.Kind == NodeKind::OutletResistance || c.Kind == NodeKind::OutletWindkessel)
    {
      DataTable t{ "OUT" + std::to_string(k), "LIST", {}, {}, 0 };
      if (c.Kind == NodeKind::OutletResistance)
      {
        s.Boundary = "RESISTANCE";
        t.Values = { c.R1 / Resistance, c.VenousPressure / DynPerCm2 };
      }
      else
      {
        s.Boundary = "RCR";
        t.Values = { c.R1 / Resistance, c.C / Compliance, c.R2 / Resistance,
          c.VenousPressure / DynPerCm2 };
      }
      t.Times.assign(t.Values.size(), 0.0);
      s.Table = t.Name;
      d.Tables.push_back(t);
    }
    d.Segments.push_back(s);
  }
  // Joints: one per junction node.
  std::vector<std::vector<int>> in(nodes), out(nodes);
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    in[net.Vessels[k].EndNode].push_back(int(k));
    out[net.Vessels[k].StartNode].push_back(int(k));
  }
  for (int n = 0; n < nodes; ++n)
    if (net.Nodes[n].Kind == NodeKind::Junction)
    {
      const std::string id = std::to_string(n);
      d.Joints.push_back({ "J" + id, id, "IN" + id, "OUT" + id, 0 });
      d.JointInlets.push_back({ "IN" + id, in[n], 0 });
      d.JointOutlets.push_back({ "OUT" + id, out[n], 0 });
      if (net.Nodes[n].TotalPressure)
        note(
          "node " + id + ": its total-pressure junction is svOneDSolver's static-pressure JOINT");
    }
  d.Options.TimeStep = o.TimeStep;
  d.Options.Steps = std::max(1L, long(std::llround(o.EndTime / o.TimeStep)));
  d.Options.SaveIncrement = std::max(1L, long(std::llround(o.SaveInterval / o.TimeStep)));
  d.HasOptions = true;
  return d;
}
}
