#include "pamtkImageConversion.h"

#include "vtkImageData.h"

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
}
