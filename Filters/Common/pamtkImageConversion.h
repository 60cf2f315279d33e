// The conversion layer between vtkImageData and the cores' grids (Common/Core/ImageGrid.h), shared
// by every adapter that reads or writes an image.
#ifndef pamtkImageConversion_h
#define pamtkImageConversion_h

#include "ImageGrid.h"
#include "TetMesh.h"
#include "pamtkFiltersModule.h"

class vtkImageData;

namespace pamtk
{
/// The grid of an image's extent: its dimensions, the world position of the extent's first voxel
/// as the origin, its spacing (the direction matrix is the adapter's to check).
PAMTKFILTERS_EXPORT GridGeometry GridOfExtent(
  const int extent[6], const double origin[3], const double spacing[3]);
PAMTKFILTERS_EXPORT GridGeometry GridOfImage(vtkImageData* image);

/// Places a mesh made on an image's voxels, in (index - extent start) x |spacing| coordinates
/// (the cores' frame: LabelImage has |spacing| and no origin), at the image's world position:
/// origin, spacing and direction matrix; a mirroring (negative spacing or direction
/// determinant) swaps two points of every tet so that they stay positively oriented.
PAMTKFILTERS_EXPORT void PlaceInImage(TetMesh& mesh, vtkImageData* image);

/// Gives `image` the grid's geometry: extent from 0, origin, spacing (no allocation).
PAMTKFILTERS_EXPORT void SetImageGrid(vtkImageData* image, const GridGeometry& grid);
}

#endif
