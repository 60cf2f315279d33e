#include "pamtkImageConversion.h"

#include "vtkImageData.h"
#include "vtkMatrix3x3.h"

#include <cmath>
#include <utility>

namespace pamtk
{
GridGeometry GridOfExtent(const int extent[6], const double origin[3], const double spacing[3])
{
  GridGeometry g;
  for (int d = 0; d < 3; ++d)
  {
    g.Dimensions[std::size_t(d)] = extent[2 * d + 1] - extent[2 * d] + 1;
    g.Origin[std::size_t(d)] = origin[d] + extent[2 * d] * spacing[d];
    g.Spacing[std::size_t(d)] = spacing[d];
  }
  return g;
}

GridGeometry GridOfImage(vtkImageData* image)
{
  return GridOfExtent(image->GetExtent(), image->GetOrigin(), image->GetSpacing());
}

void SetImageGrid(vtkImageData* image, const GridGeometry& grid)
{
  image->SetExtent(0, grid.Dimensions[0] - 1, 0, grid.Dimensions[1] - 1, 0, grid.Dimensions[2] - 1);
  image->SetOrigin(grid.Origin.data());
  image->SetSpacing(grid.Spacing.data());
}

void PlaceInImage(TetMesh& mesh, vtkImageData* image)
{
  const int* extent = image->GetExtent();
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const double* direction = image->GetDirectionMatrix()->GetData();
  double flip = image->GetDirectionMatrix()->Determinant() < 0.0 ? -1.0 : 1.0;
  for (int d = 0; d < 3; ++d)
    flip *= spacing[d] < 0.0 ? -1.0 : 1.0;
  for (auto& x : mesh.Points)
  {
    double local[3];
    for (int d = 0; d < 3; ++d)
      local[d] = (x[std::size_t(d)] / std::abs(spacing[d]) + extent[2 * d]) * spacing[d];
    for (int r = 0; r < 3; ++r)
      x[std::size_t(r)] = origin[r] + direction[3 * r] * local[0] +
        direction[3 * r + 1] * local[1] + direction[3 * r + 2] * local[2];
  }
  if (flip < 0.0)
    for (auto& t : mesh.Tets)
      std::swap(t[2], t[3]);
}
}
