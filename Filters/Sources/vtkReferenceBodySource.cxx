#include "vtkReferenceBodySource.h"

#include "pamtkImageConversion.h"
#include "pamtkLandmarkConversion.h"

#include "ReferenceBody.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

vtkStandardNewMacro(vtkReferenceBodySource);

vtkReferenceBodySource::vtkReferenceBodySource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

int vtkReferenceBodySource::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkReferenceBodySource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  pamtk::meshing::LabelImage grid;
  try
  {
    grid = pamtk::sources::ReferenceBodyGrid({ this->Height, this->GirthScale, this->Spacing });
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, grid.Dimensions[0] - 1, 0, grid.Dimensions[1] - 1, 0,
    grid.Dimensions[2] - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::SPACING(), grid.Spacing.data(), 3);
  info->Set(vtkDataObject::ORIGIN(), grid.Origin.data(), 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkReferenceBodySource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* landmarks = vtkPolyData::GetData(outputVector, 1);
  pamtk::sources::ReferenceBody body;
  try
  {
    body = pamtk::sources::MakeReferenceBody({ this->Height, this->GirthScale, this->Spacing });
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const pamtk::meshing::LabelImage& im = body.Image;
  pamtk::SetImageGrid(image, im);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("Tissue");
  labels->SetNumberOfTuples(vtkIdType(im.Labels.size()));
  std::copy(im.Labels.begin(), im.Labels.end(), labels->GetPointer(0));
  image->GetPointData()->SetScalars(labels);
  vtkNew<vtkStringArray> names;
  names->SetName("TissueNames");
  for (const std::string& n : pamtk::sources::TissueNames())
    names->InsertNextValue(n);
  image->GetFieldData()->AddArray(names);

  pamtk::WriteLandmarks(body.Landmarks, landmarks);
  return 1;
}

void vtkReferenceBodySource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Height: " << this->Height << "\n"
     << indent << "GirthScale: " << this->GirthScale << "\n"
     << indent << "Spacing: " << this->Spacing << "\n";
}
