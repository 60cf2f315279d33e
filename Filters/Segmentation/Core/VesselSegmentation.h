// Vessel segmentation of a CT or MR volume (the paper's vascular chain): an intensity window from
// the seeds (or given), the connected region of the window around the seeds (which removes
// bone, air and surrounding tissue outside it), then ITK's threshold level set started from
// that region's signed distance to track the branches. Plain C++ interface; ITK inside.
#ifndef pamtk_VesselSegmentation_h
#define pamtk_VesselSegmentation_h

#include "ImageGrid.h"

#include <array>
#include <cstddef>
#include <vector>

namespace pamtk
{
namespace segmentation
{
/// A scalar volume on an axis-aligned grid (x fastest).
using Volume = pamtk::Grid<float>;

struct SegmentationOptions
{
  /// Seed points in the vessels (world coordinates of the volume's grid). None: automatic, the
  /// largest connected region of the window (Lower < Upper must then be given).
  std::vector<std::array<double, 3>> Seeds;
  /// The intensity window of the lumen (HU for CT); Lower >= Upper: from the seeds, their
  /// neighbourhoods' mean -/+ WindowSigmas standard deviations (over all seeds).
  double Lower = 0.0, Upper = 0.0;
  double WindowSigmas = 8.0;
  int SeedNeighbourhood = 1; ///< the half size (voxels) of each seed's neighbourhood
  /// With two or more seeds, keep only the vessel between the first seed (the source) and the
  /// others, as VMTK's seeded initialization does: the window region's voxels x with
  /// T_0(x) + T_k(x) <= T_0(seed k) + EndMargin for some target k, T_i the geodesic distance from
  /// seed i inside the region (fast marching); the branches then end about EndMargin / 2 beyond
  /// the seeds. The level set evolves in that region grown by two voxels.
  bool ClipBetweenSeeds = true;
  double EndMargin = 10.0;
  /// The threshold level set (itk::ThresholdSegmentationLevelSetImageFilter).
  double PropagationScaling = 1.0;
  double CurvatureScaling = 1.0;
  int MaximumIterations = 300;
  double MaximumRMSError = 0.002;
};

struct SegmentationResult
{
  std::vector<float> LevelSet; ///< negative inside the vessels, on the input's grid
  double Lower = 0.0, Upper = 0.0;
  std::size_t RegionVoxels = 0; ///< the region the level set starts from (after clipping)
  int Iterations = 0;
  double RMSChange = 0.0;
};

/// Throws std::invalid_argument for an empty volume, no seed, a seed outside the volume or on a
/// voxel outside the window, or a non-finite intensity.
SegmentationResult SegmentVessels(const Volume& volume, const SegmentationOptions& options);
}
}

#endif
