#include "vtkBioimpedanceSolver.h"

#include "pamtkInputChecks.h"

#include "FrequencyGroups.h"
#include "ImpedanceSweep.h"
#include "TissueProperties.h"
#include "pamtkPieceGathering.h"
#include "pamtkTetMeshConversion.h"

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
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkBioimpedanceSolver);

namespace
{
namespace bio = pamtk::bioimpedance;
using bio::Complex;

vtkSmartPointer<vtkDoubleArray> Array(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

/// The triangles of a face selection (cell data ElectrodeId) as mesh point ids, matched by
/// position. False with `error` otherwise.
bool SelectedFaces(vtkPointSet* selection, vtkUnstructuredGrid* mesh,
  std::vector<std::pair<std::array<int, 3>, int>>& faces, std::string& error)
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
    faces.emplace_back(f, int(ids->GetComponent(c, 0)));
  }
  return true;
}

/// The material table's rows (input 1); false with `error` for missing columns.
bool TableMaterials(vtkTable* table, std::vector<bio::FixedMaterial>& rows, std::string& error)
{
  vtkAbstractArray* m = table->GetColumnByName("Material");
  vtkAbstractArray* s = table->GetColumnByName("Conductivity");
  vtkAbstractArray* e = table->GetColumnByName("RelativePermittivity");
  if (!m || !s || !e)
  {
    error = "The material table (input 1) needs the columns Material, Conductivity [S/m] and "
            "RelativePermittivity.";
    return false;
  }
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    rows.push_back({ m->GetVariantValue(r).ToInt(), s->GetVariantValue(r).ToDouble(),
      e->GetVariantValue(r).ToDouble() });
  return true;
}

/// The field data TissueNames as a vector indexed by label (empty without it).
std::vector<std::string> TissueNames(vtkDataSet* data)
{
  std::vector<std::string> names;
  if (auto* a = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("TissueNames")))
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      names.push_back(a->GetValue(i));
  return names;
}

/// The sweep's rows as the output's field data and the impedance table, the field frequency's
/// potential and current density as point and cell data.
void WriteSweep(
  const bio::SweepResult& r, int presb, int cocg, vtkUnstructuredGrid* output, vtkTable* table)
{
  const vtkIdType nF = vtkIdType(r.Rows.size()), nP = vtkIdType(r.Pairs.size());
  auto impedance = Array("Impedance", 2, nF * nP);
  impedance->SetComponentName(0, "R");
  impedance->SetComponentName(1, "X");
  auto magnitude = Array("ImpedanceMagnitude", 1, nF * nP);
  auto phase = Array("ImpedancePhase", 1, nF * nP);
  auto frequency = Array("Frequency", 1, nF);
  vtkNew<vtkIntArray> iterations, method;
  iterations->SetName("SolverIterations");
  iterations->SetNumberOfTuples(nF);
  method->SetName("SolverMethod"); // per frequency: 0 GMRES-PRESB, 1 COCG
  method->SetNumberOfTuples(nF);
  auto residual = Array("SolverResidual", 1, nF);
  auto groundCurrent = Array("GroundCurrent", 1, nF);
  auto assembly = Array("AssemblySeconds", 1, nF);
  auto setup = Array("PreconditionerSeconds", 1, nF);
  auto solve = Array("SolveSeconds", 1, nF);
  const char* columns[] = { "Frequency", "Plus", "Minus", "R", "X", "ImpedanceMagnitude", "Phase" };
  for (const char* name : columns)
    table->AddColumn(Array(name, 1, nF * nP));
  for (vtkIdType k = 0; k < nF; ++k)
  {
    const bio::FrequencyResult& row = r.Rows[std::size_t(k)];
    frequency->SetValue(k, row.Frequency);
    iterations->SetValue(k, row.Iterations);
    method->SetValue(k, row.Method == bio::KrylovMethod::Cocg ? cocg : presb);
    residual->SetValue(k, row.Residual);
    groundCurrent->SetValue(k, row.GroundCurrent);
    assembly->SetValue(k, row.AssemblySeconds);
    setup->SetValue(k, row.PreconditionerSeconds);
    solve->SetValue(k, row.SolveSeconds);
    for (vtkIdType p = 0; p < nP; ++p)
    {
      const Complex z = row.Impedance[std::size_t(p)];
      const vtkIdType at = k * nP + p;
      const double deg = std::arg(z) * 180.0 / M_PI;
      impedance->SetTuple2(at, z.real(), z.imag());
      magnitude->SetValue(at, std::abs(z));
      phase->SetValue(at, deg);
      const double values[7] = { row.Frequency, double(r.Pairs[std::size_t(p)].first),
        double(r.Pairs[std::size_t(p)].second), z.real(), z.imag(), std::abs(z), deg };
      for (int c = 0; c < 7; ++c)
        vtkDoubleArray::SafeDownCast(table->GetColumn(c))->SetValue(at, values[c]);
    }
  }

  const vtkIdType nPoints = output->GetNumberOfPoints(), nCells = output->GetNumberOfCells();
  auto potential = Array("Potential", 2, nPoints);
  potential->SetComponentName(0, "Real");
  potential->SetComponentName(1, "Imaginary");
  auto potentialMagnitude = Array("PotentialMagnitude", 1, nPoints);
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    const Complex u = r.Field.Potential[std::size_t(i)];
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
    const auto& J = r.Field.Current[std::size_t(c)];
    jRe->SetTuple3(c, J[0].real(), J[1].real(), J[2].real());
    jIm->SetTuple3(c, J[0].imag(), J[1].imag(), J[2].imag());
    jAbs->SetValue(c, std::sqrt(std::norm(J[0]) + std::norm(J[1]) + std::norm(J[2])));
    const Complex s = r.FieldConductivity[std::size_t(c)];
    sigma->SetTuple2(c, s.real(), s.imag());
  }
  for (vtkDataArray* a : { potential.Get(), potentialMagnitude.Get() })
    output->GetPointData()->AddArray(a);
  for (vtkDataArray* a : { jRe.Get(), jIm.Get(), jAbs.Get(), sigma.Get() })
    output->GetCellData()->AddArray(a);
  output->GetCellData()->SetActiveVectors("CurrentDensity");
  output->GetPointData()->SetActiveScalars("PotentialMagnitude");

  vtkFieldData* fd = output->GetFieldData();
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ impedance, magnitude, phase,
         frequency, iterations, method, residual, groundCurrent, assembly, setup, solve })
    fd->AddArray(a);
  vtkNew<vtkIntArray> pairs, ground;
  pairs->SetName("MeasuringPairs");
  pairs->SetNumberOfComponents(2);
  for (const auto& [plus, minus] : r.Pairs)
    pairs->InsertNextTuple2(plus, minus);
  ground->SetName("GroundPointId");
  ground->InsertNextValue(r.Ground);
  auto systemSetup = Array("SystemSetupSeconds", 1, 1);
  systemSetup->SetValue(0, r.SetupSeconds);
  auto area = Array("ElectrodeArea", 1, vtkIdType(r.ElectrodeArea.size()));
  for (std::size_t e = 0; e < r.ElectrodeArea.size(); ++e)
    area->SetValue(vtkIdType(e), r.ElectrodeArea[e]);
  vtkNew<vtkStringArray> units;
  units->SetName("Units");
  for (const char* u : { "Potential: V", "CurrentDensity: A/m^2", "Conductivity: S/m",
         "Impedance: ohm", "ImpedancePhase: deg", "Frequency: Hz", "ElectrodeArea: m^2",
         "GroundCurrent: fraction of I0" })
    units->InsertNextValue(u);
  for (vtkAbstractArray* a :
    std::initializer_list<vtkAbstractArray*>{ pairs, ground, systemSetup, area, units })
    fd->AddArray(a);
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
  std::string error;
  auto fail = [&](const std::string& message)
  {
    vtkErrorMacro(<< message);
    return 0;
  };
  // Under MPI every rank takes part in every solve, so a rank that fails before it must not
  // leave the others waiting: the first error of any rank is every rank's.
  const bool mpi = this->Distributed && bio::WorldRankAndSize().second > 1;

  // 0. pvbatch's pieces (mpirun -np N pvbatch): the whole mesh on every rank.
  pamtk::GatheredMesh gathered;
  vtkUnstructuredGrid* piece = input;
  vtkMultiProcessController* controller =
    this->Distributed ? pamtk::PieceController(outputVector->GetInformationObject(0)) : nullptr;
  if (controller && input)
  {
    pamtk::GatherPieces(input, controller, gathered, error);
    if (mpi)
      error = bio::FirstErrorOnAnyRank(error);
    if (!error.empty())
      return fail(error);
    input = gathered.Whole;
  }

  // 1. The mesh [m]: linear tets, positively oriented, none flat, a material each.
  pamtk::TetMesh mesh;
  vtkDataArray* electrodeIds = input ? input->GetCellData()->GetArray("ElectrodeId") : nullptr;
  std::vector<bio::FixedMaterial> rows;
  bio::SweepOptions options;
  std::vector<std::pair<std::array<int, 3>, int>> faces;
  const auto read = [&]() -> bool
  {
    pamtk::TetReadOptions how;
    how.LengthUnit = this->LengthUnit;
    if (!pamtk::FiniteParameters(
          { { "Current", this->Current }, { "ContactImpedance", this->ContactImpedance },
            { "LengthUnit", this->LengthUnit }, { "Tolerance", this->Tolerance } },
          error) ||
      !pamtk::ReadTetMesh(input, mesh, error, how) || !pamtk::FiniteTuples(electrodeIds, error))
      return false;
    if (!electrodeIds && !selection)
    {
      error = "The input has no cell data ElectrodeId, so no electrodes: add them with "
              "vtkSurfaceLayerExtrusion::AddElectrode (or mark the electrode cells).";
      return false;
    }
    // 2. Electrodes (the face selection or the marked tets), materials.
    return (!userTable || TableMaterials(userTable, rows, error)) &&
      (!selection || SelectedFaces(selection, input, faces, error));
  };
  read();
  if (mpi)
    error = bio::FirstErrorOnAnyRank(error);
  if (!error.empty())
    return fail(error);
  // The sweep's options.
  if (!this->Anisotropy.empty())
  {
    vtkDataArray* direction = input->GetCellData()->GetArray("FibreDirection");
    if (direction && direction->GetNumberOfComponents() == 3)
    {
      options.Fibres.resize(mesh.Tets.size());
      for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
        direction->GetTuple(c, options.Fibres[std::size_t(c)].data());
    }
    options.Anisotropy.insert(this->Anisotropy.begin(), this->Anisotropy.end());
  }
  options.Frequencies = this->Frequencies;
  options.Current = { this->SourceElectrode, this->SinkElectrode, this->Current };
  for (std::size_t k = 0; k + 1 < this->Pairs.size(); k += 2)
    options.Pairs.emplace_back(this->Pairs[k], this->Pairs[k + 1]);
  options.Solver.Tolerance = this->Tolerance;
  options.Solver.MaxIterations = this->MaxIterations;
  options.Solver.Method =
    this->SolverMethod == COCG ? bio::KrylovMethod::Cocg : bio::KrylovMethod::PresbGmres;
  options.FieldFrequency = this->FieldFrequencyIndex;
  options.Ground = int(this->GroundPointId);
  options.Partition = this->PartitionMethod == METIS ? bio::PartitionMethod::Metis
                                                     : bio::PartitionMethod::CoordinateBisection;

  // 3. The sweep.
  bio::SweepResult result;
  try
  {
    std::vector<bio::Electrode> electrodes;
    if (selection)
      electrodes = bio::ElectrodesOfFaces(mesh.Tets, mesh.Points.size(), faces);
    else
    {
      std::vector<int> electrodeOfTet(mesh.Tets.size());
      for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
        electrodeOfTet[std::size_t(c)] = int(electrodeIds->GetComponent(c, 0));
      electrodes = bio::ElectrodeSurfaces(mesh.Tets, electrodeOfTet, mesh.Points.size());
    }
    // The labels present (few: a set, skipping runs of the same label).
    std::set<int> present;
    for (std::size_t t = 0; t < mesh.Materials.size(); ++t)
      if (t == 0 || mesh.Materials[t] != mesh.Materials[t - 1])
        present.insert(mesh.Materials[t]);
    const std::vector<int> labels(present.begin(), present.end());
    const auto materials = bio::ResolveMaterials(labels, TissueNames(input), rows);
    options.Contact = bio::ContactImpedances(
      int(electrodes.size()), this->ContactImpedance, this->ElectrodeContact);
    const auto progress = [this](double f) { this->UpdateProgress(f); };
    // The mesh's points and tets go to the solver (not copied).
    result = this->Distributed
      ? bio::RunSweepInFrequencyGroups(
          std::move(mesh), electrodes, materials, options, this->FrequencyGroups, progress)
      : bio::RunSweep(std::move(mesh), electrodes, materials, options, progress);
  }
  catch (const std::exception& e)
  {
    return fail(e.what());
  }

  // 4. The outputs: the input with the fields (on a piece: its points' and cells'), the
  // impedance table.
  if (controller && !gathered.Replicated)
  {
    vtkNew<vtkUnstructuredGrid> whole;
    whole->ShallowCopy(input);
    WriteSweep(result, PRESB_GMRES, COCG, whole, table);
    output->ShallowCopy(piece);
    pamtk::ScatterToPiece(whole, gathered, output);
    return 1;
  }
  output->ShallowCopy(input);
  WriteSweep(result, PRESB_GMRES, COCG, output, table);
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
     << indent << "FieldFrequencyIndex: " << this->FieldFrequencyIndex << "\n"
     << indent << "FrequencyGroups: " << this->FrequencyGroups << "\n"
     << indent << "Distributed: " << this->Distributed << "\n"
     << indent << "PartitionMethod: " << this->PartitionMethod << "\n";
}
