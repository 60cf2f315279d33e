// The voxel grid every pamtk core works on (plain C++, no VTK types): an axis-aligned grid of
// Dimensions[0] x [1] x [2] voxels, x fastest, voxel (i, j, k) centred at
// Origin + (i, j, k) * Spacing. Filters/Common/pamtkImageConversion.h converts vtkImageData.
#ifndef pamtk_ImageGrid_h
#define pamtk_ImageGrid_h

#include <array>
#include <cstddef>
#include <vector>

namespace pamtk
{
/// A grid's geometry without values.
struct GridGeometry
{
  std::array<int, 3> Dimensions{ 0, 0, 0 };
  std::array<double, 3> Origin{ 0.0, 0.0, 0.0 };
  std::array<double, 3> Spacing{ 1.0, 1.0, 1.0 };
  /// The number of voxels.
  std::size_t Count() const
  {
    return std::size_t(this->Dimensions[0]) * std::size_t(this->Dimensions[1]) *
      std::size_t(this->Dimensions[2]);
  }
  /// The index of voxel (i, j, k) in a value array (x fastest).
  std::size_t Index(int i, int j, int k) const
  {
    return (std::size_t(k) * std::size_t(this->Dimensions[1]) + std::size_t(j)) *
      std::size_t(this->Dimensions[0]) +
      std::size_t(i);
  }
  /// The centre of voxel (i, j, k).
  std::array<double, 3> Centre(int i, int j, int k) const
  {
    return { this->Origin[0] + i * this->Spacing[0], this->Origin[1] + j * this->Spacing[1],
      this->Origin[2] + k * this->Spacing[2] };
  }
};

/// A grid with one value of type T per voxel.
template <class T>
struct Grid : GridGeometry
{
  std::vector<T> Values;
};
}

#endif
