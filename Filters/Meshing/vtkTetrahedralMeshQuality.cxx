#include "vtkTetrahedralMeshQuality.h"

#include "pamtkTetMeshConversion.h"

#include "pamtkInputChecks.h"

#include "LabelImageMesher.h" // TetVolume, TetDihedralRange

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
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
  const vtkIdType n = input->GetNumberOfCells();
  vtkDataArray* material = input->GetCellData()->GetArray("Material");
  // The mesh as it is (inverted and flat tets are what the report counts), materials if any.
  pamtk::TetMesh mesh;
  pamtk::TetReadOptions read;
  read.MaterialArray = material ? "Material" : nullptr;
  read.Orient = read.FlatIsError = false;
  if (std::string error; !pamtk::ReadTetMesh(input, mesh, error, read) ||
      !pamtk::FiniteParameters({ { "HistogramBinWidth", this->HistogramBinWidth } }, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  // Radius ratio from vtkMeshQuality (the Verdict measure).
  vtkNew<vtkMeshQuality> verdict;
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(input);
  verdict->SetInputData(copy);
  verdict->SetTetQualityMeasureToRadiusRatio();
  verdict->Update();
  vtkDataArray* radiusRatio =
    vtkDataSet::SafeDownCast(verdict->GetOutput())->GetCellData()->GetArray("Quality");

  vtkNew<vtkDoubleArray> minAngle, maxAngle, ratio, volume;
  minAngle->SetName("MinDihedralAngle");
  maxAngle->SetName("MaxDihedralAngle");
  ratio->SetName("RadiusRatio");
  volume->SetName("Volume");
  for (vtkDoubleArray* a : { minAngle.Get(), maxAngle.Get(), ratio.Get(), volume.Get() })
    a->SetNumberOfTuples(n);
  struct Stats
  {
    long Tets = 0, Inverted = 0;
    double Min = 180.0, Max = 0.0, RatioSum = 0.0, RatioMax = 0.0, Volume = 0.0;
  };
  std::map<int, Stats> stats;
  const int bins = int(std::ceil(90.0 / this->HistogramBinWidth));
  std::map<int, std::vector<long>> counts;
  for (vtkIdType c = 0; c < n; ++c)
  {
    const auto range = pamtk::meshing::TetDihedralRange(mesh, std::size_t(c));
    const double v = pamtk::meshing::TetVolume(mesh, std::size_t(c));
    const double rr = radiusRatio ? radiusRatio->GetTuple1(c) : 0.0;
    minAngle->SetValue(c, range[0]);
    maxAngle->SetValue(c, range[1]);
    ratio->SetValue(c, rr);
    volume->SetValue(c, v);
    const int m = material ? mesh.Materials[std::size_t(c)] : 0;
    Stats& s = stats[m];
    ++s.Tets;
    s.Inverted += v <= 0.0;
    s.Min = std::min(s.Min, range[0]);
    s.Max = std::max(s.Max, range[1]);
    s.RatioSum += rr;
    s.RatioMax = std::max(s.RatioMax, rr);
    s.Volume += v;
    auto& h = counts[m];
    h.resize(std::size_t(bins), 0);
    ++h[std::size_t(std::clamp(int(range[0] / this->HistogramBinWidth), 0, bins - 1))];
  }
  output->ShallowCopy(input);
  for (vtkDoubleArray* a : { minAngle.Get(), maxAngle.Get(), ratio.Get(), volume.Get() })
    output->GetCellData()->AddArray(a);

  vtkNew<vtkIntArray> mat, tets, inverted;
  vtkNew<vtkDoubleArray> smin, smax, rmean, rmax, vol;
  mat->SetName("Material");
  tets->SetName("Tets");
  inverted->SetName("Inverted");
  smin->SetName("MinDihedralAngle");
  smax->SetName("MaxDihedralAngle");
  rmean->SetName("MeanRadiusRatio");
  rmax->SetName("MaxRadiusRatio");
  vol->SetName("Volume");
  for (const auto& [m, s] : stats)
  {
    mat->InsertNextValue(m);
    tets->InsertNextValue(int(s.Tets));
    inverted->InsertNextValue(int(s.Inverted));
    smin->InsertNextValue(s.Min);
    smax->InsertNextValue(s.Max);
    rmean->InsertNextValue(s.RatioSum / double(s.Tets));
    rmax->InsertNextValue(s.RatioMax);
    vol->InsertNextValue(s.Volume);
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ mat.Get(), tets.Get(),
         inverted.Get(), smin.Get(), smax.Get(), rmean.Get(), rmax.Get(), vol.Get() })
    summary->AddColumn(a);

  vtkNew<vtkDoubleArray> start;
  start->SetName("BinStart");
  vtkNew<vtkIntArray> all;
  all->SetName("All");
  for (int b = 0; b < bins; ++b)
  {
    start->InsertNextValue(b * this->HistogramBinWidth);
    long total = 0;
    for (const auto& [m, h] : counts)
      total += h[std::size_t(b)];
    all->InsertNextValue(int(total));
  }
  histogram->AddColumn(start);
  for (const auto& [m, h] : counts)
  {
    vtkNew<vtkIntArray> column;
    column->SetName(("Material_" + std::to_string(m)).c_str());
    for (long v : h)
      column->InsertNextValue(int(v));
    histogram->AddColumn(column);
  }
  histogram->AddColumn(all);
  return 1;
}

void vtkTetrahedralMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HistogramBinWidth: " << this->HistogramBinWidth << "\n";
}
