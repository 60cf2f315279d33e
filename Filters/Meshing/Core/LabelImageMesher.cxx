#include "LabelImageMesher.h"
#include "LabelImageMesherModes.h"

#include <CGAL/Image_3.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace pamtk::meshing
{
namespace
{
void Validate(const LabelImage& image, const MesherOptions& options, std::set<int>& labels)
{
  const std::size_t n =
    std::size_t(image.Dimensions[0]) * image.Dimensions[1] * std::size_t(image.Dimensions[2]);
  if (image.Dimensions[0] < 1 || image.Dimensions[1] < 1 || image.Dimensions[2] < 1 || n == 0)
    throw std::invalid_argument("the image is empty: give a labeled image with voxels");
  if (image.Labels.size() != n)
    throw std::invalid_argument("the image has " + std::to_string(image.Labels.size()) +
      " labels for " + std::to_string(n) + " voxels");
  for (int d = 0; d < 3; ++d)
    if (!(image.Spacing[d] > 0.0) || !std::isfinite(image.Spacing[d]))
      throw std::invalid_argument("the image spacing must be positive and finite");
  std::vector<bool> seen(256, false);
  for (std::uint8_t l : image.Labels)
    seen[l] = true;
  for (int l = 1; l < 256; ++l)
    if (seen[l])
      labels.insert(l);
  if (labels.empty())
    throw std::invalid_argument(
      "the image has only background (label 0): nothing to mesh; label the tissues 1..255");
  if (labels.size() == 1 && !seen[0])
    throw std::invalid_argument("every voxel has the label " + std::to_string(*labels.begin()) +
      ": no interface to mesh; pad the image with background (label 0) around the tissues");
  for (const auto* table : { &options.CellSizes, &options.FacetSizes, &options.FacetDistances })
    for (const auto& [label, size] : *table)
      if (!(size > 0.0) || !std::isfinite(size))
        throw std::invalid_argument(std::string("the ") +
          (table == &options.CellSizes       ? "cell size"
              : table == &options.FacetSizes ? "facet size"
                                             : "facet distance") +
          " of label " + std::to_string(label) + " must be positive and finite");
  for (std::size_t i = 0; i < options.RefinementSpheres.size(); ++i)
  {
    const auto& sphere = options.RefinementSpheres[i];
    const bool finite = std::isfinite(sphere.Centre[0]) && std::isfinite(sphere.Centre[1]) &&
      std::isfinite(sphere.Centre[2]) && std::isfinite(sphere.Radius) && std::isfinite(sphere.Size);
    if (!finite || !(sphere.Radius > 0.0) || !(sphere.Size > 0.0))
      throw std::invalid_argument("refinement sphere " + std::to_string(i) +
        ": the centre must be finite and the radius and facet size positive");
  }
  if (!(options.LabelWeightSigma >= 0.0) || !std::isfinite(options.LabelWeightSigma))
    throw std::invalid_argument("the label weight sigma must be >= 0 (0: no weights)");
  if (!(options.FacetAngle > 0.0 && options.FacetAngle <= 30.0))
    throw std::invalid_argument(
      "the facet angle must be in (0, 30] degrees (Mesh_3 may not terminate above 30)");
  if (options.Improve &&
    !(options.ImprovementAngle > 0.0 && options.ImprovementAngle < 70.5 &&
      options.MaximumSurfaceBend >= 0.0 && options.MaximumSurfaceBend <= 90.0))
    throw std::invalid_argument("the improvement angle must be in (0, 70.5) degrees and the "
                                "largest surface bend in [0, 90] degrees");
  if (!(options.CellRadiusEdgeRatio >= 2.0))
    throw std::invalid_argument(
      "the cell radius-edge ratio must be >= 2 (Mesh_3 may not terminate below 2)");
}
}

TetMesh MeshLabelImage(const LabelImage& image, const MesherOptions& options, Progress progress,
  ImprovementResult* improvement)
{
  std::set<int> labels;
  Validate(image, options, labels);
  // Mesh_3's stages in [0, 0.8] when the improvement follows (measured: 12-24% of Mesh_3's time
  // on the reference body), in [0, 1] otherwise.
  const double share = options.Improve ? 0.8 : 1.0;
  const Progress report = [&](double f, const char* stage)
  {
    if (progress && (f < 1.0 || !options.Improve))
      progress(share * f, stage);
  };
  TetMesh mesh = options.Parallel ? detail::MeshParallel(image, options, labels, report)
                                  : detail::MeshSequential(image, options, labels, report);
  if (options.Improve)
  {
    ImprovementOptions improve;
    improve.TargetAngle = options.ImprovementAngle;
    improve.MaximumSurfaceBend = options.MaximumSurfaceBend;
    if (progress)
      progress(share, "improvement");
    const ImprovementResult result = ImproveTetMesh(mesh, improve,
      [&](double f)
      {
        if (progress)
          progress(share + (1.0 - share) * f, "improvement");
      });
    if (improvement)
      *improvement = result;
    if (progress)
      progress(1.0, "done");
  }
  return mesh;
}

LabelImage ReadCGALImage(const std::string& path)
{
  CGAL::Image_3 im;
  if (!im.read(path.c_str()))
    throw std::invalid_argument("CGAL cannot read the image " + path);
  const _image* raw = im.image();
  if (raw->vdim != 1 || raw->wdim != 1 || raw->wordKind != WK_FIXED || raw->sign != SGN_UNSIGNED)
    throw std::invalid_argument(
      path + ": labels must be 8-bit unsigned integers (one component per voxel)");
  LabelImage image;
  image.Dimensions = { int(raw->xdim), int(raw->ydim), int(raw->zdim) };
  image.Spacing = { raw->vx, raw->vy, raw->vz };
  image.Origin = { raw->tx, raw->ty, raw->tz };
  const auto* data = static_cast<const std::uint8_t*>(raw->data);
  image.Labels.assign(data, data + std::size_t(raw->xdim) * raw->ydim * raw->zdim);
  return image;
}
}
