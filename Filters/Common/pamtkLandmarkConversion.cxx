#include "pamtkLandmarkConversion.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

namespace pamtk
{
void WriteLandmarks(const std::vector<Landmark>& landmarks, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkStringArray> names;
  names->SetName("Name");
  for (const Landmark& l : landmarks)
  {
    const vtkIdType id = points->InsertNextPoint(l.Position.data());
    verts->InsertNextCell(1, &id);
    names->InsertNextValue(l.Name);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(names);
}
}
