#include "vtkSurfaceLayerExtrusion.h"

#include "ElectrodeTissues.h"
#include "pamtkTetMeshConversion.h"

#include "pamtkFieldValues.h"
#include "pamtkInputChecks.h"

#include "SurfaceLayer.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkSurfaceLayerExtrusion);

vtkSurfaceLayerExtrusion::vtkSurfaceLayerExtrusion()
{
  this->SetNumberOfInputPorts(2);
  this->SetSkinTissueName("Skin (Dry)");
}

int vtkSurfaceLayerExtrusion::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
    return this->Superclass::FillInputPortInformation(port, info);
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkSurfaceLayerExtrusion::~vtkSurfaceLayerExtrusion()
{
  this->SetSkinTissueName(nullptr);
}

namespace
{
/// The electrode polygons of input 1: each polygon or polyline cell (a closed polyline's repeated
/// last point dropped).
std::vector<std::vector<std::array<double, 3>>> ElectrodePolygons(vtkPolyData* input)
{
  std::vector<std::vector<std::array<double, 3>>> polygons;
  if (!input)
    return polygons;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    input->GetCellPoints(c, ids);
    std::vector<std::array<double, 3>> polygon;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      std::array<double, 3> x;
      input->GetPoint(ids->GetId(i), x.data());
      polygon.push_back(x);
    }
    if (polygon.size() > 3 && polygon.front() == polygon.back())
      polygon.pop_back();
    polygons.push_back(polygon);
  }
  return polygons;
}

/// The new materials' names in the field data TissueNames (when the input has it).
void NameMaterials(vtkFieldData* fd, const std::map<int, std::string>& named)
{
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("TissueNames"));
  if (!names)
    return;
  vtkNew<vtkStringArray> extended;
  extended->DeepCopy(names);
  for (const auto& [label, name] : named)
  {
    while (extended->GetNumberOfValues() <= label)
      extended->InsertNextValue("");
    extended->SetValue(label, name);
  }
  fd->RemoveArray("TissueNames");
  fd->AddArray(extended);
}

/// The layer's report in field data: electrode areas, clamping and quality figures.
void WriteReport(
  vtkFieldData* fd, const pamtk::meshing::LayerResult& r, const std::vector<double>& areas)
{
  if (!areas.empty())
  {
    vtkNew<vtkDoubleArray> area;
    area->SetName("ElectrodeArea");
    for (double a : areas)
      area->InsertNextValue(a);
    fd->AddArray(area);
  }
  pamtk::AddFieldValue(fd, "NonManifoldVertices", r.NonManifoldVertices);
  pamtk::AddFieldValue(fd, "InvertedBeforeClamp", r.InvertedBeforeClamp);
  pamtk::AddFieldValue(fd, "ClampedVertices", r.ClampedVertices);
  pamtk::AddFieldValue(fd, "CollapsedVertices", r.CollapsedVertices);
  pamtk::AddFieldValue(fd, "SmallestThicknessFraction", r.SmallestThicknessFraction);
  pamtk::AddFieldValue(fd, "SmallestLayerDihedralBefore", r.SmallestLayerDihedralBefore);
  pamtk::AddFieldValue(fd, "SmallestLayerDihedralAfter", r.SmallestLayerDihedralAfter);
  pamtk::AddFieldValue(fd, "ImprovedVertices", r.ImprovedVertices);
  pamtk::AddFieldValue(fd, "ResplitPrisms", r.ResplitPrisms);
}
}

int vtkSurfaceLayerExtrusion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkPolyData* polygonInput = vtkPolyData::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  const auto polygons = ElectrodePolygons(polygonInput);
  const bool anyElectrode = !this->Electrodes.empty() || !polygons.empty();

  // 1. The mesh (linear tets with materials, oriented) and the settings.
  pamtk::TetMesh mesh;
  pamtk::TetReadOptions read;
  read.FlatIsError = false; // the layer's quality step reports its slivers
  if (std::string error; !pamtk::ReadTetMesh(input, mesh, error, read) ||
      !pamtk::FiniteParameters(
        { { "Thickness", this->Thickness }, { "QualityTarget", this->QualityTarget },
          { "ElectrodeGelThickness", this->ElectrodeGelThickness },
          { "ElectrodeMetalThickness", this->ElectrodeMetalThickness } },
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!(this->Thickness > 0.0))
  {
    vtkErrorMacro("Thickness " << this->Thickness << " must be positive.");
    return 0;
  }
  if (this->LayerMaterial == 0)
  {
    vtkErrorMacro("LayerMaterial 0 is the background's label: give the skin a label > 0 (or -1, "
                  "the default: one above the input's largest).");
    return 0;
  }
  pamtk::meshing::LayerLabels labels;
  try
  {
    labels = pamtk::meshing::ChooseLayerLabels(mesh.Materials, this->LayerMaterial,
      this->ElectrodeGelMaterial, this->ElectrodeMetalMaterial, anyElectrode);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const int layerMaterial = labels.Layer, gel = labels.Gel, metal = labels.Metal;

  // 2. The skin: prism layers on the outer boundary, split into tets.
  pamtk::meshing::LayerOptions options;
  for (int k = 0; k < this->NumberOfSubLayers; ++k)
    options.Layers.push_back({ this->Thickness / this->NumberOfSubLayers, layerMaterial });
  pamtk::meshing::LayerResult r;
  options.QualitySweeps = this->QualitySweeps;
  options.QualityTarget = this->QualityTarget;
  options.ChooseSplits = this->ChooseSplits;
  try
  {
    this->UpdateProgress(0.1);
    r = pamtk::meshing::ExtrudeBoundaryLayers(mesh, options);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("The layer failed: " << e.what());
    return 0;
  }

  // 3. Electrodes: disjoint patches of the skin's outer surface, each extruded by gel and metal;
  // discs first (in the order added), then the polygons (in cell order).
  std::vector<int> electrodeOfTet(r.Mesh.Tets.size(), -1);
  std::vector<double> areas;
  if (anyElectrode)
  {
    std::vector<pamtk::meshing::ElectrodeSite> sites;
    for (std::size_t e = 0; e < this->Electrodes.size() / 4; ++e)
    {
      const double* x = &this->Electrodes[4 * e];
      sites.push_back({ { x[0], x[1], x[2] }, x[3], {} });
    }
    for (const auto& polygon : polygons)
      sites.push_back({ {}, 0.0, polygon });
    pamtk::meshing::ElectrodeOptions electrode;
    electrode.GelThickness = this->ElectrodeGelThickness;
    electrode.MetalThickness = this->ElectrodeMetalThickness;
    electrode.GelMaterial = gel;
    electrode.MetalMaterial = metal;
    electrode.QualitySweeps = this->QualitySweeps;
    electrode.QualityTarget = this->QualityTarget;
    electrode.ChooseSplits = this->ChooseSplits;
    try
    {
      pamtk::meshing::ExtrudeElectrodes(r, sites, electrode, this->NumberOfSubLayers,
        electrodeOfTet, areas,
        [this](std::size_t done, std::size_t all)
        { this->UpdateProgress(0.5 + 0.4 * double(done) / double(all)); });
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("The electrodes failed: " << e.what());
      return 0;
    }
  }

  // 4. The output: the mesh, each tet's layer and electrode, names and the report.
  pamtk::WriteTetMesh(r.Mesh, output);
  vtkNew<vtkIntArray> layers, electrodes;
  layers->SetName("LayerId");
  electrodes->SetName("ElectrodeId");
  for (vtkIntArray* a : { layers.Get(), electrodes.Get() })
    a->SetNumberOfTuples(vtkIdType(r.Mesh.Tets.size()));
  for (std::size_t t = 0; t < r.Mesh.Tets.size(); ++t)
  {
    layers->SetValue(vtkIdType(t), r.LayerOfTet[t]);
    electrodes->SetValue(vtkIdType(t), electrodeOfTet[t]);
  }
  output->GetCellData()->AddArray(layers);
  output->GetCellData()->AddArray(electrodes);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(input->GetFieldData());
  std::map<int, std::string> named{ { layerMaterial,
    this->SkinTissueName ? this->SkinTissueName : "Skin (Dry)" } };
  if (anyElectrode)
    named.insert({ { gel, pamtk::ElectrodeGel.Name }, { metal, pamtk::ElectrodeMetal.Name } });
  NameMaterials(fd, named);
  WriteReport(fd, r, areas);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSurfaceLayerExtrusion::AddElectrode(double x, double y, double z, double radius)
{
  this->Electrodes.insert(this->Electrodes.end(), { x, y, z, radius });
  this->Modified();
}

void vtkSurfaceLayerExtrusion::RemoveAllElectrodes()
{
  if (!this->Electrodes.empty())
  {
    this->Electrodes.clear();
    this->Modified();
  }
}

void vtkSurfaceLayerExtrusion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thickness: " << this->Thickness << "\n"
     << indent << "NumberOfSubLayers: " << this->NumberOfSubLayers << "\n"
     << indent << "LayerMaterial: " << this->LayerMaterial << "\n"
     << indent << "SkinTissueName: " << (this->SkinTissueName ? this->SkinTissueName : "") << "\n"
     << indent << "QualitySweeps: " << this->QualitySweeps << "\n"
     << indent << "QualityTarget: " << this->QualityTarget << "\n"
     << indent << "ChooseSplits: " << this->ChooseSplits << "\n";
}
