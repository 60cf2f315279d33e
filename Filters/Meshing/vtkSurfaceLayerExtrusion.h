/**
 * @class   vtkSurfaceLayerExtrusion
 * @brief   a skin layer of prisms on the outer boundary of a tetrahedral mesh (Sect. 9.3.1)
 *
 * Input: a vtkUnstructuredGrid of tetrahedra with cell data `Material` (as
 * vtkLabelImageTetrahedralMesher writes it). The outer boundary (the faces of one tet) is
 * extruded outwards by NumberOfSubLayers layers of Thickness / NumberOfSubLayers each; every
 * prism is split into 3 tetrahedra by the rule that keeps neighbouring prisms conforming:
 * with the base vertices ordered by global id s0 < s1 < s2 and their copies s0', s1', s2',
 * (s0,s1,s2,s2'), (s0,s1',s1,s2'), (s0,s0',s1',s2') (Dompierre et al. 1999). Each boundary
 * vertex moves along a robust outward normal (the angle-weighted mean of its faces', turned
 * until it sees all of them), lengthened so the layer is Thickness thick across its faces; a
 * vertex where two sheets of surface touch (non-manifold) is extruded once per sheet; where a
 * prism would invert (concave spots) the thickness there is reduced until every tet is
 * positive, and where the surface folds so that no direction sees all of a vertex's faces the
 * vertex is not extruded (the layer pinches to zero thickness there; CollapsedVertices). The new
 * tets get material LayerMaterial (default: one above the input's largest) and its name
 * SkinTissueName in field data `TissueNames` when the input has it.
 *
 * Output: the input tets and the layer tets; cell data `Material`, `LayerId` (-1 input, else
 * the sub-layer, from 0 at the body; electrodes NumberOfSubLayers (gel) and + 1 (metal)),
 * `ElectrodeId` (-1: no electrode); field data `ElectrodeArea` (per electrode) and
 * `NonManifoldVertices`, `InvertedBeforeClamp`, `ClampedVertices`, `CollapsedVertices`,
 * `SmallestThicknessFraction`, and the quality step's `SmallestLayerDihedralBefore`,
 * `SmallestLayerDihedralAfter` [deg], `ImprovedVertices` and `ResplitPrisms` (extruded vertices
 * whose prisms' split ChooseSplits changed).
 *
 * Quality (the paper's mesh cosmetics): each prism's split into 3 tets is chosen for its tets'
 * quality (ChooseSplits: per extruded vertex, the diagonals of its side quads turned towards it
 * or away from it where that raises the worst of its prisms' tets, min(dihedral quality,
 * 50 / radius ratio); neighbouring prisms still agree on every diagonal), then (QualitySweeps >
 * 0) the extruded vertices of layer tets scoring under QualityTarget by the same measure (5:
 * a dihedral angle under 5 deg or a radius ratio over 10) are shifted parallel to the surface
 * (at most 0.3 x their height, corrected along the extrusion direction so that the layer's
 * volume stays the same), each move kept only if it raises the worst score of the vertex's
 * tets and leaves every tet positive; the input mesh never moves. A prism of thickness t on a
 * base of size L cannot do much better than atan(t / L). Measured (Benchmarks/README.md,
 * 1.5 mm skin on 5 mm facets, 2 mm voxels): on one sequential mesh the skin's dihedral angles
 * 1.48 - 175.81 deg and radius ratio up to 36 (151 tets over 10) by Dompierre's rule on vertex
 * ids, 5.58 - 161.22 deg and 9.8 (none over 10) with the chosen splits and sweeps; on two
 * parallel meshes 6.84 / 5.35 deg, radius ratio 10.4 / 11.1 (1 / 4 tets over 10).
 *
 * Electrodes as polygons: input 1 (optional), a vtkPolyData whose polygon or polyline cells
 * are electrode outlines on the skin (corners in order, e.g. picked on the surface): each takes
 * the skin faces facing the polygon's side whose centroid projects inside it (along its
 * Newell normal), connected to the face nearest its centre; ElectrodeId after the discs, in
 * cell order. A polygon farther than its size from the skin is an error.
 *
 * Bad input (no tets, other cells, no Material array, a non-positive thickness, a surface that
 * folds so no thickness makes the prisms positive) gives an error and RequestData returns 0.
 *
 * @sa vtkLabelImageTetrahedralMesher
 */
#ifndef vtkSurfaceLayerExtrusion_h
#define vtkSurfaceLayerExtrusion_h

#include "pamtkFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <vector>

class PAMTKFILTERS_EXPORT vtkSurfaceLayerExtrusion : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkSurfaceLayerExtrusion* New();
  vtkTypeMacro(vtkSurfaceLayerExtrusion, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Total thickness of the layer, in mesh units. Default 1.5 (mm of skin). */
  vtkSetMacro(Thickness, double);
  vtkGetMacro(Thickness, double);
  ///@}
  ///@{
  /** Number of prism layers the thickness is split into. Default 1. */
  vtkSetClampMacro(NumberOfSubLayers, int, 1, 100);
  vtkGetMacro(NumberOfSubLayers, int);
  ///@}
  ///@{
  /** Material of the layer's tets; < 0: one above the input's largest. Default -1. */
  vtkSetMacro(LayerMaterial, int);
  vtkGetMacro(LayerMaterial, int);
  ///@}
  ///@{
  /** Name of the layer's tissue in TissueNames. Default "Skin (Dry)" (Gabriel et al. 1996). */
  vtkSetStringMacro(SkinTissueName);
  vtkGetStringMacro(SkinTissueName);
  ///@}

  ///@{
  /** Quality improvement sweeps (0: off; default 5) and the dihedral angle [deg] under which
   * a layer tet is improved (default 5: min(dihedral quality, 50 / radius ratio), so a dihedral
   * angle under 5 deg or a radius ratio over 10). */
  vtkSetClampMacro(QualitySweeps, int, 0, 100);
  vtkGetMacro(QualitySweeps, int);
  vtkSetClampMacro(QualityTarget, double, 0.0, 70.0);
  vtkGetMacro(QualityTarget, double);
  /**
   * The split of each prism into 3 tets chosen for quality (default on): per extruded vertex,
   * the diagonals of its side quads all turned towards it or away from it where that raises
   * the worst tet of its prisms (neighbouring prisms still agree on every diagonal). Off:
   * Dompierre's rule by vertex ids.
   */
  vtkSetMacro(ChooseSplits, bool);
  vtkGetMacro(ChooseSplits, bool);
  vtkBooleanMacro(ChooseSplits, bool);
  ///@}

  ///@{
  /**
   * Electrodes on the skin: a disc of `radius` around the point of the skin nearest to
   * (x, y, z) (e.g. a landmark of vtkReferenceBodySource), made of a gel layer then a metal
   * layer over the skin faces whose centroid lies in the disc. Their tets get ElectrodeId k
   * (in the order added) and the materials ElectrodeGelMaterial, ElectrodeMetalMaterial
   * (default -1: the first two labels past both the input's largest material and the layer's,
   * i.e. the skin's + 1, + 2 when the layer takes a new label; labels a tet of the input has
   * are an error; named "Electrode Gel", "Electrode Metal", which are not in Gabriel's table:
   * give them their own conductivities). Field data `ElectrodeArea` is each
   * electrode's contact area with the skin (the S of I0 / S). A centre farther from the skin
   * than its radius, or two electrodes sharing a vertex, is an error. The patch is whole skin
   * faces: for a contact area close to pi r^2, mesh with facets well below r there
   * (vtkLabelImageTetrahedralMesher::AddRefinementSphere; measured on the 4 mm reference body
   * with 2 mm facets within 2r and label weights: within 1.2% of pi r^2 for r = 10 mm).
   */
  void AddElectrode(double x, double y, double z, double radius);
  void RemoveAllElectrodes();
  int GetNumberOfElectrodes() const { return int(this->Electrodes.size() / 4); }
  vtkSetClampMacro(ElectrodeGelThickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ElectrodeGelThickness, double);
  vtkSetClampMacro(ElectrodeMetalThickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ElectrodeMetalThickness, double);
  vtkSetMacro(ElectrodeGelMaterial, int);
  vtkGetMacro(ElectrodeGelMaterial, int);
  vtkSetMacro(ElectrodeMetalMaterial, int);
  vtkGetMacro(ElectrodeMetalMaterial, int);
  ///@}

  /** Electrode polygons: shorthand for SetInputConnection(1, ...) (see the class description). */
  void SetPolygonsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkSurfaceLayerExtrusion();
  ~vtkSurfaceLayerExtrusion() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Thickness = 1.5;
  int NumberOfSubLayers = 1;
  int LayerMaterial = -1;
  char* SkinTissueName = nullptr;
  int QualitySweeps = 5;
  double QualityTarget = 5.0;
  bool ChooseSplits = true;
  std::vector<double> Electrodes; // x, y, z, radius per electrode
  double ElectrodeGelThickness = 1.0;
  double ElectrodeMetalThickness = 0.5;
  int ElectrodeGelMaterial = -1;
  int ElectrodeMetalMaterial = -1;

private:
  vtkSurfaceLayerExtrusion(const vtkSurfaceLayerExtrusion&) = delete;
  void operator=(const vtkSurfaceLayerExtrusion&) = delete;
};

#endif
