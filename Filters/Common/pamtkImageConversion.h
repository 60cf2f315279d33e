// The conversion layer between vtkImageData and the cores' grids (Common/Core/Grid.h), shared by
// every adapter that reads or writes an image.
#ifndef pamtkImageConversion_h
#define pamtkImageConversion_h

#include "Grid.h"
#include "pamtkFiltersModule.h"

class vtkImageData;

namespace pamtk
{
/// The grid of an image's extent: its dimensions, the world position of the extent's first voxel
/// as the origin, its spacing (the direction matrix is the adapter's to check).
PAMTKFILTERS_EXPORT GridGeometry GridOfExtent(
  const int extent[6], const double origin[3], const double spacing[3]);
PAMTKFILTERS_EXPORT GridGeometry GridOfImage(vtkImageData* image);

/// Gives `image` the grid's geometry: extent from 0, origin, spacing (no allocation).
PAMTKFILTERS_EXPORT void SetImageGrid(vtkImageData* image, const GridGeometry& grid);
}

#endif
