/**
 * @class   vtkCenterlineGraphBuilder
 * @brief   skeletonises VMTK centerlines into a vascular graph (Sect. 9.4.1 of the paper)
 *
 * Input: vtkPolyData of polylines, one per inlet-to-outlet path, each an ordered set of
 * points a_i with a point array of maximum inscribed sphere radii r_i
 * (`MaximumInscribedSphereRadius` by default, as VMTK writes it; see SetRadiusArrayName).
 * Geometry stays in the input's units (mm for VMTK centerlines).
 *
 * Algorithm (the paper's terms). A centerline C' intersects C if some point a of C' and some
 * segment [a_k, a_{k+1}] of C satisfy |a - a*| <= r_{k+0.5}(a*), where a* is the projection of a
 * onto the segment and r_{k+0.5}(a*) = r_k (1 - lambda) + r_{k+1} lambda,
 * lambda = |a* - a_k| / |a_{k+1} - a_k| (0 outside the segment); the spheres |a - a_k| <= r_k
 * are added to close the gaps the segment test leaves on the outside of bends. The a* where C'
 * leaves (or enters) C is a branching point. Starting from a root centerline (by default the
 * one whose first point has the largest radius), every centerline that intersects the kept
 * geometry is split against it: its coinciding parts are merged (kept once) and the rest is
 * kept and cut at branching points; it then serves as a root for the others. Loops (several
 * inlets, anastomoses) are kept; centerlines that meet no other give separate components.
 * The tube queries use a uniform hash grid, so the cost grows about linearly with the number
 * of centerline points (the paper's all-pairs test is O(M^2 N)).
 *
 * Short branches: with Delta = MinimumBranchLengthFactor x R (R the larger radius at the two
 * nodes of the branch, the parent's radius at a junction), an edge shorter than Delta between
 * two junctions is replaced by one node at the mean of its points, a stub shorter than Delta
 * (an edge to an inlet or outlet) is removed (see PreserveOpenings), and a node left with two
 * edges is removed by joining them; this repeats until nothing changes. A short excursion of a
 * centerline out of a tube and back (shorter than Delta) is treated as inside, and a passage
 * through another tube shorter than Delta as outside, so noise does not create loops.
 *
 * Output port 0, the graph (ARCHITECTURE.md's data contract): one polyline cell per edge along the
 * merged centerline geometry, oriented from inlet to outlet as the centerline that created it; node
 * k is point id k, shared by all its edges. Cell data `EdgeId`, `StartNodeId`, `EndNodeId`,
 * `Length` (arc length, input units), `MeanRadius` (length-weighted); point data radius (named
 * as the input array).
 * Output port 1, the nodes: one vertex per node, point data `NodeId`, `Degree`, `NodeType`
 * (0 inlet, 1 outlet, 2 junction) and radius.
 * Output port 2, the tracts: the input centerlines split where they pass from one edge to the
 * next, with VMTK branch-extractor cell arrays `CenterlineIds`, `TractIds`, `GroupIds` and
 * `Blanking`, and the input point data; neighbouring tracts share their boundary point, as in
 * vmtkbranchextractor. A tract on an edge has Blanking 0 and GroupIds = EdgeId; with
 * BlankJunctions (default) the points within a junction's sphere (the node's radius) form a
 * blanked tract (Blanking 1) with GroupIds = number of edges + junction node id, shared by all
 * centerlines through that junction: the carotid gives VMTK's pattern CenterlineIds
 * [0,0,0,1,1,1], TractIds [0,1,2,0,1,2], Blanking [0,1,0,0,1,0].
 * Field data on output 0: `NumberOfComponents`, `IgnoredCenterlines`.
 *
 * Bad input (no lines, no or misnamed radius array, NaN coordinates, non-positive or NaN
 * radii) gives an error naming the problem and the line, and RequestData returns 0. Repeated
 * consecutive points are dropped; lines with fewer than 2 distinct points are ignored with a
 * warning and listed in `IgnoredCenterlines`.
 *
 * @warning The junction sits where a daughter leaves its parent's tube, about one parent radius
 * downstream of the geometric bifurcation (the paper's criterion).
 *
 * @sa vtkCenterlineGraphMesher
 */
#ifndef vtkCenterlineGraphBuilder_h
#define vtkCenterlineGraphBuilder_h

#include "pamtkFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PAMTKFILTERS_EXPORT vtkCenterlineGraphBuilder : public vtkPolyDataAlgorithm
{
public:
  static vtkCenterlineGraphBuilder* New();
  vtkTypeMacro(vtkCenterlineGraphBuilder, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the input point array of radii. Default `MaximumInscribedSphereRadius` (VMTK).
   */
  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);
  ///@}

  ///@{
  /**
   * Index of the root centerline (input cell id); -1 (default) picks the line whose first
   * point has the largest radius.
   */
  vtkSetMacro(RootCenterlineId, int);
  vtkGetMacro(RootCenterlineId, int);
  ///@}

  ///@{
  /**
   * Delta = factor x local radius, the minimal branch length. The paper uses 2 to 4;
   * default 3.
   */
  vtkSetClampMacro(MinimumBranchLengthFactor, double, 0.0, 100.0);
  vtkGetMacro(MinimumBranchLengthFactor, double);
  ///@}

  ///@{
  /**
   * The paper's rule removes every stub (an edge to an inlet or outlet) shorter than Delta.
   * Real outlets can be that short (Aneurisk C0015 has a 2.1 mm branch of radius 1.3 mm) and
   * an outlet lost is a boundary condition lost, so when on (default) a short stub is removed
   * only if its tip lies within Delta of another inlet or outlet (one opening reached by two
   * centerlines). Off applies the rule to every stub.
   */
  vtkSetMacro(PreserveOpenings, bool);
  vtkGetMacro(PreserveOpenings, bool);
  vtkBooleanMacro(PreserveOpenings, bool);
  ///@}

  ///@{
  /**
   * On (default): tracts inside a junction's sphere are blanked, as vmtkbranchextractor does.
   * Off: one tract per edge, none blanked.
   */
  vtkSetMacro(BlankJunctions, bool);
  vtkGetMacro(BlankJunctions, bool);
  vtkBooleanMacro(BlankJunctions, bool);
  ///@}

  ///@{
  /** Names of the VMTK branch-extractor arrays written on output port 2. */
  vtkSetStringMacro(CenterlineIdsArrayName);
  vtkGetStringMacro(CenterlineIdsArrayName);
  vtkSetStringMacro(TractIdsArrayName);
  vtkGetStringMacro(TractIdsArrayName);
  vtkSetStringMacro(GroupIdsArrayName);
  vtkGetStringMacro(GroupIdsArrayName);
  vtkSetStringMacro(BlankingArrayName);
  vtkGetStringMacro(BlankingArrayName);
  ///@}

  /** The graph (port 0), its nodes (port 1) and the centerline tracts (port 2). */
  vtkPolyData* GetGraphOutput() { return this->GetOutput(0); }
  vtkPolyData* GetNodesOutput() { return this->GetOutput(1); }
  vtkPolyData* GetTractsOutput() { return this->GetOutput(2); }

protected:
  vtkCenterlineGraphBuilder();
  ~vtkCenterlineGraphBuilder() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* RadiusArrayName = nullptr;
  int RootCenterlineId = -1;
  double MinimumBranchLengthFactor = 3.0;
  bool PreserveOpenings = true;
  bool BlankJunctions = true;
  char* CenterlineIdsArrayName = nullptr;
  char* TractIdsArrayName = nullptr;
  char* GroupIdsArrayName = nullptr;
  char* BlankingArrayName = nullptr;

private:
  vtkCenterlineGraphBuilder(const vtkCenterlineGraphBuilder&) = delete;
  void operator=(const vtkCenterlineGraphBuilder&) = delete;
};

#endif
