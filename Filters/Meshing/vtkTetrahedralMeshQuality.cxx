#include "vtkTetrahedralMeshQuality.h"

#include "pamtkTetMeshConversion.h"

#include "pamtkFieldValues.h"
#include "pamtkInputChecks.h"

#include "MeshQuality.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkTetrahedralMeshQuality);

vtkTetrahedralMeshQuality::vtkTetrahedralMeshQuality()
{
  this->SetNumberOfOutputPorts(3);
}

int vtkTetrahedralMeshQuality::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkTable");
  return 1;
}

namespace
{
vtkSmartPointer<vtkDoubleArray> DoubleColumn(const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  return a;
}

vtkSmartPointer<vtkIdTypeArray> CountColumn(const std::string& name)
{
  auto a = vtkSmartPointer<vtkIdTypeArray>::New();
  a->SetName(name.c_str());
  return a;
}

/// Output 1: one row per material.
void FillSummary(
  const pamtk::meshing::QualityReport& report, vtkStringArray* names, vtkTable* table)
{
  using pamtk::meshing::SmallDihedralThresholds;
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  vtkNew<vtkStringArray> tissue;
  tissue->SetName("Tissue");
  auto tets = CountColumn("Tets"), inverted = CountColumn("Inverted"),
       over = CountColumn("TetsOver165Deg");
  std::array<vtkSmartPointer<vtkIdTypeArray>, 3> under;
  for (std::size_t i = 0; i < under.size(); ++i)
    under[i] = CountColumn("TetsUnder" + std::to_string(int(SmallDihedralThresholds[i])) + "Deg");
  auto smin = DoubleColumn("MinDihedralAngle"), smax = DoubleColumn("MaxDihedralAngle"),
       rmean = DoubleColumn("MeanRadiusRatio"), rmax = DoubleColumn("MaxRadiusRatio"),
       volume = DoubleColumn("Volume");
  for (const auto& s : report.Materials)
  {
    material->InsertNextValue(s.Material);
    tissue->InsertNextValue(names && s.Material >= 0 && s.Material < names->GetNumberOfValues()
        ? names->GetValue(s.Material)
        : vtkStdString());
    tets->InsertNextValue(s.Tets);
    inverted->InsertNextValue(s.Inverted);
    smin->InsertNextValue(s.MinDihedral);
    smax->InsertNextValue(s.MaxDihedral);
    rmean->InsertNextValue(s.MeanRadiusRatio);
    rmax->InsertNextValue(s.MaxRadiusRatio);
    volume->InsertNextValue(s.Volume);
    for (std::size_t i = 0; i < under.size(); ++i)
      under[i]->InsertNextValue(s.UnderSmall[i]);
    over->InsertNextValue(s.OverLarge);
  }
  table->AddColumn(material);
  if (names)
    table->AddColumn(tissue);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
         tets, inverted, smin, smax, rmean, rmax, volume, under[0], under[1], under[2], over })
    table->AddColumn(a);
}

/// Output 2: counts per bin of the smallest and the largest dihedral angle.
void FillHistogram(const pamtk::meshing::QualityReport& report, vtkTable* table)
{
  auto start = DoubleColumn("BinStart");
  const auto& all = report.AllHistogram;
  for (std::size_t b = 0; b < all.Smallest.size(); ++b)
    start->InsertNextValue(double(b) * all.BinWidth);
  table->AddColumn(start);
  auto add = [&](const pamtk::meshing::DihedralHistogram& h, const std::string& suffix)
  {
    auto smallest = CountColumn(suffix), largest = CountColumn("MaxDihedral_" + suffix);
    for (std::size_t b = 0; b < h.Smallest.size(); ++b)
    {
      smallest->InsertNextValue(h.Smallest[b]);
      largest->InsertNextValue(h.Largest[b]);
    }
    table->AddColumn(smallest);
    table->AddColumn(largest);
  };
  for (std::size_t m = 0; m < report.Materials.size(); ++m)
    add(report.Histograms[m], "Material_" + std::to_string(report.Materials[m].Material));
  add(all, "All");
}
}

int vtkTetrahedralMeshQuality::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* summary = vtkTable::GetData(outputVector, 1);
  vtkTable* histogram = vtkTable::GetData(outputVector, 2);
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input mesh is empty: give a tetrahedral vtkUnstructuredGrid.");
    return 0;
  }
  // The mesh as it is (inverted and flat tets are what the report counts), materials if any.
  pamtk::TetMesh mesh;
  pamtk::TetReadOptions read;
  read.MaterialArray = input->GetCellData()->GetArray("Material") ? "Material" : nullptr;
  read.Orient = read.FlatIsError = false;
  if (std::string error; !pamtk::ReadTetMesh(input, mesh, error, read) ||
      !pamtk::FiniteParameters({ { "HistogramBinWidth", this->HistogramBinWidth } }, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  pamtk::meshing::QualityReport report;
  try
  {
    report = pamtk::meshing::ReportQuality(mesh, this->HistogramBinWidth);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(0.6);

  auto minAngle = DoubleColumn("MinDihedralAngle"), maxAngle = DoubleColumn("MaxDihedralAngle"),
       ratio = DoubleColumn("RadiusRatio"), volume = DoubleColumn("Volume");
  for (vtkDoubleArray* a : { minAngle.Get(), maxAngle.Get(), ratio.Get(), volume.Get() })
    a->SetNumberOfTuples(vtkIdType(report.Tets.size()));
  for (std::size_t c = 0; c < report.Tets.size(); ++c)
  {
    const auto& q = report.Tets[c];
    minAngle->SetValue(vtkIdType(c), q.MinDihedral);
    maxAngle->SetValue(vtkIdType(c), q.MaxDihedral);
    ratio->SetValue(vtkIdType(c), q.RadiusRatio);
    volume->SetValue(vtkIdType(c), q.Volume);
  }
  output->ShallowCopy(input);
  for (vtkDoubleArray* a : { minAngle.Get(), maxAngle.Get(), ratio.Get(), volume.Get() })
    output->GetCellData()->AddArray(a);

  FillSummary(report,
    vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("TissueNames")), summary);
  FillHistogram(report, histogram);
  this->UpdateProgress(0.7);

  const pamtk::meshing::Conformity conformity = pamtk::meshing::CheckConformity(mesh);
  vtkFieldData* fields = summary->GetFieldData();
  pamtk::AddFieldCount(fields, "BoundaryFaces", conformity.BoundaryFaces);
  pamtk::AddFieldCount(fields, "InteriorFaces", conformity.InteriorFaces);
  pamtk::AddFieldCount(fields, "InterfaceFaces", conformity.InterfaceFaces);
  pamtk::AddFieldCount(fields, "OverSharedFaces", conformity.OverSharedFaces);
  pamtk::AddFieldCount(fields, "DuplicateTets", conformity.DuplicateTets);
  pamtk::AddFieldCount(fields, "OpenBoundaryEdges", conformity.OpenBoundaryEdges);
  pamtk::AddFieldCount(fields, "HangingVertices", conformity.HangingVertices);
  pamtk::AddFieldCount(fields, "Conformal", conformity.Conformal());
  if (!conformity.Conformal())
    vtkWarningMacro("The mesh is not conformal: "
      << conformity.OverSharedFaces << " faces in three tets or more, " << conformity.DuplicateTets
      << " duplicated tets, " << conformity.OpenBoundaryEdges
      << " boundary edges in an odd number of boundary faces (holes), "
      << conformity.HangingVertices
      << " hanging vertices (on a face of another tet). A finite-element solution on it is not "
         "continuous across those faces; mesh the image again.");
  return 1;
}

void vtkTetrahedralMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HistogramBinWidth: " << this->HistogramBinWidth << "\n";
}
