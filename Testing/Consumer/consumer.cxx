// Builds pamtk's reference body and meshes nothing: a consumer of the installed package runs a
// pamtk filter in its own VTK pipeline and checks the output (exit 0 only when it is right).
#include "vtkAnthropometricScaling.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkReferenceBodySource.h"

#include <cstdio>

int main()
{
  vtkNew<vtkReferenceBodySource> body;
  body->SetSpacing(8.0);
  body->Update();
  vtkImageData* image = body->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  std::printf("reference body %d x %d x %d voxels; %d default parts, hip at %.3f H\n", dims[0],
    dims[1], dims[2], vtkAnthropometricScaling::GetNumberOfDefaultParts(),
    vtkAnthropometricScaling::GetDefaultPartBorder(3));
  return dims[0] > 10 && dims[2] > 100 && vtkAnthropometricScaling::GetNumberOfDefaultParts() == 7
    ? 0
    : 1;
}
