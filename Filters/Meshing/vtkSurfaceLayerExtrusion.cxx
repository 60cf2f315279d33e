#include "vtkSurfaceLayerExtrusion.h"

#include "ElectrodeTissues.h"
#include "pamtkTetMeshConversion.h"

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
void AddValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
}

int vtkSurfaceLayerExtrusion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkPolyData* polygonInput = vtkPolyData::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  // Electrode polygons: each polygon or polyline cell of input 1 (a closed polyline's repeated
  // last point dropped).
  std::vector<std::vector<std::array<double, 3>>> polygons;
  if (polygonInput)
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < polygonInput->GetNumberOfCells(); ++c)
    {
      polygonInput->GetCellPoints(c, ids);
      std::vector<std::array<double, 3>> polygon;
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      {
        std::array<double, 3> x;
        polygonInput->GetPoint(ids->GetId(i), x.data());
        polygon.push_back(x);
      }
      if (polygon.size() > 3 && polygon.front() == polygon.back())
        polygon.pop_back();
      polygons.push_back(polygon);
    }
  }
  const bool anyElectrode = !this->Electrodes.empty() || !polygons.empty();
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input mesh is empty: give a tetrahedral vtkUnstructuredGrid.");
    return 0;
  }
  vtkDataArray* material = input->GetCellData()->GetArray("Material");
  if (!material)
  {
    vtkErrorMacro("The input has no cell array `Material` (vtkLabelImageTetrahedralMesher "
                  "writes it).");
    return 0;
  }
  if (!(this->Thickness > 0.0) || !std::isfinite(this->Thickness))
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
  if (std::string error; !pamtk::FinitePoints(input->GetPoints(), error) ||
      !pamtk::FiniteTuples(material, error) ||
      !pamtk::FiniteParameters({ { "QualityTarget", this->QualityTarget },
                                 { "ElectrodeGelThickness", this->ElectrodeGelThickness },
                                 { "ElectrodeMetalThickness", this->ElectrodeMetalThickness } },
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  pamtk::TetMesh mesh;
  pamtk::TetReadOptions read;
  read.FlatIsError = false; // the layer's quality step reports its slivers
  if (std::string error; !pamtk::ReadTetMesh(input, mesh, error, read))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int largest = std::max(0, *std::max_element(mesh.Materials.begin(), mesh.Materials.end()));
  const int layerMaterial = this->LayerMaterial >= 0 ? this->LayerMaterial : largest + 1;
  // The electrodes' materials, checked before the layer is made: labels no input tet has (by
  // default past both the input's largest and the layer's, so that a layer material given inside
  // the input's range, e.g. the skin's label among a phantom's tissues, does not hand its
  // neighbours' labels to the gel).
  const int firstFree = std::max(largest, layerMaterial) + 1;
  const int gel = this->ElectrodeGelMaterial >= 0 ? this->ElectrodeGelMaterial : firstFree;
  const int metal =
    this->ElectrodeMetalMaterial >= 0 ? this->ElectrodeMetalMaterial : std::max(firstFree, gel) + 1;
  if (anyElectrode)
  {
    for (const auto& [label, what] : { std::pair<int, const char*>(gel, "ElectrodeGelMaterial"),
           { metal, "ElectrodeMetalMaterial" } })
    {
      const auto used = std::count(mesh.Materials.begin(), mesh.Materials.end(), label);
      if (used > 0 || label == layerMaterial || gel == metal)
      {
        vtkErrorMacro(<< what << " " << label << " is already "
                      << (gel == metal  ? "the other electrode material"
                             : used > 0 ? "a material of the input mesh"
                                        : "the layer's material")
                      << (used > 0 ? " (" + std::to_string(used) + " tets)" : std::string())
                      << ": give the electrode gel and metal labels that no tet has (or leave "
                         "them at -1 for the first free labels).");
        return 0;
      }
    }
  }
  pamtk::meshing::LayerOptions options;
  for (int k = 0; k < this->NumberOfSubLayers; ++k)
    options.Layers.push_back({ this->Thickness / this->NumberOfSubLayers, layerMaterial });
  pamtk::meshing::LayerResult r;
  options.QualitySweeps = this->QualitySweeps;
  options.QualityTarget = this->QualityTarget;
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

  // Electrodes: disjoint patches of the skin's outer surface, each extruded by gel and metal.
  std::vector<int> electrodeOfTet(r.Mesh.Tets.size(), -1);
  std::vector<double> areas;
  if (anyElectrode)
  {
    try
    {
      const auto skinSurface = pamtk::meshing::OuterBoundary(r.Mesh);
      std::vector<std::vector<std::array<int, 3>>> patches;
      std::vector<int> owner(r.Mesh.Points.size(), -1);
      // Discs first (in the order added), then the polygons (in cell order).
      const std::size_t discs = this->Electrodes.size() / 4;
      for (std::size_t e = 0; e < discs + polygons.size(); ++e)
      {
        if (e < discs)
        {
          const double* x = &this->Electrodes[4 * e];
          patches.push_back(
            pamtk::meshing::SelectPatch(r.Mesh, skinSurface, { x[0], x[1], x[2] }, x[3]));
        }
        else
          patches.push_back(
            pamtk::meshing::SelectPolygonPatch(r.Mesh, skinSurface, polygons[e - discs]));
        double area = 0.0;
        for (const auto& f : patches.back())
        {
          area += pamtk::meshing::TriangleArea(r.Mesh, f);
          for (int v : f)
          {
            if (owner[v] >= 0 && owner[v] != int(e))
              throw std::invalid_argument("electrodes " + std::to_string(owner[v]) + " and " +
                std::to_string(e) + " touch: move them apart or make them smaller");
            owner[v] = int(e);
          }
        }
        areas.push_back(area);
      }
      for (std::size_t e = 0; e < patches.size(); ++e)
      {
        pamtk::meshing::LayerOptions electrode;
        electrode.Faces = patches[e];
        electrode.QualitySweeps = this->QualitySweeps;
        electrode.QualityTarget = this->QualityTarget;
        if (this->ElectrodeGelThickness > 0.0)
          electrode.Layers.push_back({ this->ElectrodeGelThickness, gel });
        if (this->ElectrodeMetalThickness > 0.0)
          electrode.Layers.push_back({ this->ElectrodeMetalThickness, metal });
        if (electrode.Layers.empty())
          throw std::invalid_argument("an electrode needs a gel or metal thickness > 0");
        const std::size_t before = r.Mesh.Tets.size();
        pamtk::meshing::LayerResult er = pamtk::meshing::ExtrudeBoundaryLayers(r.Mesh, electrode);
        r.Mesh = std::move(er.Mesh);
        r.SmallestLayerDihedralBefore =
          std::min(r.SmallestLayerDihedralBefore, er.SmallestLayerDihedralBefore);
        r.SmallestLayerDihedralAfter =
          std::min(r.SmallestLayerDihedralAfter, er.SmallestLayerDihedralAfter);
        r.ImprovedVertices += er.ImprovedVertices;
        for (std::size_t t = before; t < r.Mesh.Tets.size(); ++t)
        {
          r.LayerOfTet.push_back(this->NumberOfSubLayers + er.LayerOfTet[t]);
          electrodeOfTet.push_back(int(e));
        }
        this->UpdateProgress(0.5 + 0.4 * double(e + 1) / double(patches.size()));
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("The electrodes failed: " << e.what());
      return 0;
    }
  }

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
  if (auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("TissueNames")))
  {
    vtkNew<vtkStringArray> extended;
    extended->DeepCopy(names);
    while (extended->GetNumberOfValues() <= layerMaterial)
      extended->InsertNextValue("");
    extended->SetValue(layerMaterial, this->SkinTissueName ? this->SkinTissueName : "Skin (Dry)");
    if (anyElectrode)
    {
      while (extended->GetNumberOfValues() <= std::max(gel, metal))
        extended->InsertNextValue("");
      extended->SetValue(gel, pamtk::ElectrodeGel.Name);
      extended->SetValue(metal, pamtk::ElectrodeMetal.Name);
    }
    fd->RemoveArray("TissueNames");
    fd->AddArray(extended);
  }
  if (!areas.empty())
  {
    vtkNew<vtkDoubleArray> area;
    area->SetName("ElectrodeArea");
    for (double a : areas)
      area->InsertNextValue(a);
    fd->AddArray(area);
  }
  AddValue(fd, "NonManifoldVertices", r.NonManifoldVertices);
  AddValue(fd, "InvertedBeforeClamp", r.InvertedBeforeClamp);
  AddValue(fd, "ClampedVertices", r.ClampedVertices);
  AddValue(fd, "CollapsedVertices", r.CollapsedVertices);
  AddValue(fd, "SmallestThicknessFraction", r.SmallestThicknessFraction);
  AddValue(fd, "SmallestLayerDihedralBefore", r.SmallestLayerDihedralBefore);
  AddValue(fd, "SmallestLayerDihedralAfter", r.SmallestLayerDihedralAfter);
  AddValue(fd, "ImprovedVertices", r.ImprovedVertices);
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
     << indent << "QualityTarget: " << this->QualityTarget << "\n";
}
