// The CGAL Mesh_3 pipeline of MeshLabelImage, one template for both concurrency modes; each
// mode is instantiated in its own translation unit (LabelImageMesherSequential.cxx,
// LabelImageMesherParallel.cxx) so the two heavy compiles run side by side. Private to the core.
#ifndef pamtk_LabelImageMesherImpl_h
#define pamtk_LabelImageMesherImpl_h

#include "LabelComponents.h"
#include "LabelImageMesherModes.h"
#include "MeshQuality.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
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
#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <type_traits>
#include <unordered_map>

namespace pamtk::meshing::detail
{
/// CGAL::Mesh_3::generate_label_weights, compiled in LabelImageWeights.cxx only (CGAL 5.5
/// defines it non-inline in its header: two translation units including it do not link).
CGAL::Image_3 LabelWeights(const CGAL::Image_3& image, float sigma);

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Mesh_domain_with_polyline_features_3<CGAL::Labeled_mesh_domain_3<K>>;
using SizeField = CGAL::Mesh_constant_domain_field_3<K, Domain::Index>;
namespace params = CGAL::parameters;

/// A facet criterion per surface patch: the smaller of the two labels' values where given, else
/// the default (label 0, the background, has none); then at most the size of every refinement
/// sphere containing the point.
class PatchField
{
public:
  PatchField(const std::map<int, double>& values, double fallback,
    const std::vector<MesherOptions::RefinementSphere>& spheres = {})
    : Values(values)
    , Fallback(fallback)
    , Spheres(spheres)
  {
  }
  template <class Point>
  K::FT operator()(const Point& p, int, const Domain::Index& index) const
  {
    double value = this->LabelValue(index);
    for (const auto& sphere : this->Spheres)
    {
      const double dx = p.x() - sphere.Centre[0], dy = p.y() - sphere.Centre[1],
                   dz = p.z() - sphere.Centre[2];
      if (dx * dx + dy * dy + dz * dz <= sphere.Radius * sphere.Radius)
        value = std::min(value, sphere.Size);
    }
    return value;
  }

private:
  double LabelValue(const Domain::Index& index) const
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

  std::map<int, double> Values;
  double Fallback;
  std::vector<MesherOptions::RefinementSphere> Spheres;
};

/// The image as CGAL's Image_3 (8-bit unsigned labels, translated to the origin).
inline CGAL::Image_3 ToCGAL(const LabelImage& image)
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

/// Seeds the triangulation with surface points of every connected component (through faces,
/// edges or corners): from each component's deepest voxel, segments just long enough to leave
/// it ((depth + 1) voxels of the largest spacing, doubled while no label changes on it) in 20
/// random directions, and the label change on
/// each (the domain's bisection) inserted as a surface vertex. Points inside a protecting ball of
/// the features already placed are left out. CGAL's own image initialization does the same per
/// face-connected component, which on ICRP 110's adult male (specks absorbed) means 31,724
/// components and 446,070 initial points, mostly diagonal fragments of the one-voxel skin and
/// cortex.
template <class C3t3>
std::size_t SeedComponents(
  C3t3& c3t3, const Domain& domain, const LabelImage& image, CGAL::Random& random)
{
  using Tr = typename C3t3::Triangulation;
  using Point = typename Tr::Bare_point;
  Tr& tr = c3t3.triangulation();
  auto cwp = tr.geom_traits().construct_weighted_point_3_object();
  std::vector<std::pair<Point, double>> balls; // protecting balls: centre, squared radius
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    if (tr.point(v).weight() > 0.0)
      balls.emplace_back(tr.point(v).point(), tr.point(v).weight());
  const auto intersect = domain.construct_intersection_object();
  std::size_t inserted = 0;
  const double h = std::max({ image.Spacing[0], image.Spacing[1], image.Spacing[2] });
  for (const ComponentSeed& seed : ComponentSeeds(image))
  {
    const Point a(seed.Point[0], seed.Point[1], seed.Point[2]);
    const double r = (seed.Depth + 1) * h;
    // Random directions also for the thinnest components: rays along the voxel lattice put
    // seeds on the lines where the refinement's own bisections land, and Mesh_3 then asserts
    // that a refinement point "is already inserted on surface" (met on ICRP 110's adult male).
    std::vector<K::Vector_3> directions;
    CGAL::Random_points_on_sphere_3<Point> sphere(r, random);
    for (int i = 0; i < 20; ++i, ++sphere)
      directions.push_back(*sphere - CGAL::ORIGIN);
    for (const K::Vector_3& direction : directions)
    {
      // Doubled while the segment stays in the component (a box-like one is deeper in some
      // directions than its depth), up to its bounding box's diagonal.
      auto hit = intersect(K::Segment_3(a, a + direction));
      for (double f = 2.0; std::get<2>(hit) == 0 && f * r < 2.0 * seed.Extent; f *= 2.0)
        hit = intersect(K::Segment_3(a, a + f * direction));
      if (std::get<2>(hit) == 0)
        continue;
      const Point& p = std::get<0>(hit);
      if (std::any_of(balls.begin(), balls.end(),
            [&](const auto& ball) { return CGAL::squared_distance(p, ball.first) < ball.second; }))
        continue;
      const typename Tr::Vertex_handle v = tr.insert(cwp(p));
      if (v == typename Tr::Vertex_handle())
        continue;
      c3t3.set_dimension(v, 2);
      c3t3.set_index(v, std::get<1>(hit));
      ++inserted;
    }
  }
  return inserted;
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
    weights = LabelWeights(cgalImage, float(options.LabelWeightSigma));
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
  const PatchField facetSizes(options.FacetSizes, facetSize, options.RefinementSpheres);
  const PatchField facetDistances(options.FacetDistances, facetDistance);
  const Criteria criteria(params::edge_size = edgeSize, params::facet_angle = options.FacetAngle,
    params::facet_size = facetSizes, params::facet_distance = facetDistances,
    params::cell_radius_edge_ratio = options.CellRadiusEdgeRatio, params::cell_size = sizes);

  C3t3 c3t3;
  report(0.05, "initialization");
  if (options.Seeds == Seeding::FaceComponents)
    initialize_triangulation_from_labeled_image(
      c3t3, domain, cgalImage, criteria, static_cast<unsigned char>(0), options.ProtectBoxEdges);
  else if (options.Seeds == Seeding::Components)
  {
    if (options.ProtectBoxEdges)
      CGAL::Mesh_3::internal::init_c3t3_with_features(c3t3, domain, criteria);
    SeedComponents(c3t3, domain, image, random);
    if (c3t3.triangulation().dimension() != 3) // too few surface points for a 3D start
      CGAL::Mesh_3::internal::init_c3t3(c3t3, domain, criteria, -1);
  }
  else
  {
    // As make_mesh_3 seeds: the protected features, then, if they do not span a 3D
    // triangulation, points the domain finds on its surfaces by shooting random rays.
    if (options.ProtectBoxEdges)
      CGAL::Mesh_3::internal::init_c3t3_with_features(c3t3, domain, criteria);
    if (c3t3.triangulation().dimension() != 3)
      CGAL::Mesh_3::internal::init_c3t3(c3t3, domain, criteria, -1);
  }
  report(0.1, "refinement");
  const auto refinementStart = std::chrono::steady_clock::now();
  CGAL::refine_mesh_3(c3t3, domain, criteria, params::no_perturb(), params::no_exude());
  double limit = std::max(0.0, options.OptimizerTimeLimit);
  // Parallel optimizers are capped (CGAL fixed an infinite loop of parallel Mesh_3 after 5.5, its
  // pull request 9342): in parallel mode no limit means a cap of 10 x the refinement's time, at
  // least 60 s.
  if (std::is_same_v<Concurrency, CGAL::Parallel_tag> && limit == 0.0)
    limit = std::max(60.0,
      10.0 *
        std::chrono::duration<double>(std::chrono::steady_clock::now() - refinementStart).count());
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
  // CGAL 5.5's parallel exuder is not run: it was measured not ending twice at the paper's
  // density (more than 10 min, and more than 4 min past its time limit, in Slivers_exuder where
  // it ends in 3.5 s), and without it pamtk's improvement reaches the same quality in the same
  // time (11.35 - 164.99 deg in 7.8 s; with it 10.37 - 165.79 deg in 6.9 - 12.2 s).
  if (options.Exude && !std::is_same_v<Concurrency, CGAL::Parallel_tag>)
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

#endif
