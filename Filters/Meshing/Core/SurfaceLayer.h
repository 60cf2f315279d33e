// Prism layers on the outer boundary of a tetrahedral mesh, each prism split into 3 tetrahedra
// conformally (the paper's skin and electrode layers): plain C++, no VTK types.
//
// Each boundary vertex is extruded along a robust outward normal (the angle-weighted mean of
// its faces' normals, corrected so that it sees every one of them); a non-manifold boundary
// vertex (two sheets of surface touching at it) is extruded once per sheet. A prism over the
// base triangle with vertex ids s0 < s1 < s2 and extruded copies s0', s1', s2' becomes
// (s0, s1, s2, s2'), (s0, s1', s1, s2'), (s0, s0', s1', s2') (Dompierre et al. 1999,
// "How to subdivide pyramids, prisms and hexahedra into tetrahedra"): the diagonal of every
// side quad joins its smaller id to the larger one's copy, so neighbouring prisms agree.
// Where a prism would invert (thickness against concave curvature), the thickness of its
// vertices is reduced until every tetrahedron is positive; where the surface folds so that no
// direction sees all of a vertex's faces, that vertex is not extruded (the layer pinches).
#ifndef pamtk_SurfaceLayer_h
#define pamtk_SurfaceLayer_h

#include "LabelImageMesher.h" // TetMesh

#include <functional>
#include <vector>

namespace pamtk::meshing
{
struct Layer
{
  double Thickness = 1.0; ///< [mesh units]
  int Material = 0;       ///< the Material of its tetrahedra
};

struct LayerOptions
{
  std::vector<Layer> Layers; ///< from the surface outwards
  /// The boundary faces to extrude (outward triangles of input point ids, e.g. an electrode's
  /// patch); empty: the whole outer boundary.
  std::vector<std::array<int, 3>> Faces;
  /// Orientation check: a tet is inverted when its volume is below this fraction of
  /// (thickness x base area) / 3.
  double InversionTolerance = 1e-3;
  int MaximumClampIterations = 30;
  /// Quality improvement of the layer tets (ImproveLayerQuality): sweeps over the extruded
  /// vertices (0: none) and the score [deg] below which a vertex's tets count as poor:
  /// min(dihedral quality, 50 / radius ratio), so 5 means a smallest dihedral angle of 5 deg
  /// and a radius ratio of 10 (a prism of thickness t on a base of size L cannot beat about
  /// atan(t / L): 5 deg for 1.5 mm skin on 16 mm facets).
  int QualitySweeps = 5;
  double QualityTarget = 5.0;
  /// The split of each prism chosen for quality (SplitLayerPrisms in SurfaceLayer.cxx): per
  /// extruded vertex, the diagonals of its side quads all turned towards it or away from it
  /// where that raises the worst of its prisms' tets. Off: Dompierre's rule by vertex ids.
  bool ChooseSplits = true;
};

struct LayerResult
{
  TetMesh Mesh;                   ///< the input tets first, then the layers' (3 per prism)
  std::vector<int> LayerOfTet;    ///< -1 for input tets, else the layer index
  std::vector<int> BaseFaceOfTet; ///< -1 for input tets, else the boundary face it stands on
  /// The outer boundary (the base of the first layer): triangles of input point ids, outward.
  std::vector<std::array<int, 3>> BoundaryFaces;
  int NonManifoldVertices = 0; ///< boundary vertices extruded more than once
  int InvertedBeforeClamp = 0; ///< layer tets that would have been inverted at full thickness
  int ClampedVertices = 0;     ///< extruded vertices whose thickness was reduced
  /// Vertices where the surface folds (no direction sees all their faces): not extruded, the
  /// layer pinches to zero thickness there.
  int CollapsedVertices = 0;
  double SmallestThicknessFraction = 1.0;
  int InputPoints = 0;          ///< the input mesh's points come first, then the extruded ones
  std::vector<int> BaseOfPoint; ///< for each extruded point, the point it was extruded from
  /// Quality improvement: the smallest dihedral angle of the layer tets [deg] before and after,
  /// and the extruded vertices it moved.
  double SmallestLayerDihedralBefore = 0.0;
  double SmallestLayerDihedralAfter = 0.0;
  int ImprovedVertices = 0;
  int ResplitPrisms = 0; ///< extruded vertices whose prisms' split ChooseSplits changed
};

/// Throws std::invalid_argument for an empty mesh, no layers, a non-positive or non-finite
/// thickness, or std::runtime_error naming a place when some tet stays inverted.
LayerResult ExtrudeBoundaryLayers(const TetMesh& mesh, const LayerOptions& options);

/// The improvement step for the layer tets (the paper's mesh cosmetics): a pattern search
/// that shifts the extruded vertices of poor tets parallel to the surface (at most 0.3 x their
/// height above the point below them, towards their neighbours' mean extrusion direction or
/// along the tangent axes and their diagonals, 0.05 to 0.3 x the height), each shift corrected
/// along the extrusion direction so that the volume of the vertex's tets (affine in its
/// position) stays the same; a move is kept only when it raises the worst score of the
/// vertex's tets (min(dihedral quality, 50 / radius ratio), as the splits are chosen) and
/// leaves every one of them positive. The layer keeps its volume; the input mesh's vertices never
/// move. Run by ExtrudeBoundaryLayers for options.QualitySweeps sweeps.
void ImproveLayerQuality(LayerResult& result, const LayerOptions& options);

/// The boundary faces of a tet mesh (faces of exactly one tet), oriented outwards.
std::vector<std::array<int, 3>> OuterBoundary(const TetMesh& mesh);

/// An electrode patch: the boundary faces whose centroid lies within `radius` of the point of
/// the boundary nearest to `centre`. Throws std::invalid_argument when the centre is farther
/// than `radius` from the boundary (off the surface) or no face is selected.
std::vector<std::array<int, 3>> SelectPatch(const TetMesh& mesh,
  const std::vector<std::array<int, 3>>& boundary, const std::array<double, 3>& centre,
  double radius);

/// An electrode patch given by a polygon on the skin (vertices in order, e.g. picked on the
/// surface): the boundary faces facing the polygon's side whose centroid projects, along the
/// polygon's normal (Newell's), inside the polygon and lies within the polygon's size of its
/// plane, the part connected to the face nearest the polygon's centroid. Throws
/// std::invalid_argument for fewer than 3 points, a degenerate polygon, a polygon farther than
/// its size from the surface (off the surface) or no face selected.
std::vector<std::array<int, 3>> SelectPolygonPatch(const TetMesh& mesh,
  const std::vector<std::array<int, 3>>& boundary,
  const std::vector<std::array<double, 3>>& polygon);

/// The area of triangles of mesh points.
double TriangleArea(const TetMesh& mesh, const std::array<int, 3>& face);

/// The labels of the skin layer and the electrode gel and metal. Given ones (>= 0) are kept;
/// -1 takes the defaults: the layer one past the mesh's largest label, the gel and metal the
/// first labels past both the mesh's and the layer's (so that a layer label inside the mesh's
/// range, e.g. a phantom's own skin label, does not hand its neighbours' labels to the gel).
/// With electrodes, a gel or metal label that a tet has, that is the layer's or the other's
/// throws std::invalid_argument naming it.
struct LayerLabels
{
  int Layer = 0, Gel = 0, Metal = 0;
};
LayerLabels ChooseLayerLabels(
  const std::vector<int>& materials, int layer, int gel, int metal, bool electrodes);

/// One electrode on the skin: a disc (Centre, Radius: SelectPatch) or a polygon
/// (SelectPolygonPatch).
struct ElectrodeSite
{
  std::array<double, 3> Centre{ 0.0, 0.0, 0.0 };
  double Radius = 0.0;
  std::vector<std::array<double, 3>> Polygon; ///< non-empty: a polygon site
};

struct ElectrodeOptions
{
  double GelThickness = 0.0, MetalThickness = 0.0; ///< a zero thickness: no such layer
  int GelMaterial = 0, MetalMaterial = 0;
  int QualitySweeps = 5;
  double QualityTarget = 5.0;
  bool ChooseSplits = true; ///< as LayerOptions::ChooseSplits
};

/// The electrodes of the paper's model on a skinned mesh (`skin`, ExtrudeBoundaryLayers'
/// result): each site's patch of the outer surface, then the gel and metal extruded on it, in
/// the order of the sites. The new tets are appended to skin.Mesh with LayerOfTet
/// firstLayer + their layer; electrodeOfTet (one per tet of skin.Mesh, -1 for others) and the
/// patches' areas are filled. Throws std::invalid_argument for sites that touch (share a
/// vertex), no gel or metal thickness, or a site's own error; `progress(e, n)` after each.
void ExtrudeElectrodes(LayerResult& skin, const std::vector<ElectrodeSite>& sites,
  const ElectrodeOptions& options, int firstLayer, std::vector<int>& electrodeOfTet,
  std::vector<double>& areas, const std::function<void(std::size_t, std::size_t)>& progress = {});
}

#endif
