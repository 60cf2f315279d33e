/**
 * @class   vtkVesselSegmentation
 * @brief   vessel surface from a CT or MR volume: window, connected region, threshold level set,
 *          marching cubes, volume-keeping smoothing (the paper's vascular chain, with ITK)
 *
 * Input: a scalar vtkImageData (CT in HU or MR; the active scalars, converted to float),
 * axis-aligned. Seeds: AddSeed(x, y, z) in the image's world coordinates, inside the vessels
 * (e.g. in the common, internal and external carotid); with no seed, automatic: the largest
 * connected region of the window [Lower, Upper], which must then be given (e.g. a CTA's
 * contrast HU range).
 *
 * Steps (pamtk::segmentation::SegmentVessels, ITK 5.2): the lumen's intensity window
 * [Lower, Upper] (given, or by default the seeds' 3 x 3 x 3 neighbourhoods' mean -/+
 * WindowSigmas standard deviations: the lumen is nearly uniform at the seeds, so the window's
 * lower end must reach well below it to put the wall half-way to the tissue; measured on VMTK's
 * carotid, mean symmetric distance to VMTK's surface 0.81, 0.43, 0.32, 0.53 mm for 4, 6, 8, 10);
 * the region of the window connected to the seeds (itk::ConnectedThresholdImageFilter: bone, air
 * and surrounding tissue outside the window, and anything not connected, are removed); with
 * ClipBetweenSeeds only its part between the first seed and the others (fast-marching geodesic
 * distances: a detour of at most EndMargin); its signed distance (itk::SignedMaurerDistanceMap) as
 * the initial level set of itk::ThresholdSegmentationLevelSetImageFilter (PropagationScaling,
 * CurvatureScaling, MaximumIterations, MaximumRMSError), which tracks the branches, on the
 * image within two voxels of that region; then the
 * zero level by marching cubes (vtkFlyingEdges3D), the pieces holding a seed
 * (vtkPolyDataConnectivityFilter), and windowed-sinc smoothing that keeps the volume
 * (vtkWindowedSincPolyDataFilter, SmoothingIterations, pass band 0.1), normals consistent.
 *
 * Output 0: the vessel surface (closed where the vessels stay inside the image). Output 1: the
 * level-set image (point scalars `LevelSet`, negative inside). Field data on output 0:
 * WindowLower, WindowUpper, RegionVoxels, LevelSetIterations, LevelSetRMSChange.
 *
 * Bad input (an empty image, no seed and no window, a seed outside the image or outside the window,
 * NaN intensities, a non-axis-aligned image) is an error naming it, and RequestData returns 0.
 *
 * @sa vtkVoronoiCenterlines vtkCenterlineGraphBuilder
 */
#ifndef vtkVesselSegmentation_h
#define vtkVesselSegmentation_h

#include "pamtkFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <vector>

class PAMTKFILTERS_EXPORT vtkVesselSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkVesselSegmentation* New();
  vtkTypeMacro(vtkVesselSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Seeds inside the vessels (world coordinates). */
  void AddSeed(double x, double y, double z);
  void RemoveAllSeeds();
  int GetNumberOfSeeds() const { return int(this->Seeds.size() / 3); }
  ///@}

  ///@{
  /** The lumen's intensity window; Lower >= Upper (default 0, 0): from the seeds. */
  vtkSetMacro(Lower, double);
  vtkGetMacro(Lower, double);
  vtkSetMacro(Upper, double);
  vtkGetMacro(Upper, double);
  /** Standard deviations of the seeds' neighbourhoods the automatic window spans. Default 8. */
  vtkSetClampMacro(WindowSigmas, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(WindowSigmas, double);
  ///@}

  ///@{
  /**
   * With two or more seeds, keep the vessel between the first seed (the source) and the
   * others (geodesic detour at most EndMargin, so the branches end about EndMargin / 2 beyond
   * the seeds), as VMTK's seeded initialization does. Default on, 10 (image units).
   */
  vtkSetMacro(ClipBetweenSeeds, bool);
  vtkGetMacro(ClipBetweenSeeds, bool);
  vtkBooleanMacro(ClipBetweenSeeds, bool);
  vtkSetClampMacro(EndMargin, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(EndMargin, double);
  ///@}

  ///@{
  /** The threshold level set. Defaults 1, 1, 300, 0.002. */
  vtkSetMacro(PropagationScaling, double);
  vtkGetMacro(PropagationScaling, double);
  vtkSetMacro(CurvatureScaling, double);
  vtkGetMacro(CurvatureScaling, double);
  vtkSetClampMacro(MaximumIterations, int, 0, 100000);
  vtkGetMacro(MaximumIterations, int);
  vtkSetClampMacro(MaximumRMSError, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumRMSError, double);
  ///@}

  ///@{
  /** Windowed-sinc smoothing passes of the surface (0: none). Default 20. */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

protected:
  vtkVesselSegmentation();
  ~vtkVesselSegmentation() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<double> Seeds;
  double Lower = 0.0, Upper = 0.0, WindowSigmas = 8.0;
  bool ClipBetweenSeeds = true;
  double EndMargin = 10.0;
  double PropagationScaling = 1.0, CurvatureScaling = 1.0;
  int MaximumIterations = 300;
  double MaximumRMSError = 0.002;
  int SmoothingIterations = 20;

private:
  vtkVesselSegmentation(const vtkVesselSegmentation&) = delete;
  void operator=(const vtkVesselSegmentation&) = delete;
};

#endif
