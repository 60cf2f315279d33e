#include "vtkBioimpedanceSolver.h"

#include "pamtkInputChecks.h"

#include "BioimpedanceFEM.h"
#include "TissueProperties.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkBioimpedanceSolver);

namespace
{
using pamtk::bioimpedance::Complex;
namespace bio = pamtk::bioimpedance;
/// The highest frequency accepted [Hz]: Gabriel et al.'s Cole-Cole fits span 10 Hz .. 20 GHz;
/// 100 GHz leaves room for a sweep's end without inventing tissue properties far beyond it.
constexpr double MaximumFrequency = 100e9;

/// A material's properties: Cole-Cole by tissue name or fixed (sigma, eps_r) values.
struct Property
{
  bool Fixed = false;
  double Sigma = 0.0;
  double EpsR = 0.0;
  bio::ColeCole Tissue;

  Complex At(double f) const
  {
    return this->Fixed ? Complex(this->Sigma, 2.0 * M_PI * f * bio::VacuumPermittivity * this->EpsR)
                       : bio::ComplexConductivity(this->Tissue, f);
  }
};

vtkSmartPointer<vtkDoubleArray> Array(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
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

/// The boundary faces (faces of one tet only) of the cells of each electrode.
std::vector<bio::Electrode> ElectrodeSurfaces(const std::vector<std::array<int, 4>>& tets,
  const std::vector<int>& electrodeOfTet, int electrodes, std::size_t points)
{
  std::vector<bool> near(points, false);
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (electrodeOfTet[t] >= 0)
      for (int v : tets[t])
        near[std::size_t(v)] = true;
  const std::vector<Face> faces = FacesOfMarkedPoints(tets, near);
  std::vector<bio::Electrode> out(static_cast<std::size_t>(electrodes));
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

/// Electrodes from a face selection: its triangles (cell data ElectrodeId) matched to mesh
/// points by position, each a boundary face of the mesh. False with `error` otherwise.
bool SelectedFaces(vtkPointSet* selection, vtkUnstructuredGrid* mesh,
  const std::vector<std::array<int, 4>>& tets, std::vector<bio::Electrode>& out, std::string& error)
{
  vtkDataArray* ids = selection->GetCellData()->GetArray("ElectrodeId");
  if (!ids || selection->GetNumberOfCells() == 0)
  {
    error = "The face selection (input 2) needs triangles with cell data ElectrodeId.";
    return false;
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  const double tolerance = 1e-6 * mesh->GetLength();
  std::vector<vtkIdType> match(std::size_t(selection->GetNumberOfPoints()), -1);
  for (vtkIdType p = 0; p < selection->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    selection->GetPoint(p, x);
    const vtkIdType q = locator->FindClosestPoint(x);
    mesh->GetPoint(q, y);
    if (q < 0 || std::sqrt(vtkMath::Distance2BetweenPoints(x, y)) > tolerance)
    {
      std::ostringstream m;
      m << "Point " << p << " of the face selection (" << x[0] << ", " << x[1] << ", " << x[2]
        << ") is not a point of the mesh: select faces of this mesh's surface.";
      error = m.str();
      return false;
    }
    match[std::size_t(p)] = q;
  }
  std::vector<std::pair<std::array<int, 3>, int>> faces; // sorted ids, electrode
  int electrodes = 0;
  for (vtkIdType c = 0; c < selection->GetNumberOfCells(); ++c)
  {
    if (selection->GetCellType(c) != VTK_TRIANGLE)
    {
      error = "Cell " + std::to_string(c) +
        " of the face selection is not a triangle: select triangle faces (a tet mesh's "
        "surface, e.g. vtkDataSetSurfaceFilter).";
      return false;
    }
    vtkIdList* pts = selection->GetCell(c)->GetPointIds();
    std::array<int, 3> f;
    for (int a = 0; a < 3; ++a)
      f[std::size_t(a)] = int(match[std::size_t(pts->GetId(a))]);
    std::sort(f.begin(), f.end());
    const int e = int(ids->GetComponent(c, 0));
    if (e < 0)
      continue;
    faces.emplace_back(f, e);
    electrodes = std::max(electrodes, e + 1);
  }
  // Each selected face must be the face of exactly one tet (on the boundary).
  std::vector<bool> near(std::size_t(mesh->GetNumberOfPoints()), false);
  for (const auto& f : faces)
    for (int v : f.first)
      near[std::size_t(v)] = true;
  std::vector<std::array<int, 3>> candidates;
  for (const Face& f : FacesOfMarkedPoints(tets, near))
    candidates.push_back(f.V);
  out.assign(std::size_t(electrodes), {});
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    const auto range = std::equal_range(candidates.begin(), candidates.end(), faces[k].first);
    if (range.second - range.first != 1)
    {
      error = "Face " + std::to_string(k) + " of the face selection is " +
        (range.first == range.second ? "not a face of the mesh"
                                     : "inside the mesh, not on its boundary") +
        ": electrodes are boundary faces.";
      return false;
    }
    out[std::size_t(faces[k].second)].push_back(faces[k].first);
  }
  return true;
}
}

vtkBioimpedanceSolver::vtkBioimpedanceSolver()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

vtkBioimpedanceSolver::~vtkBioimpedanceSolver() = default;

void vtkBioimpedanceSolver::AddFrequency(double hertz)
{
  this->Frequencies.push_back(hertz);
  this->Modified();
}

void vtkBioimpedanceSolver::RemoveAllFrequencies()
{
  this->Frequencies.clear();
  this->Modified();
}

void vtkBioimpedanceSolver::SetFrequency(double hertz)
{
  this->Frequencies.assign(1, hertz);
  this->Modified();
}

void vtkBioimpedanceSolver::AddMeasuringPair(int plus, int minus)
{
  this->Pairs.push_back(plus);
  this->Pairs.push_back(minus);
  this->Modified();
}

void vtkBioimpedanceSolver::RemoveAllMeasuringPairs()
{
  this->Pairs.clear();
  this->Modified();
}

void vtkBioimpedanceSolver::SetElectrodeContactImpedance(int electrode, double z)
{
  this->ElectrodeContact.emplace_back(electrode, z);
  this->Modified();
}

void vtkBioimpedanceSolver::RemoveAllElectrodeContactImpedances()
{
  this->ElectrodeContact.clear();
  this->Modified();
}

void vtkBioimpedanceSolver::SetMaterialAnisotropy(int material, double ratio)
{
  if (!(ratio > 0.0) || !std::isfinite(ratio))
  {
    vtkErrorMacro(
      "An anisotropy ratio must be positive (longitudinal / transverse), not " << ratio << ".");
    return;
  }
  this->Anisotropy.emplace_back(material, ratio);
  this->Modified();
}

void vtkBioimpedanceSolver::RemoveAllMaterialAnisotropies()
{
  this->Anisotropy.clear();
  this->Modified();
}

namespace
{
// sigma* = sigma + j w eps0 eps_r of a shipped tissue at f; NaN for an unknown name or f <= 0.
std::complex<double> ShippedAdmittivity(const char* tissue, double frequency)
{
  static const std::map<std::string, bio::ColeCole> gabriel = bio::ShippedColeColeTable();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!tissue || !(frequency > 0.0) || !std::isfinite(frequency))
    return { nan, nan };
  const auto it = gabriel.find(tissue);
  return it == gabriel.end() ? std::complex<double>(nan, nan)
                             : bio::ComplexConductivity(it->second, frequency);
}
}

double vtkBioimpedanceSolver::GetTissueConductivity(const char* tissue, double frequency)
{
  return ShippedAdmittivity(tissue, frequency).real();
}

double vtkBioimpedanceSolver::GetTissueRelativePermittivity(const char* tissue, double frequency)
{
  return ShippedAdmittivity(tissue, frequency).imag() /
    (2.0 * vtkMath::Pi() * frequency * bio::VacuumPermittivity);
}

vtkTable* vtkBioimpedanceSolver::GetImpedanceTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkBioimpedanceSolver::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 1 ? "vtkTable" : "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkBioimpedanceSolver::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkTable");
  return 1;
}

int vtkBioimpedanceSolver::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkTable* userTable = vtkTable::GetData(inputVector[1], 0);
  vtkPointSet* selection = vtkPointSet::GetData(inputVector[2], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  if (!input || input->GetNumberOfCells() == 0 || !input->GetPoints())
  {
    vtkErrorMacro("The input has no cells: give a tetrahedral mesh (e.g. from "
                  "vtkLabelImageTetrahedralMesher and vtkSurfaceLayerExtrusion).");
    return 0;
  }
  const vtkIdType nCells = input->GetNumberOfCells();
  const vtkIdType nPoints = input->GetNumberOfPoints();
  for (vtkIdType c = 0; c < nCells; ++c)
    if (input->GetCellType(c) != VTK_TETRA)
    {
      vtkErrorMacro(
        "Cell " << c << " is not a tetrahedron (type " << input->GetCellType(c)
                << "): the solver takes linear tetrahedra only (vtkDataSetTriangleFilter "
                   "or mesh with vtkLabelImageTetrahedralMesher).");
      return 0;
    }
  vtkDataArray* material = input->GetCellData()->GetArray("Material");
  if (!material || material->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The input has no cell data Material: give each tet its material label.");
    return 0;
  }
  vtkDataArray* electrodeIds = input->GetCellData()->GetArray("ElectrodeId");
  if (!electrodeIds && !selection)
  {
    vtkErrorMacro("The input has no cell data ElectrodeId, so no electrodes: add them with "
                  "vtkSurfaceLayerExtrusion::AddElectrode (or mark the electrode cells).");
    return 0;
  }
  if (std::string error; !pamtk::FiniteTuples(material, error) ||
      !pamtk::FiniteTuples(electrodeIds, error) ||
      !pamtk::FiniteParameters(
        { { "Current", this->Current }, { "ContactImpedance", this->ContactImpedance },
          { "LengthUnit", this->LengthUnit }, { "Tolerance", this->Tolerance } },
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (this->Frequencies.empty())
  {
    vtkErrorMacro("No frequency: AddFrequency (Hz).");
    return 0;
  }
  for (double f : this->Frequencies)
  {
    if (!(f > 0.0) || !std::isfinite(f))
    {
      vtkErrorMacro("The frequency " << f << " Hz is not positive: give frequencies > 0.");
      return 0;
    }
    if (f > MaximumFrequency)
    {
      vtkErrorMacro("The frequency " << f
                                     << " Hz is beyond the tissue model (Gabriel et al. "
                                        "1996 fit 10 Hz .. 20 GHz; at most "
                                     << MaximumFrequency << " Hz here): give a lower one.");
      return 0;
    }
  }

  // Geometry (SI) and electrodes.
  std::vector<std::array<double, 3>> points(static_cast<std::size_t>(nPoints));
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    double x[3];
    input->GetPoint(p, x);
    for (int d = 0; d < 3; ++d)
    {
      if (!std::isfinite(x[d]))
      {
        vtkErrorMacro("Point " << p << " has a non-finite coordinate: fix the mesh.");
        return 0;
      }
      points[std::size_t(p)][std::size_t(d)] = x[d] * this->LengthUnit;
    }
  }
  std::vector<std::array<int, 4>> tets(static_cast<std::size_t>(nCells));
  std::vector<int> electrodeOfTet(static_cast<std::size_t>(nCells));
  std::vector<int> labelOfTet(static_cast<std::size_t>(nCells));
  int electrodes = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    input->GetCellPoints(c, ids);
    for (int a = 0; a < 4; ++a)
      tets[std::size_t(c)][std::size_t(a)] = int(ids->GetId(a));
    electrodeOfTet[std::size_t(c)] = electrodeIds ? int(electrodeIds->GetComponent(c, 0)) : -1;
    electrodes = std::max(electrodes, electrodeOfTet[std::size_t(c)] + 1);
    labelOfTet[std::size_t(c)] = int(material->GetComponent(c, 0));
  }
  // VTK's tets may be negatively oriented (e.g. from other meshers): orient them. A tet flat
  // to rounding has no orientation to trust: an error naming it (bio::MeasureTet).
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    auto& t = tets[std::size_t(c)];
    const bio::TetMeasure m = bio::MeasureTet(points[std::size_t(t[0])], points[std::size_t(t[1])],
      points[std::size_t(t[2])], points[std::size_t(t[3])]);
    if (m.Flat())
    {
      auto* names =
        vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("TissueNames"));
      const int label = labelOfTet[std::size_t(c)];
      const double unit3 = this->LengthUnit * this->LengthUnit * this->LengthUnit;
      vtkErrorMacro("Cell " << c << " (Material " << label
                            << (names && label >= 0 && label < names->GetNumberOfValues()
                                   ? " '" + names->GetValue(label) + "'"
                                   : std::string())
                            << ") is flat: volume " << m.SixVolume / 6.0 / unit3
                            << " (input units^3) for a longest edge of "
                            << m.LongestEdge / this->LengthUnit
                            << ", under the relative tolerance 6 V <= " << bio::FlatTetTolerance
                            << " x edge^3. Remove or repair flat tets (e.g. re-mesh, or "
                               "vtkTetrahedralMeshQuality to find them).");
      return 0;
    }
    if (m.SixVolume < 0.0)
      std::swap(t[2], t[3]);
  }
  std::vector<bio::Electrode> surfaces;
  if (selection)
  {
    std::string error;
    if (!SelectedFaces(selection, input, tets, surfaces, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    electrodes = int(surfaces.size());
  }
  else
    surfaces = ElectrodeSurfaces(tets, electrodeOfTet, electrodes, points.size());
  if (electrodes < 2)
  {
    vtkErrorMacro("The mesh has " << electrodes
                                  << " electrode(s) (cell data ElectrodeId or the face "
                                     "selection): at least two are needed for a current pair.");
    return 0;
  }
  std::vector<int> pairs = this->Pairs;
  if (pairs.empty())
    pairs = { this->SourceElectrode, this->SinkElectrode };
  for (int e : pairs)
    if (e < 0 || e >= electrodes)
    {
      vtkErrorMacro("Measuring electrode " << e << " does not exist (the mesh has electrodes 0.."
                                           << electrodes - 1 << ").");
      return 0;
    }
  for (std::size_t k = 0; k < pairs.size(); k += 2)
    if (pairs[k] == pairs[k + 1])
    {
      vtkErrorMacro("The measuring pair (" << pairs[k] << ", " << pairs[k + 1]
                                           << ") uses one electrode twice.");
      return 0;
    }
  if (this->SourceElectrode < 0 || this->SinkElectrode < 0 || this->SourceElectrode >= electrodes ||
    this->SinkElectrode >= electrodes || this->SourceElectrode == this->SinkElectrode)
  {
    vtkErrorMacro("The current pair (" << this->SourceElectrode << ", " << this->SinkElectrode
                                       << ") must be two different electrodes of 0.."
                                       << electrodes - 1 << ".");
    return 0;
  }

  // Material properties: the user's table, then tissue names, then the electrode defaults.
  std::map<int, Property> properties;
  {
    static const std::map<std::string, bio::ColeCole> gabriel = bio::ShippedColeColeTable();
    auto* names =
      vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("TissueNames"));
    std::vector<int> labels(labelOfTet);
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    for (int label : labels)
    {
      const std::string name =
        names && label >= 0 && label < names->GetNumberOfValues() ? names->GetValue(label) : "";
      Property p;
      if (auto it = gabriel.find(name); it != gabriel.end())
      {
        p.Tissue = it->second;
        properties[label] = p;
      }
      else if (name == "Electrode Gel" || name == "Electrode Metal")
      {
        p.Fixed = true;
        p.Sigma = name == "Electrode Gel" ? 1.0 : 1e3;
        p.EpsR = name == "Electrode Gel" ? 80.0 : 1.0;
        properties[label] = p;
      }
    }
    if (userTable)
    {
      vtkAbstractArray* m = userTable->GetColumnByName("Material");
      vtkAbstractArray* s = userTable->GetColumnByName("Conductivity");
      vtkAbstractArray* e = userTable->GetColumnByName("RelativePermittivity");
      if (!m || !s || !e)
      {
        vtkErrorMacro("The material table (input 1) needs the columns Material, Conductivity "
                      "[S/m] and RelativePermittivity.");
        return 0;
      }
      for (vtkIdType r = 0; r < userTable->GetNumberOfRows(); ++r)
      {
        Property p;
        p.Fixed = true;
        p.Sigma = s->GetVariantValue(r).ToDouble();
        p.EpsR = e->GetVariantValue(r).ToDouble();
        if (!std::isfinite(p.Sigma) || !std::isfinite(p.EpsR) || p.Sigma < 0.0 || p.EpsR < 0.0 ||
          (p.Sigma == 0.0 && p.EpsR == 0.0))
        {
          vtkErrorMacro("Row " << r << " of the material table has Conductivity " << p.Sigma
                               << " and RelativePermittivity " << p.EpsR
                               << ": give finite, non-negative values, not both zero.");
          return 0;
        }
        properties[m->GetVariantValue(r).ToInt()] = p;
      }
    }
    std::ostringstream missing;
    for (int label : labels)
      if (!properties.count(label))
        missing << " " << label
                << (names && label >= 0 && label < names->GetNumberOfValues()
                       ? " (\"" + names->GetValue(label) + "\")"
                       : std::string());
    if (!missing.str().empty())
    {
      vtkErrorMacro("No electrical properties for material(s)"
        << missing.str()
        << ": name them after Gabriel et al.'s tissues (field data TissueNames, e.g. with "
           "vtkAssignTissueNames) or give Conductivity and RelativePermittivity in the "
           "material table (input 1).");
      return 0;
    }
  }

  std::vector<double> contact;
  if (this->ContactImpedance > 0.0 || !this->ElectrodeContact.empty())
  {
    contact.assign(std::size_t(electrodes), this->ContactImpedance);
    for (const auto& [e, z] : this->ElectrodeContact)
    {
      if (e < 0 || e >= electrodes)
      {
        vtkErrorMacro("A contact impedance is given for electrode "
          << e << ", which does not exist (electrodes 0.." << electrodes - 1 << ").");
        return 0;
      }
      contact[std::size_t(e)] = z;
    }
    for (int e = 0; e < electrodes; ++e)
      if (!(contact[std::size_t(e)] > 0.0) || !std::isfinite(contact[std::size_t(e)]))
      {
        vtkErrorMacro("Electrode " << e << " has the contact impedance " << contact[std::size_t(e)]
                                   << " ohm m^2: with the complete electrode model every "
                                      "electrode needs one > 0 (set ContactImpedance).");
        return 0;
      }
  }
  std::unique_ptr<bio::ConductorSystem> system;
  const auto setupStart = std::chrono::steady_clock::now();
  try
  {
    system = std::make_unique<bio::ConductorSystem>(
      points, tets, surfaces, int(this->GroundPointId), contact);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot set up the problem: " << e.what() << ".");
    return 0;
  }

  const double setupSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - setupStart).count();
  const int nF = int(this->Frequencies.size());
  const int nP = int(pairs.size() / 2);
  const int fieldFrequency = std::min(this->FieldFrequencyIndex, nF - 1);
  auto impedance = Array("Impedance", 2, vtkIdType(nF) * nP);
  impedance->SetComponentName(0, "R");
  impedance->SetComponentName(1, "X");
  auto magnitude = Array("ImpedanceMagnitude", 1, vtkIdType(nF) * nP);
  auto phase = Array("ImpedancePhase", 1, vtkIdType(nF) * nP);
  auto frequency = Array("Frequency", 1, nF);
  auto iterations = vtkSmartPointer<vtkIntArray>::New();
  iterations->SetName("SolverIterations");
  iterations->SetNumberOfTuples(nF);
  auto method = vtkSmartPointer<vtkIntArray>::New();
  method->SetName("SolverMethod"); // per frequency: 0 GMRES-PRESB, 1 COCG
  method->SetNumberOfTuples(nF);
  auto residual = Array("SolverResidual", 1, nF);
  auto groundCurrent = Array("GroundCurrent", 1, nF);
  auto assembly = Array("AssemblySeconds", 1, nF);
  auto setup = Array("PreconditionerSeconds", 1, nF);
  auto solve = Array("SolveSeconds", 1, nF);
  for (const char* name : { "Frequency", "Plus", "Minus", "R", "X", "ImpedanceMagnitude", "Phase" })
    table->AddColumn(Array(name, 1, vtkIdType(nF) * nP));

  output->ShallowCopy(input);
  bio::Injection injection;
  injection.Source = this->SourceElectrode;
  injection.Sink = this->SinkElectrode;
  injection.Current = this->Current;
  bio::SolverOptions options;
  options.Tolerance = this->Tolerance;
  options.MaxIterations = this->MaxIterations;
  options.Method =
    this->SolverMethod == COCG ? bio::KrylovMethod::Cocg : bio::KrylovMethod::PresbGmres;
  // Warm starts: the previous frequency's potential, or the line in log f through the last
  // two (U changes smoothly with frequency).
  std::vector<Complex> previous, older, guess;
  std::vector<Complex> conductivity(tets.size());
  // Anisotropic materials: longitudinal = ratio x the material's conductivity along the
  // cells' FibreDirection.
  std::unique_ptr<bio::Fibres> fibres;
  std::vector<double> ratioOfTet;
  if (!this->Anisotropy.empty())
  {
    vtkDataArray* direction = input->GetCellData()->GetArray("FibreDirection");
    if (!direction || direction->GetNumberOfComponents() != 3)
    {
      vtkErrorMacro("Anisotropic materials need cell data FibreDirection (3 components): give "
                    "the fibre direction of their cells, or RemoveAllMaterialAnisotropies.");
      return 0;
    }
    fibres = std::make_unique<bio::Fibres>();
    fibres->Direction.assign(tets.size(), { 0.0, 0.0, 0.0 });
    fibres->Longitudinal.assign(tets.size(), 0.0);
    ratioOfTet.assign(tets.size(), 1.0);
    std::map<int, double> ratio(this->Anisotropy.begin(), this->Anisotropy.end());
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      const auto it = ratio.find(labelOfTet[std::size_t(c)]);
      double d[3];
      direction->GetTuple(c, d);
      const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (it == ratio.end() || !(length > 0.0) || !std::isfinite(length))
        continue;
      fibres->Direction[std::size_t(c)] = { d[0] / length, d[1] / length, d[2] / length };
      ratioOfTet[std::size_t(c)] = it->second;
    }
  }
  for (int k = 0; k < nF; ++k)
  {
    const double f = this->Frequencies[std::size_t(k)];
    std::map<int, Complex> byLabel;
    for (const auto& [label, p] : properties)
      byLabel[label] = p.At(f);
    for (std::size_t t = 0; t < tets.size(); ++t)
    {
      conductivity[t] = byLabel[labelOfTet[t]];
      if (fibres)
        fibres->Longitudinal[t] = ratioOfTet[t] * conductivity[t];
    }
    bio::FieldSolution s;
    try
    {
      if (!older.empty())
      {
        const double step = std::log(f / this->Frequencies[std::size_t(k - 1)]) /
          std::log(this->Frequencies[std::size_t(k - 1)] / this->Frequencies[std::size_t(k - 2)]);
        guess.resize(previous.size());
        for (std::size_t i = 0; i < guess.size(); ++i)
          guess[i] = previous[i] + step * (previous[i] - older[i]);
      }
      else
        guess = previous;
      s = system->Solve(
        conductivity, injection, options, guess.empty() ? nullptr : &guess, fibres.get());
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("At " << f << " Hz: " << e.what() << ".");
      return 0;
    }
    frequency->SetValue(k, f);
    iterations->SetValue(k, s.Iterations);
    method->SetValue(k, s.Method == bio::KrylovMethod::Cocg ? COCG : PRESB_GMRES);
    residual->SetValue(k, s.RelativeResidual);
    groundCurrent->SetValue(k, s.GroundCurrent);
    assembly->SetValue(k, s.AssemblySeconds);
    setup->SetValue(k, s.PreconditionerSeconds);
    solve->SetValue(k, s.SolveSeconds);
    for (int p = 0; p < nP; ++p)
    {
      const Complex z = bio::TransferImpedance(
        s, pairs[std::size_t(2 * p)], pairs[std::size_t(2 * p + 1)], injection);
      const vtkIdType row = vtkIdType(k) * nP + p;
      const double deg = std::arg(z) * 180.0 / M_PI;
      impedance->SetTuple2(row, z.real(), z.imag());
      magnitude->SetValue(row, std::abs(z));
      phase->SetValue(row, deg);
      const double values[7] = { f, double(pairs[std::size_t(2 * p)]),
        double(pairs[std::size_t(2 * p + 1)]), z.real(), z.imag(), std::abs(z), deg };
      for (int c = 0; c < 7; ++c)
        vtkDoubleArray::SafeDownCast(table->GetColumn(c))->SetValue(row, values[c]);
    }
    if (k == fieldFrequency)
    {
      auto potential = Array("Potential", 2, nPoints);
      potential->SetComponentName(0, "Real");
      potential->SetComponentName(1, "Imaginary");
      auto potentialMagnitude = Array("PotentialMagnitude", 1, nPoints);
      for (vtkIdType i = 0; i < nPoints; ++i)
      {
        const Complex u = s.Potential[std::size_t(i)];
        potential->SetTuple2(i, u.real(), u.imag());
        potentialMagnitude->SetValue(i, std::abs(u));
      }
      auto jRe = Array("CurrentDensity", 3, nCells);
      auto jIm = Array("CurrentDensityImaginary", 3, nCells);
      auto jAbs = Array("CurrentDensityMagnitude", 1, nCells);
      auto sigma = Array("Conductivity", 2, nCells);
      sigma->SetComponentName(0, "Real");
      sigma->SetComponentName(1, "Imaginary");
      for (vtkIdType c = 0; c < nCells; ++c)
      {
        const auto& J = s.Current[std::size_t(c)];
        jRe->SetTuple3(c, J[0].real(), J[1].real(), J[2].real());
        jIm->SetTuple3(c, J[0].imag(), J[1].imag(), J[2].imag());
        jAbs->SetValue(c, std::sqrt(std::norm(J[0]) + std::norm(J[1]) + std::norm(J[2])));
        sigma->SetTuple2(
          c, conductivity[std::size_t(c)].real(), conductivity[std::size_t(c)].imag());
      }
      output->GetPointData()->AddArray(potential);
      output->GetPointData()->AddArray(potentialMagnitude);
      output->GetCellData()->AddArray(jRe);
      output->GetCellData()->AddArray(jIm);
      output->GetCellData()->AddArray(jAbs);
      output->GetCellData()->AddArray(sigma);
      output->GetCellData()->SetActiveVectors("CurrentDensity");
      output->GetPointData()->SetActiveScalars("PotentialMagnitude");
    }
    older = std::move(previous);
    previous = std::move(s.Potential);
    if (k > 0 && f == this->Frequencies[std::size_t(k - 1)])
      older.clear(); // a repeated frequency: no line through the two (frequencies are > 0)
    this->UpdateProgress(double(k + 1) / nF);
  }

  vtkFieldData* fd = output->GetFieldData();
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ impedance, magnitude, phase,
         frequency, iterations, method, residual, groundCurrent, assembly, setup, solve })
    fd->AddArray(a);
  auto pairArray = vtkSmartPointer<vtkIntArray>::New();
  pairArray->SetName("MeasuringPairs");
  pairArray->SetNumberOfComponents(2);
  for (int p = 0; p < nP; ++p)
    pairArray->InsertNextTuple2(pairs[std::size_t(2 * p)], pairs[std::size_t(2 * p + 1)]);
  fd->AddArray(pairArray);
  auto ground = vtkSmartPointer<vtkIntArray>::New();
  ground->SetName("GroundPointId");
  ground->InsertNextValue(system->Ground());
  fd->AddArray(ground);
  auto systemSetup = Array("SystemSetupSeconds", 1, 1);
  systemSetup->SetValue(0, setupSeconds);
  fd->AddArray(systemSetup);
  auto area = Array("ElectrodeArea", 1, electrodes);
  for (int e = 0; e < electrodes; ++e)
    area->SetValue(e, system->ElectrodeArea(e));
  fd->AddArray(area);
  auto units = vtkSmartPointer<vtkStringArray>::New();
  units->SetName("Units");
  for (const char* u : { "Potential: V", "CurrentDensity: A/m^2", "Conductivity: S/m",
         "Impedance: ohm", "ImpedancePhase: deg", "Frequency: Hz", "ElectrodeArea: m^2",
         "GroundCurrent: fraction of I0" })
    units->InsertNextValue(u);
  fd->AddArray(units);
  return 1;
}

void vtkBioimpedanceSolver::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LengthUnit: " << this->LengthUnit << "\n";
  os << indent << "Frequencies:";
  for (double f : this->Frequencies)
    os << " " << f;
  os << "\n"
     << indent << "Current pair: " << this->SourceElectrode << " -> " << this->SinkElectrode << ", "
     << this->Current << " A\n"
     << indent << "Measuring pairs: " << this->Pairs.size() / 2 << "\n"
     << indent << "GroundPointId: " << this->GroundPointId << "\n"
     << indent << "ContactImpedance: " << this->ContactImpedance << " ohm m^2 ("
     << this->ElectrodeContact.size() << " per-electrode values)\n"
     << indent << "SolverMethod: " << (this->SolverMethod == COCG ? "COCG" : "PRESB_GMRES") << "\n"
     << indent << "Tolerance: " << this->Tolerance << ", MaxIterations: " << this->MaxIterations
     << "\n"
     << indent << "FieldFrequencyIndex: " << this->FieldFrequencyIndex << "\n";
}
