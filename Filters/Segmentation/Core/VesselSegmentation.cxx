#include "VesselSegmentation.h"

#include "itkBinaryThresholdImageFilter.h"
#include "itkConnectedComponentImageFilter.h"
#include "itkConnectedThresholdImageFilter.h"
#include "itkFastMarchingImageFilter.h"
#include "itkImage.h"
#include "itkImportImageFilter.h"
#include "itkRelabelComponentImageFilter.h"
#include "itkSignedMaurerDistanceMapImageFilter.h"
#include "itkThresholdSegmentationLevelSetImageFilter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pamtk
{
namespace segmentation
{
namespace
{
using Image = itk::Image<float, 3>;
using Mask = itk::Image<unsigned char, 3>;

Image::Pointer ToITK(const Volume& v)
{
  auto import = itk::ImportImageFilter<float, 3>::New();
  itk::ImportImageFilter<float, 3>::SizeType size;
  itk::ImportImageFilter<float, 3>::IndexType start;
  double origin[3], spacing[3];
  for (int d = 0; d < 3; ++d)
  {
    size[d] = itk::SizeValueType(v.Dimensions[d]);
    start[d] = 0;
    origin[d] = v.Origin[d];
    spacing[d] = v.Spacing[d];
  }
  import->SetRegion({ start, size });
  import->SetOrigin(origin);
  import->SetSpacing(spacing);
  import->SetImportPointer(const_cast<float*>(v.Values.data()), v.Values.size(), false);
  import->Update();
  Image::Pointer image = import->GetOutput();
  image->DisconnectPipeline();
  return image;
}
}

namespace
{
/// Geodesic distance (mm) from a seed inside the mask (fast marching at unit speed; outside the
/// mask the front does not pass).
Image::Pointer GeodesicDistance(const Mask* mask, const std::array<int, 3>& seed)
{
  Image::Pointer speed = Image::New();
  speed->SetRegions(mask->GetLargestPossibleRegion());
  speed->CopyInformation(mask);
  speed->Allocate();
  const std::size_t n = mask->GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t i = 0; i < n; ++i)
    speed->GetBufferPointer()[i] = mask->GetBufferPointer()[i] ? 1.0f : 0.0f;
  using FastMarching = itk::FastMarchingImageFilter<Image, Image>;
  auto marching = FastMarching::New();
  marching->SetInput(speed);
  auto trial = FastMarching::NodeContainer::New();
  FastMarching::NodeType node;
  node.SetValue(0.0);
  node.SetIndex({ { seed[0], seed[1], seed[2] } });
  trial->InsertElement(0, node);
  marching->SetTrialPoints(trial);
  marching->SetOutputSize(mask->GetLargestPossibleRegion().GetSize());
  marching->SetOutputOrigin(mask->GetOrigin());
  marching->SetOutputSpacing(mask->GetSpacing());
  marching->SetOutputDirection(mask->GetDirection());
  marching->SetStoppingValue(1e6);
  marching->Update();
  return marching->GetOutput();
}

/// Automatic seeding: the largest connected region (26-connected) of the window.
Mask::Pointer LargestComponent(const Image::Pointer& image, double lower, double upper)
{
  auto window = itk::BinaryThresholdImageFilter<Image, Mask>::New();
  window->SetInput(image);
  window->SetLowerThreshold(float(lower));
  window->SetUpperThreshold(float(upper));
  window->SetInsideValue(1);
  window->SetOutsideValue(0);
  using Labels = itk::Image<unsigned int, 3>;
  auto components = itk::ConnectedComponentImageFilter<Mask, Labels>::New();
  components->SetInput(window->GetOutput());
  components->FullyConnectedOn();
  auto relabel = itk::RelabelComponentImageFilter<Labels, Labels>::New(); // largest first
  relabel->SetInput(components->GetOutput());
  relabel->Update();
  if (relabel->GetNumberOfObjects() == 0)
    throw std::invalid_argument("no voxel lies in the intensity window [" + std::to_string(lower) +
      ", " + std::to_string(upper) + "]");
  auto largest = itk::BinaryThresholdImageFilter<Labels, Mask>::New();
  largest->SetInput(relabel->GetOutput());
  largest->SetLowerThreshold(1);
  largest->SetUpperThreshold(1);
  largest->SetInsideValue(1);
  largest->SetOutsideValue(0);
  largest->Update();
  return largest->GetOutput();
}

/// The part of the region between the source (seed 0) and the targets (see the options).
Mask::Pointer ClipBetweenSeeds(
  const Mask::Pointer& region, const std::vector<std::array<int, 3>>& seeds, double margin)
{
  const auto at = [&](const Image* t, const std::array<int, 3>& s) {
    return double(t->GetPixel({ { s[0], s[1], s[2] } }));
  };
  const Image::Pointer fromSource = GeodesicDistance(region, seeds[0]);
  const std::size_t n = region->GetLargestPossibleRegion().GetNumberOfPixels();
  Mask::Pointer clipped = Mask::New();
  clipped->SetRegions(region->GetLargestPossibleRegion());
  clipped->CopyInformation(region);
  clipped->Allocate();
  clipped->FillBuffer(0);
  for (std::size_t k = 1; k < seeds.size(); ++k)
  {
    const double direct = at(fromSource, seeds[k]);
    if (!(direct < 1e5))
      throw std::invalid_argument("seed " + std::to_string(k) +
        " is not connected to seed 0 inside the intensity window: move it into the same "
        "vessel tree or widen the window");
    const Image::Pointer fromTarget = GeodesicDistance(region, seeds[k]);
    const float* a = fromSource->GetBufferPointer();
    const float* b = fromTarget->GetBufferPointer();
    const unsigned char* m = region->GetBufferPointer();
    unsigned char* out = clipped->GetBufferPointer();
    for (std::size_t i = 0; i < n; ++i)
      if (m[i] && double(a[i]) + double(b[i]) <= direct + margin)
        out[i] = 1;
  }
  return clipped;
}
}

SegmentationResult SegmentVessels(const Volume& volume, const SegmentationOptions& options)
{
  const std::size_t count =
    std::size_t(volume.Dimensions[0]) * volume.Dimensions[1] * volume.Dimensions[2];
  if (count == 0 || volume.Values.size() != count)
    throw std::invalid_argument("the volume is empty");
  for (float v : volume.Values)
    if (!std::isfinite(v))
      throw std::invalid_argument("the volume has non-finite intensities (NaN or infinite)");
  if (options.Seeds.empty() && !(options.Lower < options.Upper))
    throw std::invalid_argument("no seed and no intensity window: give points inside the vessels, "
                                "or the lumen's window (Lower < Upper) for automatic seeding");
  std::vector<std::array<int, 3>> seedIndex;
  for (std::size_t s = 0; s < options.Seeds.size(); ++s)
  {
    std::array<int, 3> ijk;
    for (int d = 0; d < 3; ++d)
    {
      ijk[d] = int(std::lround((options.Seeds[s][d] - volume.Origin[d]) / volume.Spacing[d]));
      if (ijk[d] < 0 || ijk[d] >= volume.Dimensions[d])
        throw std::invalid_argument("seed " + std::to_string(s) + " lies outside the volume");
    }
    seedIndex.push_back(ijk);
  }
  const auto at = [&](int i, int j, int k)
  { return volume.Values[(std::size_t(k) * volume.Dimensions[1] + j) * volume.Dimensions[0] + i]; };

  SegmentationResult result;
  result.Lower = options.Lower;
  result.Upper = options.Upper;
  if (!(options.Lower < options.Upper))
  {
    // The window from the seeds' neighbourhoods.
    double sum = 0.0, sum2 = 0.0, n = 0.0;
    const int r = options.SeedNeighbourhood;
    for (const auto& s : seedIndex)
      for (int k = std::max(0, s[2] - r); k <= std::min(volume.Dimensions[2] - 1, s[2] + r); ++k)
        for (int j = std::max(0, s[1] - r); j <= std::min(volume.Dimensions[1] - 1, s[1] + r); ++j)
          for (int i = std::max(0, s[0] - r); i <= std::min(volume.Dimensions[0] - 1, s[0] + r);
               ++i)
          {
            const double v = at(i, j, k);
            sum += v;
            sum2 += v * v;
            n += 1.0;
          }
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    result.Lower = mean - options.WindowSigmas * sd;
    result.Upper = mean + options.WindowSigmas * sd;
  }
  for (std::size_t s = 0; s < seedIndex.size(); ++s)
  {
    const double v = at(seedIndex[s][0], seedIndex[s][1], seedIndex[s][2]);
    if (v < result.Lower || v > result.Upper)
      throw std::invalid_argument("seed " + std::to_string(s) + " has the intensity " +
        std::to_string(v) + ", outside the window [" + std::to_string(result.Lower) + ", " +
        std::to_string(result.Upper) + "]: move it into the lumen or widen the window");
  }

  const Image::Pointer image = ToITK(volume);
  // Bone, air and tissue outside the window, and anything not connected to the seeds, go.
  Mask::Pointer start;
  if (seedIndex.empty())
    start = LargestComponent(image, result.Lower, result.Upper); // automatic seeding
  else
  {
    auto region = itk::ConnectedThresholdImageFilter<Image, Mask>::New();
    region->SetInput(image);
    region->SetLower(float(result.Lower));
    region->SetUpper(float(result.Upper));
    region->SetReplaceValue(1);
    for (const auto& s : seedIndex)
      region->AddSeed({ { s[0], s[1], s[2] } });
    region->Update();
    start = region->GetOutput();
  }
  if (options.ClipBetweenSeeds && seedIndex.size() >= 2)
    start = ClipBetweenSeeds(start, seedIndex, options.EndMargin);
  auto distance = itk::SignedMaurerDistanceMapImageFilter<Mask, Image>::New();
  distance->SetInput(start);
  distance->SetUseImageSpacing(true);
  distance->SetInsideIsPositive(false);
  distance->SetSquaredDistance(false);
  distance->Update();
  {
    const unsigned char* m = start->GetBufferPointer();
    for (std::size_t i = 0; i < count; ++i)
      result.RegionVoxels += m[i] != 0;
  }
  // The level set sees the image only near that region (two voxels around it): it cannot run
  // along the vessels beyond the seeds or into other structures of the same intensity.
  Image::Pointer feature = Image::New();
  feature->SetRegions(image->GetLargestPossibleRegion());
  feature->CopyInformation(image);
  feature->Allocate();
  {
    const double h = *std::max_element(volume.Spacing.begin(), volume.Spacing.end());
    const float* phi0 = distance->GetOutput()->GetBufferPointer();
    const float* in = image->GetBufferPointer();
    float* out = feature->GetBufferPointer();
    const float outside = float(result.Lower - 1.0 - std::abs(result.Lower));
    for (std::size_t i = 0; i < count; ++i)
      out[i] = phi0[i] <= 2.0 * h ? in[i] : outside;
  }

  // The threshold level set: grows where the intensity is inside the window, shrinks outside,
  // curvature-smoothed (ITK's convention: negative inside).
  auto levelSet = itk::ThresholdSegmentationLevelSetImageFilter<Image, Image>::New();
  levelSet->SetInput(distance->GetOutput());
  levelSet->SetFeatureImage(feature);
  levelSet->SetLowerThreshold(float(result.Lower));
  levelSet->SetUpperThreshold(float(result.Upper));
  levelSet->SetPropagationScaling(options.PropagationScaling);
  levelSet->SetCurvatureScaling(options.CurvatureScaling);
  levelSet->SetMaximumRMSError(options.MaximumRMSError);
  levelSet->SetNumberOfIterations(itk::IdentifierType(options.MaximumIterations));
  levelSet->SetIsoSurfaceValue(0.0);
  levelSet->Update();
  result.Iterations = int(levelSet->GetElapsedIterations());
  result.RMSChange = levelSet->GetRMSChange();
  const float* phi = levelSet->GetOutput()->GetBufferPointer();
  result.LevelSet.assign(phi, phi + count);
  return result;
}
}
}
