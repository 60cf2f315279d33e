#include "vtkVesselSegmentation.h"

#include "pamtkImageConversion.h"

#include "pamtkInputChecks.h"

#include "VesselSegmentation.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkPolyDataNormals.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkVesselSegmentation);

namespace ps = pamtk::segmentation;

vtkVesselSegmentation::vtkVesselSegmentation()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkVesselSegmentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkVesselSegmentation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

int vtkVesselSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* levelSetImage = vtkImageData::GetData(outputVector, 1);
  if (!input || input->GetNumberOfPoints() == 0 || !input->GetPointData()->GetScalars())
  {
    vtkErrorMacro("The input image is empty or has no scalars: give a CT or MR volume.");
    return 0;
  }
  vtkMatrix3x3* m = input->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (m->GetElement(r, c) != (r == c ? 1.0 : 0.0))
      {
        vtkErrorMacro("The image has a direction matrix other than the identity: resample it "
                      "axis-aligned first (vtkImageReslice).");
        return 0;
      }
  if (std::string error; !pamtk::ValidImageGeometry(input, error) ||
      !pamtk::FiniteParameters(
        { { "Lower", this->Lower }, { "Upper", this->Upper },
          { "WindowSigmas", this->WindowSigmas }, { "EndMargin", this->EndMargin },
          { "PropagationScaling", this->PropagationScaling },
          { "CurvatureScaling", this->CurvatureScaling },
          { "MaximumRMSError", this->MaximumRMSError } },
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  for (double x : this->Seeds)
    if (!std::isfinite(x))
    {
      vtkErrorMacro("A seed has a NaN or infinite coordinate: give seeds inside the image.");
      return 0;
    }
  ps::Volume volume;
  static_cast<pamtk::GridGeometry&>(volume) = pamtk::GridOfImage(input);
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  volume.Values.resize(std::size_t(scalars->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    volume.Values[std::size_t(i)] = float(scalars->GetComponent(i, 0));
  ps::SegmentationOptions options;
  for (std::size_t i = 0; i + 2 < this->Seeds.size(); i += 3)
    options.Seeds.push_back({ this->Seeds[i], this->Seeds[i + 1], this->Seeds[i + 2] });
  options.Lower = this->Lower;
  options.Upper = this->Upper;
  options.WindowSigmas = this->WindowSigmas;
  options.ClipBetweenSeeds = this->ClipBetweenSeeds;
  options.EndMargin = this->EndMargin;
  options.PropagationScaling = this->PropagationScaling;
  options.CurvatureScaling = this->CurvatureScaling;
  options.MaximumIterations = this->MaximumIterations;
  options.MaximumRMSError = this->MaximumRMSError;
  ps::SegmentationResult result;
  try
  {
    result = ps::SegmentVessels(volume, options);
  }
  catch (const std::exception& e) // std::invalid_argument, or an itk::ExceptionObject
  {
    vtkErrorMacro("Vessel segmentation: " << e.what() << ".");
    return 0;
  }
  this->UpdateProgress(0.7);

  levelSetImage->SetExtent(input->GetExtent());
  levelSetImage->SetOrigin(input->GetOrigin());
  levelSetImage->SetSpacing(input->GetSpacing());
  vtkNew<vtkFloatArray> phi;
  phi->SetName("LevelSet");
  phi->SetNumberOfTuples(vtkIdType(result.LevelSet.size()));
  std::copy(result.LevelSet.begin(), result.LevelSet.end(), phi->GetPointer(0));
  levelSetImage->GetPointData()->SetScalars(phi);

  vtkNew<vtkImageData> copy;
  copy->ShallowCopy(levelSetImage);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(copy);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  if (contour->GetOutput()->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The level set has no zero crossing: nothing was segmented (check the seeds "
                  "and the window).");
    return 0;
  }
  // The pieces holding a seed (the vessels), not loose bits of the window elsewhere.
  vtkNew<vtkPolyDataConnectivityFilter> pieces;
  pieces->SetInputConnection(contour->GetOutputPort());
  if (options.Seeds.empty())
    pieces->SetExtractionModeToLargestRegion(); // automatic seeding
  else
    pieces->SetExtractionModeToPointSeededRegions();
  for (auto s : options.Seeds)
    pieces->AddSeed(contour->GetOutput()->FindPoint(s.data()));
  pieces->Update();
  if (pieces->GetOutput()->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("No piece of the segmented surface holds a seed: the level set left the seeds "
                  "outside (check the seeds, the window and the level-set scalings).");
    return 0;
  }
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(pieces->GetOutputPort());
  smooth->SetNumberOfIterations(std::max(1, this->SmoothingIterations));
  smooth->SetPassBand(this->SmoothingIterations > 0 ? 0.1 : 2.0);
  smooth->NormalizeCoordinatesOn();
  smooth->BoundarySmoothingOn();
  smooth->FeatureEdgeSmoothingOff();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(smooth->GetOutputPort());
  normals->ConsistencyOn();
  normals->SplittingOff();
  normals->AutoOrientNormalsOn();
  normals->Update();
  surface->ShallowCopy(normals->GetOutput());
  vtkFieldData* fd = surface->GetFieldData();
  for (const auto& [name, value] : { std::pair<const char*, double>{ "WindowLower", result.Lower },
         { "WindowUpper", result.Upper }, { "RegionVoxels", double(result.RegionVoxels) },
         { "LevelSetIterations", double(result.Iterations) },
         { "LevelSetRMSChange", result.RMSChange } })
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVesselSegmentation::AddSeed(double x, double y, double z)
{
  this->Seeds.insert(this->Seeds.end(), { x, y, z });
  this->Modified();
}

void vtkVesselSegmentation::RemoveAllSeeds()
{
  if (!this->Seeds.empty())
  {
    this->Seeds.clear();
    this->Modified();
  }
}

void vtkVesselSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Seeds: " << this->GetNumberOfSeeds() << "\n"
     << indent << "Lower: " << this->Lower << "\n"
     << indent << "Upper: " << this->Upper << "\n"
     << indent << "WindowSigmas: " << this->WindowSigmas << "\n"
     << indent << "ClipBetweenSeeds: " << this->ClipBetweenSeeds << "\n"
     << indent << "EndMargin: " << this->EndMargin << "\n"
     << indent << "PropagationScaling: " << this->PropagationScaling << "\n"
     << indent << "CurvatureScaling: " << this->CurvatureScaling << "\n"
     << indent << "MaximumIterations: " << this->MaximumIterations << "\n"
     << indent << "MaximumRMSError: " << this->MaximumRMSError << "\n"
     << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
}
