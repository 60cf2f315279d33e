// MeshLabelImage's parallel mode (see LabelImageMesherImpl.h).
// Boost.Graph inside CGAL::polylines_to_protect trips GCC 12's -Wmaybe-uninitialized.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "LabelImageMesherImpl.h"

namespace pamtk::meshing::detail
{
TetMesh MeshParallel(const LabelImage& image, const MesherOptions& options,
  const std::set<int>& labels, const Progress& report)
{
  return Mesh<CGAL::Parallel_tag>(image, options, labels, report);
}
}
