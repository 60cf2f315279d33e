#include "LabelImageMesher.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_3/generate_label_weights.h>
#include <CGAL/Mesh_3/initialize_triangulation_from_labeled_image.h>
#include <CGAL/Mesh_3/polylines_to_protect.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_constant_domain_field_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/lloyd_optimize_mesh_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/odt_optimize_mesh_3.h>
#include <CGAL/perturb_mesh_3.h>
#include <CGAL/refine_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <unordered_map>

namespace pamtk::meshing
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Mesh_domain_with_polyline_features_3<CGAL::Labeled_mesh_domain_3<K>>;
using SizeField = CGAL::Mesh_constant_domain_field_3<K, Domain::Index>;
namespace params = CGAL::parameters;

/// A facet criterion per surface patch: the smaller of the two labels' values where given, else
/// the default (label 0, the background, has none).
class PatchField
{
public:
  PatchField(const Domain& domain, const std::map<int, double>& values, double fallback)
    : DomainPtr(&domain)
    , Values(values)
    , Fallback(fallback)
  {
  }
  template <class Point>
  K::FT operator()(const Point&, int, const Domain::Index& index) const
  {
    const Domain::Surface_patch_index* patch = boost::get<Domain::Surface_patch_index>(&index);
    if (!patch)
      return this->Fallback;
    double value = this->Fallback;
    bool found = false;
    for (int label : { patch->first, patch->second })
    {
      auto it = this->Values.find(label);
      if (it != this->Values.end())
      {
        value = found ? std::min(value, it->second) : it->second;
        found = true;
      }
    }
    return value;
  }

private:
  const Domain* DomainPtr;
  std::map<int, double> Values;
  double Fallback;
};

/// The image as CGAL's Image_3 (8-bit unsigned labels, translated to the origin).
CGAL::Image_3 ToCGAL(const LabelImage& image)
{
  _image* im = _createImage(std::size_t(image.Dimensions[0]), std::size_t(image.Dimensions[1]),
    std::size_t(image.Dimensions[2]), 1, image.Spacing[0], image.Spacing[1], image.Spacing[2], 1,
    WK_FIXED, SGN_UNSIGNED);
  if (!im)
    throw std::runtime_error("CGAL could not allocate the image");
  std::memcpy(im->data, image.Labels.data(), image.Labels.size());
  im->tx = float(image.Origin[0]);
  im->ty = float(image.Origin[1]);
  im->tz = float(image.Origin[2]);
  return CGAL::Image_3(im);
}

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
  if (!(options.LabelWeightSigma >= 0.0) || !std::isfinite(options.LabelWeightSigma))
    throw std::invalid_argument("the label weight sigma must be >= 0 (0: no weights)");
  if (!(options.FacetAngle > 0.0 && options.FacetAngle <= 30.0))
    throw std::invalid_argument(
      "the facet angle must be in (0, 30] degrees (Mesh_3 may not terminate above 30)");
  if (!(options.CellRadiusEdgeRatio >= 2.0))
    throw std::invalid_argument(
      "the cell radius-edge ratio must be >= 2 (Mesh_3 may not terminate below 2)");
}

/// The mesher for one concurrency mode (CGAL::Sequential_tag or CGAL::Parallel_tag).
template <class Concurrency>
TetMesh Mesh(const LabelImage& image, const MesherOptions& options, const std::set<int>& labels,
  const Progress& report)
{
  using Tr = typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, Concurrency>::type;
  using C3t3 =
    CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;

  const double h = std::max({ image.Spacing[0], image.Spacing[1], image.Spacing[2] });
  const double facetSize = options.FacetSize > 0.0 ? options.FacetSize : 4.0 * h;
  const double facetDistance = options.FacetDistance > 0.0 ? options.FacetDistance : 1.0 * h;
  const double cellSize = options.DefaultCellSize > 0.0 ? options.DefaultCellSize : 8.0 * h;
  const double edgeSize = options.FeatureEdgeSize > 0.0 ? options.FeatureEdgeSize : facetSize;

  CGAL::get_default_random() = CGAL::Random(options.Seed);
  CGAL::Random random(options.Seed);
  const CGAL::Image_3 cgalImage = ToCGAL(image);
  report(0.0, "domain");
  CGAL::Image_3 weights;
  if (options.LabelWeightSigma > 0.0)
    weights = CGAL::Mesh_3::generate_label_weights(cgalImage, float(options.LabelWeightSigma));
  Domain domain = options.LabelWeightSigma > 0.0
    ? Domain::create_labeled_image_mesh_domain(cgalImage, params::weights = weights,
        params::relative_error_bound = 1e-6 * h, params::p_rng = &random)
    : Domain::create_labeled_image_mesh_domain(
        cgalImage, params::relative_error_bound = 1e-6 * h, params::p_rng = &random);
  if (options.ProtectBoxEdges)
  {
    std::vector<std::vector<K::Point_3>> lines;
    CGAL::polylines_to_protect<K::Point_3, unsigned char>(cgalImage, lines);
    domain.add_features(lines.begin(), lines.end());
  }

  SizeField sizes(cellSize);
  for (const auto& [label, size] : options.CellSizes)
    if (labels.count(label))
      sizes.set_size(size, 3, domain.index_from_subdomain_index(label));
  const PatchField facetSizes(domain, options.FacetSizes, facetSize);
  const PatchField facetDistances(domain, options.FacetDistances, facetDistance);
  const Criteria criteria(params::edge_size = edgeSize, params::facet_angle = options.FacetAngle,
    params::facet_size = facetSizes, params::facet_distance = facetDistances,
    params::cell_radius_edge_ratio = options.CellRadiusEdgeRatio, params::cell_size = sizes);

  C3t3 c3t3;
  report(0.05, "initialization");
  if (options.InitializeFromImage)
    initialize_triangulation_from_labeled_image(
      c3t3, domain, cgalImage, criteria, static_cast<unsigned char>(0), options.ProtectBoxEdges);
  else if (options.ProtectBoxEdges)
    CGAL::Mesh_3::internal::init_c3t3_with_features(c3t3, domain, criteria);
  report(0.1, "refinement");
  CGAL::refine_mesh_3(c3t3, domain, criteria, params::no_perturb(), params::no_exude());
  const double limit = std::max(0.0, options.OptimizerTimeLimit);
  if (options.Odt)
  {
    report(0.5, "ODT");
    CGAL::odt_optimize_mesh_3(c3t3, domain, params::time_limit = limit);
  }
  if (options.Lloyd)
  {
    report(0.6, "Lloyd");
    CGAL::lloyd_optimize_mesh_3(c3t3, domain, params::time_limit = limit);
  }
  if (options.Perturb)
  {
    report(0.7, "perturb");
    CGAL::perturb_mesh_3(
      c3t3, domain, params::time_limit = limit, params::sliver_bound = options.SliverBound);
  }
  if (options.Exude)
  {
    report(0.85, "exude");
    CGAL::exude_mesh_3(
      c3t3, params::time_limit = limit, params::sliver_bound = options.SliverBound);
  }

  // The tets in the complex, their vertices numbered in order of first use (no isolated points).
  report(0.95, "output");
  TetMesh mesh;
  std::unordered_map<typename Tr::Vertex_handle, int> index;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
  {
    std::array<int, 4> tet;
    for (int i = 0; i < 4; ++i)
    {
      const typename Tr::Vertex_handle v = c->vertex(i);
      auto [it, added] = index.emplace(v, int(mesh.Points.size()));
      if (added)
      {
        const auto p = c3t3.triangulation().point(v);
        mesh.Points.push_back(
          { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) });
      }
      tet[i] = it->second;
    }
    mesh.Tets.push_back(tet);
    mesh.Materials.push_back(int(c3t3.subdomain_index(c)));
    if (TetVolume(mesh, mesh.Tets.size() - 1) < 0.0)
      std::swap(mesh.Tets.back()[2], mesh.Tets.back()[3]);
  }
  report(1.0, "done");
  return mesh;
}
}

TetMesh MeshLabelImage(const LabelImage& image, const MesherOptions& options, Progress progress)
{
  std::set<int> labels;
  Validate(image, options, labels);
  const Progress report = [&](double f, const char* stage)
  {
    if (progress)
      progress(f, stage);
  };
  if (options.Parallel)
    return Mesh<CGAL::Parallel_tag>(image, options, labels, report);
  return Mesh<CGAL::Sequential_tag>(image, options, labels, report);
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

double TetVolume(const TetMesh& mesh, std::size_t t)
{
  const auto& a = mesh.Points[mesh.Tets[t][0]];
  const auto& b = mesh.Points[mesh.Tets[t][1]];
  const auto& c = mesh.Points[mesh.Tets[t][2]];
  const auto& d = mesh.Points[mesh.Tets[t][3]];
  double u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i)
  {
    u[i] = b[i] - a[i];
    v[i] = c[i] - a[i];
    w[i] = d[i] - a[i];
  }
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
           u[2] * (v[0] * w[1] - v[1] * w[0])) /
    6.0;
}

std::array<double, 2> TetDihedralRange(const TetMesh& mesh, std::size_t t)
{
  // The dihedral angle at edge (i, j) is pi minus the angle between the outward normals of the
  // two faces containing the edge, i.e. the faces opposite the other two vertices k, l.
  std::array<std::array<double, 3>, 4> p;
  for (int i = 0; i < 4; ++i)
    p[i] = mesh.Points[mesh.Tets[t][i]];
  auto normal = [&](int opposite)
  {
    // The outward normal of the face opposite vertex `opposite`.
    int f[3], m = 0;
    for (int i = 0; i < 4; ++i)
      if (i != opposite)
        f[m++] = i;
    double u[3], v[3], n[3];
    for (int i = 0; i < 3; ++i)
    {
      u[i] = p[f[1]][i] - p[f[0]][i];
      v[i] = p[f[2]][i] - p[f[0]][i];
    }
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    double toOpposite = 0.0;
    for (int i = 0; i < 3; ++i)
      toOpposite += n[i] * (p[opposite][i] - p[f[0]][i]);
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double s = (toOpposite > 0.0 ? -1.0 : 1.0) / (len > 0.0 ? len : 1.0);
    return std::array<double, 3>{ n[0] * s, n[1] * s, n[2] * s };
  };
  std::array<std::array<double, 3>, 4> n;
  for (int i = 0; i < 4; ++i)
    n[i] = normal(i);
  double lo = 180.0, hi = 0.0;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l)
    {
      const double c =
        std::clamp(n[k][0] * n[l][0] + n[k][1] * n[l][1] + n[k][2] * n[l][2], -1.0, 1.0);
      const double angle = 180.0 - std::acos(c) * 180.0 / M_PI;
      lo = std::min(lo, angle);
      hi = std::max(hi, angle);
    }
  return { lo, hi };
}
}
