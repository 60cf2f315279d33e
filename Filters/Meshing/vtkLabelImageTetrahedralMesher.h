/**
 * @class   vtkLabelImageTetrahedralMesher
 * @brief   multi-material tetrahedral mesh of a labeled image by CGAL Mesh_3 (Sect. 9.3.1)
 *
 * Input 0: a vtkImageData of integer labels 0..255 (the active point scalars, or the point array
 * LabelArrayName), label 0 the background; voxel centres at the image points. Geometry in
 * image units (pamtk: mm). Input 1 (optional): a vtkTable of per-material sizes, integer
 * column `Label`, numeric column `CellSize` (the paper: small for vessels, large for fat and
 * muscle) and optional numeric columns `FacetSize` and `FacetDistance` (the surfaces bounding a
 * label; an interface takes the smaller of its two labels' values; a value <= 0 in a row means
 * the global one): fine surfaces for thin vessels without refining the whole body. When the
 * table is given, every label of the image must have a row.
 *
 * The mesh is CGAL's Mesh_3 of the labeled-image domain (Labeled_mesh_domain_3), its
 * triangulation first seeded on every connected component of every label
 * (initialize_triangulation_from_labeled_image; Seeding) so that small parts are not
 * missed, refined to the criteria FacetAngle [deg], FacetSize, FacetDistance,
 * CellRadiusEdgeRatio and the cell size (per label, else DefaultCellSize), then improved by the
 * optimizers switched on: ODT, Lloyd, perturb, exude (perturb and exude aiming at a minimum
 * dihedral angle of SliverBound degrees; each unbounded in time by default, or at most
 * OptimizerTimeLimit seconds when that is > 0, which makes the mesh depend on the machine's
 * speed), then by pamtk's sliver removal (Improve, TetImprovement.h): edge removals, 2-3 flips,
 * smoothing of vertices inside one material, edge splits, and, where the surface bends by at
 * most MaximumSurfaceBend, vertex slides along a surface or a feature curve (keeping every
 * material's volume exactly) and surface edge flips, and splits of the surface edge under a tet
 * filling a fold, on every tet whose min(smallest dihedral angle, 180 deg - largest) is under
 * ImprovementAngle, then on the neighbourhoods of those left up to 10 deg more. Measured on the
 * reference body at the paper's density (3.3M tets, parallel, six runs, Benchmarks/README.md):
 * the smallest dihedral angle 0.03 -> 9.8-12.3 deg (at least 10 in five runs), the largest
 * about 180 -> 165.0-166.2 deg (at most 165 in three), tets under 15 deg 4.0% -> 0.001%, for
 * +37-46% of Mesh_3's time;
 * the materials' volumes unchanged to 0.01%. The output's field data `TetsUnderTarget` holds
 * the count before and after (2 components). Sizes <= 0 mean
 * the defaults: FacetSize 4 h, FacetDistance 1 h, DefaultCellSize 8 h with h the largest voxel
 * spacing.
 *
 * Small components: a segmented anatomy has many parts of a few voxels (ICRP 110's adult male
 * has 34,727 face-connected components, 30,362 of them under 8 voxels: fragments of its
 * one-voxel skin and thin cortical bone), and Mesh_3 seeds and meshes every one, which costs
 * more than the body itself. MinimumComponentSize n > 1 first relabels every component (voxels
 * of one label touching through faces, edges or corners: 2,899 in the adult male) of fewer than
 * n voxels with the label it shares most faces with (counting faces with components that
 * stay; repeated until none is small; LabelComponents.h), and reports AbsorbedComponents and
 * AbsorbedVoxels in the output's field data. This changes the labels: choose n below the
 * smallest structure that matters.
 *
 * Local refinement: AddRefinementSphere(x, y, z, radius, size) caps the facet size at `size`
 * within `radius` of the centre (e.g. at electrode sites, so that vtkSurfaceLayerExtrusion's
 * patch of whole skin faces matches its disc's area pi r^2 on a coarse body mesh).
 *
 * Options: LabelWeightSigma > 0 builds the domain on CGAL's label weights
 * (Mesh_3::generate_label_weights, a Gaussian of that standard deviation in image units on each
 * label's indicator, Stalling et al. 1998) for smooth instead of staircase surfaces;
 * ProtectBoxEdges protects the lines where labels meet the image box as 1D features
 * (CGAL::polylines_to_protect) sampled at FeatureEdgeSize (<= 0: FacetSize), so that labels cut
 * by the box keep their edges (measured: two labels filling a 24^3 box, each exactly half of the
 * box with protection, 3.5% short without).
 *
 * By default meshing is sequential with CGAL's random generator seeded by Seed and no time
 * limit: the same input and settings give the same mesh on any machine, loaded or not. Parallel
 * uses CGAL's TBB mode on all cores: faster, not reproducible, and without Mesh_3's exuder:
 * CGAL 5.5's parallel exuder was measured not ending (more than 4 and 10 min where it ends in
 * 3.5 s, its time limit not stopping it), and Improve takes the slivers instead (the same
 * quality in the same time, measured at the paper's density). Parallel with Exude on and Improve
 * off warns that the mesh keeps Mesh_3's slivers.
 *
 * Output: vtkUnstructuredGrid of positively oriented tetrahedra, cell data `Material` (the
 * label), no isolated points; the input's field data (e.g. `TissueNames`) passed on.
 *
 * Bad input (an empty image, only background, one label everywhere, non-integer scalars, labels
 * outside 0..255, a label missing from the size table, a non-positive size, criteria Mesh_3 cannot
 * meet) gives an error naming it, and RequestData returns 0.
 *
 * @sa vtkReferenceBodySource vtkSurfaceLayerExtrusion
 */
#ifndef vtkLabelImageTetrahedralMesher_h
#define vtkLabelImageTetrahedralMesher_h

#include "pamtkFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <vector>

class vtkImageData;
class vtkTable;
namespace pamtk
{
namespace meshing
{
struct LabelImage;
struct MesherOptions;
}
}

class PAMTKFILTERS_EXPORT vtkLabelImageTetrahedralMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkLabelImageTetrahedralMesher* New();
  vtkTypeMacro(vtkLabelImageTetrahedralMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The label array (point data); null or empty: the active scalars. */
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /** Mesh_3 criteria (see the class description). Defaults 30 deg, 0, 0, 3, 0. */
  vtkSetClampMacro(FacetAngle, double, 1.0, 30.0);
  vtkGetMacro(FacetAngle, double);
  vtkSetMacro(FacetSize, double);
  vtkGetMacro(FacetSize, double);
  vtkSetMacro(FacetDistance, double);
  vtkGetMacro(FacetDistance, double);
  vtkSetClampMacro(CellRadiusEdgeRatio, double, 2.0, 100.0);
  vtkGetMacro(CellRadiusEdgeRatio, double);
  vtkSetMacro(DefaultCellSize, double);
  vtkGetMacro(DefaultCellSize, double);
  ///@}

  ///@{
  /** Facet size at most `size` within `radius` of (x, y, z) (image units); spheres add up. */
  void AddRefinementSphere(double x, double y, double z, double radius, double size);
  void RemoveAllRefinementSpheres();
  int GetNumberOfRefinementSpheres() const { return int(this->RefinementSpheres.size() / 5); }
  ///@}

  ///@{
  /**
   * The initial points of the refinement: SEED_FROM_DOMAIN (random rays from the domain's
   * centre, make_mesh_3's default; small parts may be missed), SEED_FACE_COMPONENTS (default:
   * points on every face-connected component of every label, CGAL's
   * initialize_triangulation_from_labeled_image) or SEED_COMPONENTS (points on every component
   * connected through faces, edges or corners: the same parts, without seeding each diagonal
   * fragment of a one-voxel layer on its own).
   */
  enum SeedingModes
  {
    SEED_FROM_DOMAIN = 0,
    SEED_FACE_COMPONENTS = 1,
    SEED_COMPONENTS = 2
  };
  vtkSetClampMacro(Seeding, int, SEED_FROM_DOMAIN, SEED_COMPONENTS);
  vtkGetMacro(Seeding, int);
  void SetSeedingToFromDomain() { this->SetSeeding(SEED_FROM_DOMAIN); }
  void SetSeedingToFaceComponents() { this->SetSeeding(SEED_FACE_COMPONENTS); }
  void SetSeedingToComponents() { this->SetSeeding(SEED_COMPONENTS); }
  ///@}

  ///@{
  /**
   * Connected components (face neighbours, of any label, background included) of fewer voxels
   * than this take the label they share most faces with before meshing (see the class
   * description). Default 0: off.
   */
  vtkSetClampMacro(MinimumComponentSize, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MinimumComponentSize, vtkIdType);
  ///@}

  ///@{
  /**
   * Optimizers. Defaults: ODT off, Lloyd off, perturb on, exude on (sequential only: with
   * Parallel the exuder is not run, see the class description).
   */
  vtkSetMacro(Odt, bool);
  vtkGetMacro(Odt, bool);
  vtkBooleanMacro(Odt, bool);
  vtkSetMacro(Lloyd, bool);
  vtkGetMacro(Lloyd, bool);
  vtkBooleanMacro(Lloyd, bool);
  vtkSetMacro(Perturb, bool);
  vtkGetMacro(Perturb, bool);
  vtkBooleanMacro(Perturb, bool);
  vtkSetMacro(Exude, bool);
  vtkGetMacro(Exude, bool);
  vtkBooleanMacro(Exude, bool);
  /**
   * Seconds per optimizer. 0 (default): no limit, the optimizers stop on their own criteria and
   * the same Seed gives the same mesh on any machine. A limit > 0 stops them by the wall clock:
   * faster on big meshes, but the mesh then depends on the machine's speed and load. With
   * Parallel, 0 is a cap of 10 x the refinement's time (at least 60 s).
   */
  vtkSetClampMacro(OptimizerTimeLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OptimizerTimeLimit, double);
  /** Minimum dihedral angle [deg] perturb and exude aim at. Default 12. */
  vtkSetClampMacro(SliverBound, double, 0.0, 60.0);
  vtkGetMacro(SliverBound, double);
  ///@}

  ///@{
  /**
   * Sliver removal after Mesh_3 (on by default; see the class description): the tets whose
   * min(smallest dihedral angle, 180 deg - largest) is under ImprovementAngle [deg] (default 15)
   * are flipped, split or their free vertices moved; where the surface bends by at most
   * MaximumSurfaceBend [deg] (default 20; 0 keeps every interface exactly) vertices on one
   * surface or feature curve slide along it and surface edges are flipped.
   */
  vtkSetMacro(Improve, bool);
  vtkGetMacro(Improve, bool);
  vtkBooleanMacro(Improve, bool);
  vtkSetClampMacro(ImprovementAngle, double, 1.0, 60.0);
  vtkGetMacro(ImprovementAngle, double);
  vtkSetClampMacro(MaximumSurfaceBend, double, 0.0, 90.0);
  vtkGetMacro(MaximumSurfaceBend, double);
  ///@}

  ///@{
  /** Label weights: the Gaussian's standard deviation [image units]; 0 (default): off. */
  vtkSetClampMacro(LabelWeightSigma, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LabelWeightSigma, double);
  ///@}

  ///@{
  /** Protect the lines where labels meet the image box. Default off. */
  vtkSetMacro(ProtectBoxEdges, bool);
  vtkGetMacro(ProtectBoxEdges, bool);
  vtkBooleanMacro(ProtectBoxEdges, bool);
  /** The protected lines' sampling; <= 0 (default): FacetSize. */
  vtkSetMacro(FeatureEdgeSize, double);
  vtkGetMacro(FeatureEdgeSize, double);
  ///@}

  ///@{
  /** Seed of CGAL's random generator. Default 0. */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  /** CGAL's parallel (TBB) meshing; default off (sequential, reproducible). */
  vtkSetMacro(Parallel, bool);
  vtkGetMacro(Parallel, bool);
  vtkBooleanMacro(Parallel, bool);
  ///@}

protected:
  vtkLabelImageTetrahedralMesher();
  ~vtkLabelImageTetrahedralMesher() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* LabelArrayName = nullptr;
  double FacetAngle = 30.0;
  double FacetSize = 0.0;
  double FacetDistance = 0.0;
  double CellRadiusEdgeRatio = 3.0;
  double DefaultCellSize = 0.0;
  int Seeding = SEED_FACE_COMPONENTS;
  vtkIdType MinimumComponentSize = 0;
  bool Odt = false;
  bool Lloyd = false;
  bool Perturb = true;
  bool Exude = true;
  double OptimizerTimeLimit = 0.0;
  double SliverBound = 12.0;
  bool Improve = true;
  double ImprovementAngle = 15.0;
  double MaximumSurfaceBend = 20.0;
  double LabelWeightSigma = 0.0;
  bool ProtectBoxEdges = false;
  double FeatureEdgeSize = 0.0;
  unsigned int Seed = 0;
  bool Parallel = false;
  std::vector<double> RefinementSpheres; // x, y, z, radius, size per sphere

  // The steps of RequestData: the core's options from the filter's, and the per-label sizes of
  // input 1 (false, with an error, for a bad table or a label without a row).
  pamtk::meshing::MesherOptions Options(
    vtkImageData* input, const pamtk::meshing::LabelImage& image);
  bool ReadSizeTable(vtkTable* sizes, const pamtk::meshing::LabelImage& image,
    pamtk::meshing::MesherOptions& options);

private:
  vtkLabelImageTetrahedralMesher(const vtkLabelImageTetrahedralMesher&) = delete;
  void operator=(const vtkLabelImageTetrahedralMesher&) = delete;
};

#endif
