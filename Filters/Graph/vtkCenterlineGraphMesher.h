/**
 * @class   vtkCenterlineGraphMesher
 * @brief   the 1D mesh of a vascular graph: uniform nodes on every edge
 *
 * Input: a vascular graph as vtkCenterlineGraphBuilder writes it (one polyline cell per edge,
 * each graph node one point id shared by its edges, a point array of radii named
 * RadiusArrayName). Every edge is resampled with n + 1 equally spaced nodes along its arc
 * length, n the smallest number with spacing L / n <= MaximumSpacing and n + 1 >=
 * MinimumNodesPerEdge (the paper: "mesh nodes are added uniformly on each graph edge"). The
 * graph nodes are kept, shared by their edges, and come first: graph node k (the k-th distinct
 * end point, in increasing input point id) is output point k. Geometry stays in input units.
 *
 * Output: vtkPolyData, one polyline per edge, in the input's cell order and orientation.
 * Point data: every input point array, the radius among them, copied at the graph nodes and
 * interpolated linearly in arc length along the edge elsewhere (so a linearly tapered edge is
 * reproduced exactly), `Abscissa` (distance along the mesh from the nearest
 * inlet: a node of degree 1 where an edge starts; from point 0 if there is none; -1 in a
 * component with no inlet) and `NodeId`
 * (graph node id, -1 between nodes). Cell data: all input cell data (`EdgeId`, `Length`,
 * `MeanRadius`, physical parameters...) plus `NodeSpacing` (h = L / n) and
 * `NumberOfSegments` (n).
 *
 * Bad input (no lines, a missing radius array, an edge with fewer than 2 points, non-finite
 * coordinates or radii, settings asking for more than 1e8 nodes) gives an error and
 * RequestData returns 0. Input cell data is passed through as it is (a NaN MeanRadius stays
 * NaN; vtkNetworkHemodynamics rejects it).
 *
 * @sa vtkCenterlineGraphBuilder
 */
#ifndef vtkCenterlineGraphMesher_h
#define vtkCenterlineGraphMesher_h

#include "pamtkFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class PAMTKFILTERS_EXPORT vtkCenterlineGraphMesher : public vtkPolyDataAlgorithm
{
public:
  static vtkCenterlineGraphMesher* New();
  vtkTypeMacro(vtkCenterlineGraphMesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Largest node spacing along an edge, in input units. Default 1 (mm). */
  vtkSetClampMacro(MaximumSpacing, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumSpacing, double);
  ///@}

  ///@{
  /** Fewest nodes per edge, its two graph nodes included. Default 3. */
  vtkSetClampMacro(MinimumNodesPerEdge, int, 2, VTK_INT_MAX);
  vtkGetMacro(MinimumNodesPerEdge, int);
  ///@}

  ///@{
  /** Name of the point array of radii. Default `MaximumInscribedSphereRadius`. */
  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);
  ///@}

protected:
  vtkCenterlineGraphMesher();
  ~vtkCenterlineGraphMesher() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MaximumSpacing = 1.0;
  int MinimumNodesPerEdge = 3;
  char* RadiusArrayName = nullptr;

private:
  vtkCenterlineGraphMesher(const vtkCenterlineGraphMesher&) = delete;
  void operator=(const vtkCenterlineGraphMesher&) = delete;
};

#endif
