#include "ImpedanceSweep.h"

#include "ElectrodeTissues.h"
#include "LargeArrays.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace pamtk::bioimpedance
{
Complex MaterialProperty::At(double f) const
{
  return this->Fixed ? Complex(this->Sigma, 2.0 * M_PI * f * VacuumPermittivity * this->EpsR)
                     : ComplexConductivity(this->Tissue, f);
}

namespace
{
std::string Quoted(const std::vector<std::string>& names, int label)
{
  return label >= 0 && label < int(names.size()) && !names[std::size_t(label)].empty()
    ? " (\"" + names[std::size_t(label)] + "\")"
    : std::string();
}

/// A tet face (sorted point ids) and its tet.
struct Face
{
  std::array<int, 3> V;
  int Tet;
};

/// The faces of the tets whose three points are all marked, sorted by their point ids (a face
/// that appears once is on the boundary).
std::vector<Face> FacesOfMarkedPoints(
  const std::vector<std::array<int, 4>>& tets, const std::vector<bool>& marked)
{
  std::vector<Face> faces;
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip)
    {
      Face face{ {}, int(t) };
      int c = 0;
      bool all = true;
      for (int a = 0; a < 4; ++a)
        if (a != skip)
        {
          face.V[std::size_t(c++)] = tets[t][std::size_t(a)];
          all = all && marked[std::size_t(tets[t][std::size_t(a)])];
        }
      if (all)
      {
        std::sort(face.V.begin(), face.V.end());
        faces.push_back(face);
      }
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.V < b.V; });
  return faces;
}
}

std::map<int, MaterialProperty> ResolveMaterials(const std::vector<int>& labels,
  const std::vector<std::string>& tissueNames, const std::vector<FixedMaterial>& user)
{
  static const std::map<std::string, ColeCole> gabriel = ShippedColeColeTable();
  std::map<int, MaterialProperty> properties;
  for (int label : labels)
  {
    const std::string name = label >= 0 && label < int(tissueNames.size())
      ? tissueNames[std::size_t(label)]
      : std::string();
    MaterialProperty p;
    if (auto it = gabriel.find(name); it != gabriel.end())
    {
      p.Tissue = it->second;
      properties[label] = p;
    }
    for (const ElectrodeTissue& e : ElectrodeTissues)
      if (name == e.Name)
      {
        p.Fixed = true;
        p.Sigma = e.Conductivity;
        p.EpsR = e.RelativePermittivity;
        properties[label] = p;
      }
  }
  for (std::size_t r = 0; r < user.size(); ++r)
  {
    MaterialProperty p;
    p.Fixed = true;
    p.Sigma = user[r].Conductivity;
    p.EpsR = user[r].RelativePermittivity;
    if (!std::isfinite(p.Sigma) || !std::isfinite(p.EpsR) || p.Sigma < 0.0 || p.EpsR < 0.0 ||
      (p.Sigma == 0.0 && p.EpsR == 0.0))
    {
      std::ostringstream m;
      m << "Row " << r << " of the material table has Conductivity " << p.Sigma
        << " and RelativePermittivity " << p.EpsR
        << ": give finite, non-negative values, not both zero.";
      throw std::invalid_argument(m.str());
    }
    properties[user[r].Label] = p;
  }
  std::ostringstream missing;
  for (int label : labels)
    if (!properties.count(label))
      missing << " " << label << Quoted(tissueNames, label);
  if (!missing.str().empty())
    throw std::invalid_argument("No electrical properties for material(s)" + missing.str() +
      ": name them after Gabriel et al.'s tissues (field data TissueNames, e.g. with "
      "vtkAssignTissueNames) or give Conductivity and RelativePermittivity in the material "
      "table (input 1).");
  return properties;
}

std::vector<Electrode> ElectrodeSurfaces(const std::vector<std::array<int, 4>>& tets,
  const std::vector<int>& electrodeOfTet, std::size_t points)
{
  int electrodes = 0;
  std::vector<bool> near(points, false);
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (electrodeOfTet[t] >= 0)
    {
      electrodes = std::max(electrodes, electrodeOfTet[t] + 1);
      for (int v : tets[t])
        near[std::size_t(v)] = true;
    }
  const std::vector<Face> faces = FacesOfMarkedPoints(tets, near);
  std::vector<Electrode> out(static_cast<std::size_t>(electrodes));
  for (std::size_t i = 0; i < faces.size();)
  {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].V == faces[i].V)
      ++j;
    const int e = electrodeOfTet[std::size_t(faces[i].Tet)];
    if (j == i + 1 && e >= 0)
      out[std::size_t(e)].push_back(faces[i].V);
    i = j;
  }
  return out;
}

std::vector<Electrode> ElectrodesOfFaces(const std::vector<std::array<int, 4>>& tets,
  std::size_t points, const std::vector<std::pair<std::array<int, 3>, int>>& selected)
{
  std::vector<std::pair<std::array<int, 3>, int>> faces;
  int electrodes = 0;
  std::vector<bool> near(points, false);
  for (auto [f, e] : selected)
  {
    if (e < 0)
      continue;
    std::sort(f.begin(), f.end());
    faces.emplace_back(f, e);
    electrodes = std::max(electrodes, e + 1);
    for (int v : f)
      near[std::size_t(v)] = true;
  }
  // Each selected face must be the face of exactly one tet (on the boundary).
  std::vector<std::array<int, 3>> candidates;
  for (const Face& f : FacesOfMarkedPoints(tets, near))
    candidates.push_back(f.V);
  std::vector<Electrode> out(static_cast<std::size_t>(electrodes));
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    const auto range = std::equal_range(candidates.begin(), candidates.end(), faces[k].first);
    if (range.second - range.first != 1)
      throw std::invalid_argument("Face " + std::to_string(k) + " of the face selection is " +
        (range.first == range.second ? "not a face of the mesh"
                                     : "inside the mesh, not on its boundary") +
        ": electrodes are boundary faces.");
    out[std::size_t(faces[k].second)].push_back(faces[k].first);
  }
  return out;
}

std::vector<double> ContactImpedances(
  int electrodes, double common, const std::vector<std::pair<int, double>>& perElectrode)
{
  std::vector<double> contact;
  if (!(common > 0.0) && perElectrode.empty())
    return contact;
  contact.assign(std::size_t(electrodes), common);
  for (const auto& [e, z] : perElectrode)
  {
    if (e < 0 || e >= electrodes)
      throw std::invalid_argument("A contact impedance is given for electrode " +
        std::to_string(e) + ", which does not exist (electrodes 0.." +
        std::to_string(electrodes - 1) + ").");
    contact[std::size_t(e)] = z;
  }
  for (int e = 0; e < electrodes; ++e)
    if (!(contact[std::size_t(e)] > 0.0) || !std::isfinite(contact[std::size_t(e)]))
    {
      std::ostringstream m;
      m << "Electrode " << e << " has the contact impedance " << contact[std::size_t(e)]
        << " ohm m^2: with the complete electrode model every electrode needs one > 0 (set "
           "ContactImpedance).";
      throw std::invalid_argument(m.str());
    }
  return contact;
}

namespace
{
/// The part of the progress the system's set-up stands for (geometry, electrodes, pattern).
constexpr double SetupShare = 0.05;

void CheckSweep(const SweepOptions& o, int electrodes, std::vector<std::pair<int, int>>& pairs)
{
  if (o.Frequencies.empty())
    throw std::invalid_argument("No frequency: AddFrequency (Hz).");
  for (double f : o.Frequencies)
  {
    std::ostringstream m;
    if (!(f > 0.0) || !std::isfinite(f))
      m << "The frequency " << f << " Hz is not positive: give frequencies > 0.";
    else if (f > MaximumFrequency)
      m << "The frequency " << f
        << " Hz is beyond the tissue model (Gabriel et al. 1996 fit 10 Hz .. 20 GHz; at most "
        << MaximumFrequency << " Hz here): give a lower one.";
    if (!m.str().empty())
      throw std::invalid_argument(m.str());
  }
  const std::string range = "0.." + std::to_string(electrodes - 1);
  if (electrodes < 2)
    throw std::invalid_argument("The mesh has " + std::to_string(electrodes) +
      " electrode(s) (cell data ElectrodeId or the face selection): at least two are needed "
      "for a current pair.");
  pairs = o.Pairs.empty() ? std::vector<std::pair<int, int>>{ { o.Current.Source, o.Current.Sink } }
                          : o.Pairs;
  for (const auto& [plus, minus] : pairs)
  {
    for (int e : { plus, minus })
      if (e < 0 || e >= electrodes)
        throw std::invalid_argument("Measuring electrode " + std::to_string(e) +
          " does not exist (the mesh has electrodes " + range + ").");
    if (plus == minus)
      throw std::invalid_argument("The measuring pair (" + std::to_string(plus) + ", " +
        std::to_string(minus) + ") uses one electrode twice.");
  }
  const Injection& i = o.Current;
  if (i.Source < 0 || i.Sink < 0 || i.Source >= electrodes || i.Sink >= electrodes ||
    i.Source == i.Sink)
    throw std::invalid_argument("The current pair (" + std::to_string(i.Source) + ", " +
      std::to_string(i.Sink) + ") must be two different electrodes of " + range + ".");
}
}

SweepResult RunSweep(TetMesh mesh, const std::vector<Electrode>& electrodes,
  const std::map<int, MaterialProperty>& materials, const SweepOptions& options,
  const std::function<void(double)>& progress)
{
  SweepResult result;
  CheckSweep(options, int(electrodes.size()), result.Pairs);
  const std::size_t nTets = mesh.Tets.size();
  for (int label : mesh.Materials)
    if (!materials.count(label))
      throw std::invalid_argument(
        "No electrical properties for material " + std::to_string(label) + ".");

  // Anisotropic materials: longitudinal = ratio x the material's conductivity along the fibres.
  std::unique_ptr<Fibres> fibres;
  std::vector<double> ratioOfTet;
  if (!options.Anisotropy.empty())
  {
    if (options.Fibres.size() != nTets)
      throw std::invalid_argument(
        "Anisotropic materials need cell data FibreDirection (3 components): give the fibre "
        "direction of their cells, or RemoveAllMaterialAnisotropies.");
    fibres = std::make_unique<Fibres>();
    fibres->Direction.assign(nTets, { 0.0, 0.0, 0.0 });
    fibres->Longitudinal.assign(nTets, 0.0);
    ratioOfTet.assign(nTets, 1.0);
    for (std::size_t t = 0; t < nTets; ++t)
    {
      const auto it = options.Anisotropy.find(mesh.Materials[t]);
      const auto& d = options.Fibres[t];
      const double length = Norm(d);
      if (it == options.Anisotropy.end() || !(length > 0.0) || !std::isfinite(length))
        continue;
      fibres->Direction[t] = { d[0] / length, d[1] / length, d[2] / length };
      ratioOfTet[t] = it->second;
    }
  }

  const auto setupStart = std::chrono::steady_clock::now();
  std::unique_ptr<ConductorSystem> built;
  try
  {
    built = std::make_unique<ConductorSystem>(std::move(mesh.Points), std::move(mesh.Tets),
      electrodes, options.Ground, options.Contact, options.Group, options.Partition);
  }
  catch (const std::exception& e)
  {
    throw std::invalid_argument(std::string("Cannot set up the problem: ") + e.what() + ".");
  }
  ConductorSystem& system = *built;
  result.SetupSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - setupStart).count();
  if (progress)
    progress(SetupShare);
  result.Ground = system.Ground();
  for (int e = 0; e < system.NumberOfElectrodes(); ++e)
    result.ElectrodeArea.push_back(system.ElectrodeArea(e));

  const std::vector<double>& freqs = options.Frequencies;
  const int nF = int(freqs.size());
  const int field = std::clamp(options.FieldFrequency, 0, nF - 1);
  // Warm starts: the previous frequency's potential, or the line in log f through the last two
  // (U changes smoothly with frequency).
  std::vector<Complex> previous, older, guess;
  std::vector<Complex> conductivity = LargeVector<Complex>(nTets);
  // Each tet's material as its place in `materials` (looked up once, not per frequency).
  std::vector<int> place = LargeVector<int>(nTets);
  {
    std::map<int, int> placeOf;
    for (const auto& [label, p] : materials)
      placeOf.emplace(label, int(placeOf.size()));
    int lastLabel = 0, lastPlace = -1;
    for (std::size_t t = 0; t < nTets; ++t)
    {
      if (lastPlace < 0 || mesh.Materials[t] != lastLabel)
      {
        lastLabel = mesh.Materials[t];
        lastPlace = placeOf.at(lastLabel);
      }
      place[t] = lastPlace;
    }
  }
  std::vector<Complex> ofPlace(materials.size());
  for (int k = 0; k < nF; ++k)
  {
    const double f = freqs[std::size_t(k)];
    std::size_t m = 0;
    for (const auto& entry : materials)
      ofPlace[m++] = entry.second.At(f);
    for (std::size_t t = 0; t < nTets; ++t)
    {
      conductivity[t] = ofPlace[std::size_t(place[t])];
      if (fibres)
        fibres->Longitudinal[t] = ratioOfTet[t] * conductivity[t];
    }
    if (!older.empty())
    {
      const double step = std::log(f / freqs[std::size_t(k - 1)]) /
        std::log(freqs[std::size_t(k - 1)] / freqs[std::size_t(k - 2)]);
      guess.resize(previous.size());
      for (std::size_t i = 0; i < guess.size(); ++i)
        guess[i] = previous[i] + step * (previous[i] - older[i]);
    }
    else
      guess = previous;
    FieldSolution s;
    SolverOptions solver = options.Solver;
    solver.CurrentDensity = k == field; // the fields of one frequency are kept
    try
    {
      s = system.Solve(
        conductivity, options.Current, solver, guess.empty() ? nullptr : &guess, fibres.get());
    }
    catch (const std::invalid_argument& e)
    {
      std::ostringstream m;
      m << "At " << f << " Hz: " << e.what() << ".";
      throw std::invalid_argument(m.str());
    }
    catch (const std::exception& e)
    {
      std::ostringstream m;
      m << "At " << f << " Hz: " << e.what() << ".";
      throw std::runtime_error(m.str());
    }
    FrequencyResult row;
    row.Frequency = f;
    row.Iterations = s.Iterations;
    row.Method = s.Method;
    row.Residual = s.RelativeResidual;
    row.GroundCurrent = s.GroundCurrent;
    row.AssemblySeconds = s.AssemblySeconds;
    row.PreconditionerSeconds = s.PreconditionerSeconds;
    row.SolveSeconds = s.SolveSeconds;
    for (const auto& [plus, minus] : result.Pairs)
      row.Impedance.push_back(TransferImpedance(s, plus, minus, options.Current));
    result.Rows.push_back(std::move(row));
    older = std::move(previous);
    previous = s.Potential;
    if (k > 0 && f == freqs[std::size_t(k - 1)])
      older.clear(); // a repeated frequency: no line through the two (frequencies are > 0)
    if (k == field)
    {
      result.Field = std::move(s);
      result.FieldConductivity = conductivity;
    }
    if (progress)
      progress(SetupShare + (1.0 - SetupShare) * double(k + 1) / nF);
  }
  return result;
}
}
