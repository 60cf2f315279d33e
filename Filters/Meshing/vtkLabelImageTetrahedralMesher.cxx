#include "vtkLabelImageTetrahedralMesher.h"

#include "pamtkImageConversion.h"
#include "pamtkTetMeshConversion.h"

#include "pamtkFieldValues.h"
#include "pamtkInputChecks.h"

#include "LabelComponents.h"
#include "LabelImageMesher.h"
#include "pamtkLabelArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <set>

vtkStandardNewMacro(vtkLabelImageTetrahedralMesher);

vtkLabelImageTetrahedralMesher::vtkLabelImageTetrahedralMesher()
{
  this->SetNumberOfInputPorts(2);
}

vtkLabelImageTetrahedralMesher::~vtkLabelImageTetrahedralMesher()
{
  this->SetLabelArrayName(nullptr);
}

int vtkLabelImageTetrahedralMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

pamtk::meshing::MesherOptions vtkLabelImageTetrahedralMesher::Options(
  vtkImageData* input, const pamtk::meshing::LabelImage& image)
{
  const int* extent = input->GetExtent();
  pamtk::meshing::MesherOptions options;
  options.FacetAngle = this->FacetAngle;
  options.FacetSize = this->FacetSize;
  options.FacetDistance = this->FacetDistance;
  options.CellRadiusEdgeRatio = this->CellRadiusEdgeRatio;
  options.DefaultCellSize = this->DefaultCellSize;
  options.Seeds = static_cast<pamtk::meshing::Seeding>(this->Seeding);
  options.Odt = this->Odt;
  options.Lloyd = this->Lloyd;
  options.Perturb = this->Perturb;
  options.Exude = this->Exude;
  options.OptimizerTimeLimit = this->OptimizerTimeLimit;
  options.SliverBound = this->SliverBound;
  options.Seed = this->Seed;
  options.LabelWeightSigma = this->LabelWeightSigma;
  options.ProtectBoxEdges = this->ProtectBoxEdges;
  options.FeatureEdgeSize = this->FeatureEdgeSize;
  options.Parallel = this->Parallel;
  options.Improve = this->Improve;
  options.ImprovementAngle = this->ImprovementAngle;
  options.MaximumSurfaceBend = this->MaximumSurfaceBend;
  for (std::size_t i = 0; i + 4 < this->RefinementSpheres.size(); i += 5)
  {
    // The core meshes in index * |spacing| coordinates (placed by origin and direction below).
    const double* v = &this->RefinementSpheres[i];
    double ijk[3];
    input->TransformPhysicalPointToContinuousIndex(v, ijk);
    options.RefinementSpheres.push_back(
      { { (ijk[0] - extent[0]) * image.Spacing[0], (ijk[1] - extent[2]) * image.Spacing[1],
          (ijk[2] - extent[4]) * image.Spacing[2] },
        v[3], v[4] });
  }
  return options;
}

bool vtkLabelImageTetrahedralMesher::ReadSizeTable(
  vtkTable* sizes, const pamtk::meshing::LabelImage& image, pamtk::meshing::MesherOptions& options)
{
  vtkDataArray* label = vtkArrayDownCast<vtkDataArray>(sizes->GetColumnByName("Label"));
  vtkDataArray* size = vtkArrayDownCast<vtkDataArray>(sizes->GetColumnByName("CellSize"));
  if (!label || !size)
  {
    vtkErrorMacro("The size table needs numeric columns `Label` and `CellSize`.");
    return false;
  }
  vtkDataArray* facetSize = vtkArrayDownCast<vtkDataArray>(sizes->GetColumnByName("FacetSize"));
  vtkDataArray* facetDistance =
    vtkArrayDownCast<vtkDataArray>(sizes->GetColumnByName("FacetDistance"));
  if ((sizes->GetColumnByName("FacetSize") && !facetSize) ||
    (sizes->GetColumnByName("FacetDistance") && !facetDistance))
  {
    vtkErrorMacro("The size table's columns `FacetSize` and `FacetDistance` must be numeric.");
    return false;
  }
  for (vtkIdType r = 0; r < label->GetNumberOfTuples(); ++r)
  {
    const int l = int(label->GetTuple1(r));
    options.CellSizes[l] = size->GetTuple1(r);
    // A non-positive (or NaN) facet value in a row: the global criterion for that label.
    if (facetSize && facetSize->GetTuple1(r) > 0.0)
      options.FacetSizes[l] = facetSize->GetTuple1(r);
    if (facetDistance && facetDistance->GetTuple1(r) > 0.0)
      options.FacetDistances[l] = facetDistance->GetTuple1(r);
  }
  std::set<int> present(image.Labels.begin(), image.Labels.end());
  for (int l : present)
  {
    if (l != 0 && !options.CellSizes.count(l))
    {
      vtkErrorMacro("Label " << l
                             << " has no row in the size table: add a row (Label, CellSize) "
                                "for every label of the image.");
      return false;
    }
  }
  return true;
}

int vtkLabelImageTetrahedralMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkTable* sizes = vtkTable::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input image is empty: give a labeled vtkImageData.");
    return 0;
  }
  if (std::string error; !pamtk::ValidImageGeometry(input, error, true) ||
      !pamtk::FiniteParameters(
        { { "FacetSize", this->FacetSize }, { "FacetDistance", this->FacetDistance },
          { "DefaultCellSize", this->DefaultCellSize }, { "FacetAngle", this->FacetAngle },
          { "CellRadiusEdgeRatio", this->CellRadiusEdgeRatio },
          { "SliverBound", this->SliverBound }, { "ImprovementAngle", this->ImprovementAngle },
          { "MaximumSurfaceBend", this->MaximumSurfaceBend },
          { "LabelWeightSigma", this->LabelWeightSigma },
          { "OptimizerTimeLimit", this->OptimizerTimeLimit },
          { "FeatureEdgeSize", this->FeatureEdgeSize } },
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (this->Parallel && this->Exude && !this->Improve)
    vtkWarningMacro("Parallel meshing does not run Mesh_3's exuder (CGAL 5.5's parallel exuder "
                    "can fail to end) and Improve is off: the mesh keeps Mesh_3's slivers. Turn "
                    "Improve on (pamtk's sliver removal) or Parallel off.");
  {
    int e[6];
    input->GetExtent(e);
    double size = 0.0; // the image's largest side [image units]
    for (int d = 0; d < 3; ++d)
      size = std::max(size, (e[2 * d + 1] - e[2 * d] + 1) * std::abs(input->GetSpacing()[d]));
    if (this->LabelWeightSigma > size)
    {
      vtkErrorMacro("LabelWeightSigma " << this->LabelWeightSigma << " is larger than the image ("
                                        << size
                                        << "): a Gaussian that wide smooths every label away; "
                                           "give about one voxel.");
      return 0;
    }
  }
  std::string error;
  vtkDataArray* labels = pamtk::labels::Find(input, this->LabelArrayName, error);
  pamtk::meshing::LabelImage image;
  if (!labels || !pamtk::labels::ToBytes(labels, image.Labels, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  for (int d = 0; d < 3; ++d)
  {
    image.Dimensions[d] = input->GetExtent()[2 * d + 1] - input->GetExtent()[2 * d] + 1;
    image.Spacing[d] = std::abs(input->GetSpacing()[d]);
  }
  pamtk::meshing::MesherOptions options = this->Options(input, image);
  if (sizes && !this->ReadSizeTable(sizes, image, options))
    return 0;

  pamtk::meshing::TetMesh mesh;
  pamtk::meshing::ImprovementResult improvement;
  pamtk::meshing::AbsorptionReport absorption;
  try
  {
    if (this->MinimumComponentSize > 1)
    {
      this->UpdateProgress(0.0);
      absorption = pamtk::meshing::AbsorbSmallComponents(image, this->MinimumComponentSize);
      if (absorption.RemainingComponents < 2 || absorption.SmallComponentsLeft > 0)
      {
        vtkErrorMacro("MinimumComponentSize "
          << this->MinimumComponentSize
          << " leaves nothing to mesh: give fewer "
             "voxels than the structures to mesh (every component of the image is "
             "smaller, or one label would be left).");
        return 0;
      }
    }
    mesh = pamtk::meshing::MeshLabelImage(
      image, options, [this](double f, const char*) { this->UpdateProgress(0.95 * f); },
      &improvement);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Meshing failed: " << e.what());
    return 0;
  }
  if (mesh.Tets.empty())
  {
    vtkErrorMacro("Mesh_3 made no tetrahedra: no seed point reached a label's surface. Switch "
                  "Seeding to components, or give labels thick enough for the facet criteria.");
    return 0;
  }

  pamtk::PlaceInImage(mesh, input); // index * |spacing| -> the image's world coordinates
  pamtk::WriteTetMesh(mesh, output);
  output->GetFieldData()->PassData(input->GetFieldData());
  if (this->Improve)
  {
    vtkNew<vtkIdTypeArray> counts;
    counts->SetName("TetsUnderTarget");
    counts->SetNumberOfComponents(2);
    counts->SetComponentName(0, "Before");
    counts->SetComponentName(1, "After");
    counts->InsertNextTuple2(double(improvement.BadBefore), double(improvement.BadAfter));
    output->GetFieldData()->AddArray(counts);
  }
  if (this->MinimumComponentSize > 1)
  {
    pamtk::AddFieldCount(
      output->GetFieldData(), "AbsorbedComponents", vtkIdType(absorption.AbsorbedComponents));
    pamtk::AddFieldCount(
      output->GetFieldData(), "AbsorbedVoxels", vtkIdType(absorption.AbsorbedVoxels));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkLabelImageTetrahedralMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n"
     << indent << "FacetAngle: " << this->FacetAngle << "\n"
     << indent << "FacetSize: " << this->FacetSize << "\n"
     << indent << "FacetDistance: " << this->FacetDistance << "\n"
     << indent << "CellRadiusEdgeRatio: " << this->CellRadiusEdgeRatio << "\n"
     << indent << "DefaultCellSize: " << this->DefaultCellSize << "\n"
     << indent << "Seeding: " << this->Seeding << "\n"
     << indent << "MinimumComponentSize: " << this->MinimumComponentSize << "\n"
     << indent << "Odt: " << this->Odt << "\n"
     << indent << "Lloyd: " << this->Lloyd << "\n"
     << indent << "Perturb: " << this->Perturb << "\n"
     << indent << "Exude: " << this->Exude << "\n"
     << indent << "OptimizerTimeLimit: " << this->OptimizerTimeLimit << "\n"
     << indent << "SliverBound: " << this->SliverBound << "\n"
     << indent << "Improve: " << this->Improve << "\n"
     << indent << "ImprovementAngle: " << this->ImprovementAngle << "\n"
     << indent << "MaximumSurfaceBend: " << this->MaximumSurfaceBend << "\n"
     << indent << "LabelWeightSigma: " << this->LabelWeightSigma << "\n"
     << indent << "ProtectBoxEdges: " << this->ProtectBoxEdges << "\n"
     << indent << "RefinementSpheres: " << this->GetNumberOfRefinementSpheres() << "\n"
     << indent << "FeatureEdgeSize: " << this->FeatureEdgeSize << "\n"
     << indent << "Seed: " << this->Seed << "\n"
     << indent << "Parallel: " << this->Parallel << "\n";
}

void vtkLabelImageTetrahedralMesher::AddRefinementSphere(
  double x, double y, double z, double radius, double size)
{
  this->RefinementSpheres.insert(this->RefinementSpheres.end(), { x, y, z, radius, size });
  this->Modified();
}

void vtkLabelImageTetrahedralMesher::RemoveAllRefinementSpheres()
{
  if (!this->RefinementSpheres.empty())
  {
    this->RefinementSpheres.clear();
    this->Modified();
  }
}
