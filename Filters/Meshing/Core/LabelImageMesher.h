// Tetrahedral meshing of a labeled voxel image by CGAL's Mesh_3 (Sect. 9.3.1 of the paper):
// plain C++, no VTK types. Lengths in the image's units (pamtk: mm for images).
#ifndef pamtk_LabelImageMesher_h
#define pamtk_LabelImageMesher_h

#include "ImageGrid.h"
#include "TetImprovement.h"
#include "TetMesh.h"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pamtk::meshing
{
/// A labeled image: Dimensions[0] x [1] x [2] voxels, x fastest; label 0 is the background
/// (outside the mesh). Voxel (i, j, k) is centred at Origin + (i, j, k) * Spacing.
struct LabelImage : pamtk::GridGeometry
{
  std::vector<std::uint8_t> Labels;
};

/// The initial points of Mesh_3's refinement.
enum class Seeding
{
  /// Points the domain finds by random rays from its centre (CGAL::make_mesh_3's default): small
  /// parts away from the rays may be missed.
  Domain,
  /// Points on every face-connected component of every label
  /// (CGAL::Mesh_3::initialize_triangulation_from_labeled_image).
  FaceComponents,
  /// Points on every component connected through faces, edges or corners (pamtk's
  /// SeedComponents): the same parts, without seeding each diagonal fragment of a one-voxel
  /// layer on its own.
  Components
};

/// Mesh_3 criteria and optimizers. Sizes <= 0 take the documented defaults, in multiples of the
/// largest voxel spacing h.
struct MesherOptions
{
  double FacetAngle = 30.0;         ///< lower bound of surface facet angles [deg]
  double FacetSize = 0.0;           ///< upper bound of surface facet radii (default 4 h)
  double FacetDistance = 0.0;       ///< surface approximation error (default 1 h)
  double CellRadiusEdgeRatio = 3.0; ///< upper bound of circumradius / shortest edge
  double DefaultCellSize = 0.0;     ///< upper bound of tetrahedron circumradii (default 8 h)
  std::map<int, double> CellSizes;  ///< per label, overriding DefaultCellSize
  /// Per label, overriding FacetSize and FacetDistance on the surfaces bounding that label (an
  /// interface between two labels takes the smaller of their values): fine surfaces for thin
  /// vessels without refining the whole body.
  std::map<int, double> FacetSizes;
  std::map<int, double> FacetDistances;
  /// Local surface refinement: within Radius of Centre the facet size is at most Size (e.g. at
  /// electrode sites, so that a patch of whole faces matches its disc). Spheres overlap freely.
  struct RefinementSphere
  {
    std::array<double, 3> Centre{ 0.0, 0.0, 0.0 };
    double Radius = 0.0;
    double Size = 0.0;
  };
  std::vector<RefinementSphere> RefinementSpheres;
  /// Label weights (CGAL::Mesh_3::generate_label_weights, Stalling et al. 1998): a Gaussian of
  /// this standard deviation [image units] smooths each label's indicator, so that surfaces are
  /// smooth instead of staircases. 0: off (the plain labeled image).
  double LabelWeightSigma = 0.0;
  /// Protects, as 1D features sampled at FeatureEdgeSize (default FacetSize), the lines where
  /// labels meet the image box (CGAL::polylines_to_protect), for labels cut by the box.
  bool ProtectBoxEdges = false;
  double FeatureEdgeSize = 0.0;
  /// How the triangulation is seeded before refinement (see Seeding).
  Seeding Seeds = Seeding::FaceComponents;
  bool Odt = false;
  bool Lloyd = false;
  bool Perturb = true;
  /// Mesh_3's sliver exuder; sequential mode only: in parallel mode it is not run (CGAL 5.5's
  /// parallel exuder was measured not ending, its time limit not stopping it; Improve takes the
  /// slivers instead, to the same quality in the same time).
  bool Exude = true;
  /// [s] per optimizer; 0 (default): none, so that the optimizers stop on their own criteria
  /// (perturb and exude at SliverBound or when no move improves) and the same Seed gives the
  /// same mesh on any machine. A limit > 0 stops them by the wall clock: the mesh then depends
  /// on the machine's speed and load at that moment. With Parallel, 0 is a cap of 10 x the
  /// refinement's time (at least 60 s).
  double OptimizerTimeLimit = 0.0;
  double SliverBound = 12.0; ///< [deg] perturb and exude stop above this min dihedral
  unsigned Seed = 0;         ///< CGAL's default random: the same seed, the same mesh
  /// Parallel refinement and optimization (CGAL's TBB mode, all cores): faster, but the mesh
  /// depends on thread scheduling, so Seed no longer makes it reproducible. No exuder (Exude).
  bool Parallel = false;
  /// After Mesh_3: pamtk's sliver removal (TetImprovement.h) on the tets whose
  /// min(smallest dihedral, 180 - largest) is under ImprovementAngle [deg]; vertex slides
  /// along surfaces and feature curves and surface edge flips where the surface bends by at most
  /// MaximumSurfaceBend [deg] (0: interfaces kept exactly).
  bool Improve = true;
  double ImprovementAngle = 15.0;
  double MaximumSurfaceBend = 20.0;
};

using TetMesh = pamtk::TetMesh;

/// Meshes every label > 0 (a label without an entry in CellSizes takes DefaultCellSize):
/// initialization, Delaunay refinement, then ODT, Lloyd, perturb, exude as enabled, then the
/// improvement (its figures in *improvement when given). Sequential
/// (the default), the same Seed gives the same mesh. Bad input (no voxels, only background, one
/// label everywhere, a non-positive size or spacing, criteria Mesh_3 cannot meet) throws
/// std::invalid_argument naming it.
using Progress = std::function<void(double fraction, const char* stage)>;
TetMesh MeshLabelImage(const LabelImage& image, const MesherOptions& options,
  Progress progress = {}, ImprovementResult* improvement = nullptr);

/// Reads an image CGAL reads (.inr, .inr.gz and others of its ImageIO) as labels.
LabelImage ReadCGALImage(const std::string& path);
}

#endif
