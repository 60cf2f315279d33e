// Connected components of a labeled image and the absorption of small ones into their
// neighbours: the clean-up a segmented anatomy needs before Mesh_3 (ICRP 110's phantoms have
// tens of thousands of components of a few voxels, each of which Mesh_3 would seed and mesh).
// Plain C++, no VTK types.
#ifndef pamtk_LabelComponents_h
#define pamtk_LabelComponents_h

#include "LabelImageMesher.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pamtk::meshing
{
/// The connected components of equal label, background included, voxels connected through
/// faces, edges and corners (26 neighbours): a one-voxel skin or cortex cut by thick slices
/// touches the next slice only along edges, and is still one structure.
struct LabelComponentMap
{
  std::vector<std::int32_t> Component; ///< per voxel, 0 .. Sizes.size() - 1
  std::vector<std::int64_t> Sizes;     ///< voxels per component
  std::vector<std::uint8_t> Labels;    ///< the label of each component
};
LabelComponentMap FindLabelComponents(const LabelImage& image);

/// A seed per connected component of the image (voxels of one label
/// touching through faces, edges or corners): its deepest voxel, the one farthest (in face
/// steps within its label) from any other label or the image's box, and that depth in voxels.
struct ComponentSeed
{
  std::array<double, 3> Point;
  int Depth = -1;
  double Extent = 0.0; ///< the diagonal of the component's bounding box
};
std::vector<ComponentSeed> ComponentSeeds(const LabelImage& image);

/// What AbsorbSmallComponents did.
struct AbsorptionReport
{
  std::int64_t Components = 0;          ///< components before (background included)
  std::int64_t AbsorbedComponents = 0;  ///< components relabeled
  std::int64_t AbsorbedVoxels = 0;      ///< voxels whose label changed
  std::int64_t RemainingComponents = 0; ///< components after
  /// Small components left because every component is small (none stays to absorb them).
  std::int64_t SmallComponentsLeft = 0;
  int Passes = 0;
};

/// Relabels every component of fewer than minimumVoxels voxels (of any label,
/// background included) with the label it shares most faces with, counting first only faces
/// with components that stay (so that a cluster of small fragments joins the tissue around it,
/// not one of its fragments), ties to the smaller label. Repeats until no component is small
/// (a component that touches only small ones waits for a later pass). minimumVoxels <= 1 does
/// nothing.
AbsorptionReport AbsorbSmallComponents(LabelImage& image, std::int64_t minimumVoxels);
}

#endif
