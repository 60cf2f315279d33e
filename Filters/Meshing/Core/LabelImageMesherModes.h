// The two concurrency modes of MeshLabelImage, each compiled in its own translation unit
// (LabelImageMesherSequential.cxx, LabelImageMesherParallel.cxx). Private to the core.
#ifndef pamtk_LabelImageMesherModes_h
#define pamtk_LabelImageMesherModes_h

#include "LabelImageMesher.h"

#include <set>

namespace pamtk::meshing::detail
{
/// Meshes a validated image (labels: its labels > 0).
TetMesh MeshSequential(const LabelImage& image, const MesherOptions& options,
  const std::set<int>& labels, const Progress& report);
TetMesh MeshParallel(const LabelImage& image, const MesherOptions& options,
  const std::set<int>& labels, const Progress& report);
}

#endif
