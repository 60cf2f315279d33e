/**
 * @class   vtkVoronoiCenterlines
 * @brief   centerlines of a vessel surface from its Voronoi diagram (Antiga's method, as VMTK's
 *          vtkvmtkPolyDataCenterlines), without VMTK
 *
 * Input: a vessel surface (vtkPolyData of polygons, triangulated and cleaned here), closed or
 * with open-ended profiles; every open profile is capped by a fan around its centre (as
 * vmtkcenterlines caps). Seeds (SeedSelection):
 * - POINT_IDS: SourceSeedId / TargetSeedIds, ids of the input's points (VMTK's idlist);
 * - SEED_POINTS: SourceSeedPoint / TargetSeedPoints, positions (e.g. the seeds of
 *   vtkVesselSegmentation): the surface points nearest to them, then as POINT_IDS;
 * - PROFILES (default): the centres of the open profiles: SourceProfile (-1: the largest, by
 *   mean radius) and TargetProfiles (empty: all others); the profiles are numbered in field
 *   data `ProfileCentres` / `ProfileRadii` of output 0.
 * Method: the 3D Delaunay tetrahedralization of the (capped) surface's points (CGAL), the
 * circumcentres inside the surface as the internal Voronoi vertices with their radii (the
 * maximum inscribed spheres), each seed's pole (the largest such sphere touching it), minimal
 * paths on the Voronoi edges from the source's pole to each target's with the cost 1/R
 * (Dijkstra, each edge its length times the mean 1/R of its ends), in PROFILES mode the profile
 * centres appended at both ends (as VMTK appends its cap centres; POINT_IDS and SEED_POINTS
 * lines run pole to pole, as VMTK's), SmoothingIterations Laplacian passes, then
 * optional uniform resampling (ResamplingStepLength > 0).
 *
 * Output 0: one polyline per target, from the source to the target, point data
 * RadiusArrayName (default `MaximumInscribedSphereRadius`, VMTK's name): the input
 * vtkCenterlineGraphBuilder takes. Output 1: the internal Voronoi diagram (points, one line
 * per Voronoi edge, point data RadiusArrayName).
 *
 * An open surface in POINT_IDS mode is capped first. Bad input (no surface; no profiles in
 * PROFILES mode; a seed id out of range; a non-manifold or inconsistently oriented surface; a
 * self-intersecting surface (CGAL::Polygon_mesh_processing::does_self_intersect); a target
 * unreachable from the source) is an error naming it, and RequestData returns 0.
 *
 * @sa vtkCenterlineGraphBuilder
 */
#ifndef vtkVoronoiCenterlines_h
#define vtkVoronoiCenterlines_h

#include "pamtkFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <vector>

class PAMTKFILTERS_EXPORT vtkVoronoiCenterlines : public vtkPolyDataAlgorithm
{
public:
  static vtkVoronoiCenterlines* New();
  vtkTypeMacro(vtkVoronoiCenterlines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SeedSelections
  {
    POINT_IDS = 0,
    PROFILES = 1,
    SEED_POINTS = 2
  };

  ///@{
  /** How seeds are given. Default PROFILES. */
  vtkSetClampMacro(SeedSelection, int, POINT_IDS, SEED_POINTS);
  vtkGetMacro(SeedSelection, int);
  ///@}

  ///@{
  /** POINT_IDS: the source and target point ids. */
  vtkSetMacro(SourceSeedId, vtkIdType);
  vtkGetMacro(SourceSeedId, vtkIdType);
  void AddTargetSeedId(vtkIdType id);
  void RemoveAllTargetSeedIds();
  ///@}

  ///@{
  /** SEED_POINTS: positions; each seed is the surface point nearest to it. */
  vtkSetVector3Macro(SourceSeedPoint, double);
  vtkGetVector3Macro(SourceSeedPoint, double);
  void AddTargetSeedPoint(double x, double y, double z);
  void RemoveAllTargetSeedPoints();
  ///@}

  ///@{
  /** PROFILES: the source profile (-1: the largest) and the targets (none: all others). */
  vtkSetMacro(SourceProfile, int);
  vtkGetMacro(SourceProfile, int);
  void AddTargetProfile(int profile);
  void RemoveAllTargetProfiles();
  ///@}

  ///@{
  /** Laplacian smoothing passes of each line (0: the raw Voronoi path). Default 10. */
  vtkSetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkGetMacro(SmoothingIterations, int);
  /** Uniform resampling step (input units); 0 (default): none. */
  vtkSetClampMacro(ResamplingStepLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ResamplingStepLength, double);
  ///@}

  ///@{
  /** The radius array's name. Default MaximumInscribedSphereRadius. */
  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);
  ///@}

protected:
  vtkVoronoiCenterlines();
  ~vtkVoronoiCenterlines() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SeedSelection = PROFILES;
  vtkIdType SourceSeedId = -1;
  std::vector<vtkIdType> TargetSeedIds;
  int SourceProfile = -1;
  std::vector<int> TargetProfiles;
  double SourceSeedPoint[3] = { 0.0, 0.0, 0.0 };
  std::vector<double> TargetSeedPoints;
  int SmoothingIterations = 10;
  double ResamplingStepLength = 0.0;
  char* RadiusArrayName = nullptr;

private:
  vtkVoronoiCenterlines(const vtkVoronoiCenterlines&) = delete;
  void operator=(const vtkVoronoiCenterlines&) = delete;
};

#endif
