// CGAL's label weights (through ITK), in one translation unit: see LabelImageMesherImpl.h.
#include <CGAL/Image_3.h>
#include <CGAL/Mesh_3/generate_label_weights.h>

namespace pamtk::meshing::detail
{
CGAL::Image_3 LabelWeights(const CGAL::Image_3& image, float sigma)
{
  return CGAL::Mesh_3::generate_label_weights(image, sigma);
}
}
