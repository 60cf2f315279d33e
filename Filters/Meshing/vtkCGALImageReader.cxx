#include "vtkCGALImageReader.h"

#include "LabelImageMesher.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

vtkStandardNewMacro(vtkCGALImageReader);

vtkCGALImageReader::vtkCGALImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkCGALImageReader::~vtkCGALImageReader()
{
  // this->Read is destroyed here, where LabelImage is complete.
  this->SetFileName(nullptr);
}

int vtkCGALImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: give the path of a .inr or .inr.gz image.");
    return 0;
  }
  try
  {
    this->Read =
      std::make_unique<pamtk::meshing::LabelImage>(pamtk::meshing::ReadCGALImage(this->FileName));
  }
  catch (const std::exception& e)
  {
    this->Read.reset();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const pamtk::meshing::LabelImage& image = *this->Read;
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, image.Dimensions[0] - 1, 0, image.Dimensions[1] - 1, 0,
    image.Dimensions[2] - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::SPACING(), image.Spacing.data(), 3);
  info->Set(vtkDataObject::ORIGIN(), image.Origin.data(), 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkCGALImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  pamtk::meshing::LabelImage image;
  try
  {
    if (this->Read)
      image = std::move(*this->Read);
    else // a second update without new information: read again
      image = pamtk::meshing::ReadCGALImage(this->FileName ? this->FileName : "");
    this->Read.reset();
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  output->SetExtent(
    0, image.Dimensions[0] - 1, 0, image.Dimensions[1] - 1, 0, image.Dimensions[2] - 1);
  output->SetSpacing(image.Spacing.data());
  output->SetOrigin(image.Origin.data());
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("Tissue");
  labels->SetNumberOfTuples(vtkIdType(image.Labels.size()));
  std::copy(image.Labels.begin(), image.Labels.end(), labels->GetPointer(0));
  output->GetPointData()->SetScalars(labels);
  return 1;
}

void vtkCGALImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
