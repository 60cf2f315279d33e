// Anthropometric scaling by parts (the paper's Sect. 9.3.2, first step): the reference body is
// cut along its axis (z) into parts, each part's height scaled to the patient's and its width
// (x, y about a body axis) to the patient's widths, the width factors blended across part
// borders so that no seam or gap appears; labels by nearest neighbour. Plain C++, no VTK.
#ifndef pamtk_personalization_PartScaling_h
#define pamtk_personalization_PartScaling_h

#include "PlaneWarp.h" // VolumeGrid

#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace pamtk
{
namespace personalization
{
struct BodyPart
{
  std::string Name;
  double ReferenceBottom = 0.0, ReferenceTop = 0.0; ///< along z in the reference image
  double PatientHeight = 0.0;                       ///< the patient's height of the part
  double WidthX = 1.0, WidthY = 1.0;                ///< patient width / reference width
};

/// The default parts of a standing body from its sole (bottom) to its vertex (top) by the
/// segment proportions of Drillis & Contini 1966 (Common/Core/BodyParts.h), which
/// vtkReferenceBodySource is built on: Feet, Shanks, Thighs, Pelvis, Trunk, Neck, Head, each
/// with its reference height as the patient height and factors 1.
std::vector<BodyPart> DefaultParts(double bottom, double top);

/// The z extent [bottom face, top face] of the non-zero voxels; throws when there is none.
template <class T>
std::array<double, 2> BodyExtent(const T* labels, const VolumeGrid& grid);

class PartScaling
{
public:
  /// Parts must be contiguous (each top the next bottom), increasing, with positive heights and
  /// factors; BlendLength is the length over which width factors change at a border (capped at
  /// half the shorter neighbour); Axis the body axis (x, y) widths scale about. The output grid
  /// has the input's spacing, z from the input's first slice, its height changed by the sum of
  /// the height changes, x and y widened for the largest factors. Throws std::invalid_argument.
  PartScaling(std::vector<BodyPart> parts, const VolumeGrid& input, std::array<double, 2> axis,
    double blendLength);

  const VolumeGrid& Output() const { return this->Grid; }
  const std::vector<BodyPart>& Parts() const { return this->BodyParts; }
  /// The patient z of the borders: PatientBorders()[i] is part i's bottom (n + 1 values).
  const std::vector<double>& PatientBorders() const { return this->Borders; }
  /// The body axis (x, y) widths scale about.
  const std::array<double, 2>& Axis() const { return this->Axis_; }

  /// The reference z and the width factors at patient z.
  std::array<double, 3> Map(double z) const;

  template <class T>
  void Scale(const T* input, T* output, T outside) const;

private:
  std::vector<BodyPart> BodyParts;
  std::vector<double> Borders;
  VolumeGrid In, Grid;
  std::array<double, 2> Axis_;
  double Blend;
};

template <class T>
std::array<double, 2> BodyExtent(const T* labels, const VolumeGrid& grid)
{
  const std::size_t slice = std::size_t(grid.Dimensions[0]) * grid.Dimensions[1];
  int lo = -1, hi = -1;
  for (int k = 0; k < grid.Dimensions[2]; ++k)
    for (std::size_t p = 0; p < slice; ++p)
      if (labels[std::size_t(k) * slice + p] != T(0))
      {
        if (lo < 0)
          lo = k;
        hi = k;
        break;
      }
  if (lo < 0)
    throw std::invalid_argument("the image has no body (every voxel is background, label 0)");
  return { grid.Origin[2] + (lo - 0.5) * grid.Spacing[2],
    grid.Origin[2] + (hi + 0.5) * grid.Spacing[2] };
}

template <class T>
void PartScaling::Scale(const T* input, T* output, T outside) const
{
  const int nx = this->Grid.Dimensions[0], ny = this->Grid.Dimensions[1];
  const int mx = this->In.Dimensions[0], my = this->In.Dimensions[1], mz = this->In.Dimensions[2];
  tbb::parallel_for(0, this->Grid.Dimensions[2],
    [&](int k)
    {
      const auto m = this->Map(this->Grid.Origin[2] + k * this->Grid.Spacing[2]);
      const long iz = std::lround((m[0] - this->In.Origin[2]) / this->In.Spacing[2]);
      for (int j = 0; j < ny; ++j)
      {
        const double y = this->Grid.Origin[1] + j * this->Grid.Spacing[1];
        const double ry = this->Axis_[1] + (y - this->Axis_[1]) / m[2];
        const long iy = std::lround((ry - this->In.Origin[1]) / this->In.Spacing[1]);
        for (int i = 0; i < nx; ++i)
        {
          const double x = this->Grid.Origin[0] + i * this->Grid.Spacing[0];
          const double rx = this->Axis_[0] + (x - this->Axis_[0]) / m[1];
          const long ix = std::lround((rx - this->In.Origin[0]) / this->In.Spacing[0]);
          const std::size_t v = (std::size_t(k) * ny + std::size_t(j)) * nx + std::size_t(i);
          output[v] = (ix < 0 || iy < 0 || iz < 0 || ix >= mx || iy >= my || iz >= mz)
            ? outside
            : input[(std::size_t(iz) * my + std::size_t(iy)) * mx + std::size_t(ix)];
        }
      }
    });
}
}
}

#endif
