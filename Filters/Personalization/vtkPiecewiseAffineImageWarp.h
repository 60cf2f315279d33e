/**
 * @class   vtkPiecewiseAffineImageWarp
 * @brief   warps a reference (labeled) image to a patient by piecewise affine maps on control
 *          planes (the paper's Sect. 9.3.2)
 *
 * Input 0: the reference vtkImageData (labels or intensities: the active scalars or the point
 * array ArrayName, any numeric type), axis-aligned (identity direction), z the body axis.
 * Input 1: the control points, either
 * - a vtkPolyData whose points are the patient positions (z: the patient plane's position),
 *   with point data `ReferencePosition` (3 components: the paired reference position, z the
 *   reference plane's position) and optionally `PlaneId` (int; default: points grouped by their
 *   patient z), or
 * - a vtkTable with columns PlaneId, PatientX, PatientY, PatientZ, ReferenceX, ReferenceY,
 *   ReferenceZ (one row per point; e.g. a CSV read by vtkDelimitedTextReader, or pamtk's
 *   `personalization.read_control_points` for CSV and 3D Slicer .mrk.json).
 * Within a plane every patient z must be equal, and every reference z.
 * Input 2 (optional): an image whose geometry (origin, spacing, extent) is the output grid,
 * like vtkImageReslice's SetInformationInput; else OutputOrigin/OutputSpacing/OutputExtent when
 * OutputExtent is set (non-empty); else the input's grid.
 *
 * Per plane (pamtk::personalization::BuildPlaneMap): the Delaunay triangulation (CGAL) of the
 * patient points plus frame anchors (the output box's corners and edge midpoints, mapped to
 * themselves, so nothing outside the points' hull is lost), the same topology on the reference
 * points, one affine map per triangle. Where the reference triangulation folds (det J <= 0),
 * auxiliary points are inserted (edge midpoints between control points and a grid of
 * AuxiliaryGridSpacing away from them) at the plain map's positions, and those within rings of
 * the folded triangles (2, doubled while a fold stays) placed by the foldover-free barrier
 * method of Garanzha et al. 2021 (ACM TOG 40(4), "Foldover-free maps in 50 lines of code"), the
 * control points and the others fixed, until every det J > 0 (away from the folds the map stays
 * the plain one); if that fails, an error names the points. Between two planes the map is the
 * linear combination of the two planes' maps by the voxel's z; beyond the outer planes the outer
 * plane's map holds (shifted along z by that plane's displacement). That combination of two
 * fold-free maps can itself fold (where J_A^-1 J_B has a negative eigenvalue, e.g. a pair of points
 * untangled differently in the two planes); with RepairBlend (default on) the combination is
 * checked exactly on the common refinement of the two planes' triangulations (det J of a blend of
 * two affine maps is a quadratic in z), and if it folds anywhere between them, then on every
 * slice between the two planes the folding triangles and rings of their neighbours are placed by
 * the same barrier method against targets that cannot fold (the planes' Jacobians interpolated
 * by rotation angle and stretch), slice after slice from the lower plane (so the map changes
 * smoothly along z and meets both planes' maps), the rest keeping the linear combination; a
 * fold-free solution always exists (Tutte's theorem), the region grows until every slice is
 * fold-free (pamtk::personalization::RepairedBlend, PlaneBlend.h). Every voxel's 3D Jacobian is
 * then positive. Each output voxel takes the input at its reference position
 * (inverse mapping): nearest neighbour (default; labels stay the input's labels) or trilinear
 * (Interpolation LINEAR, for intensities); OutsideValue beyond the input. Multithreaded over slices
 * (TBB).
 *
 * Outputs: 0 the warped image (the input's field data, e.g. TissueNames, passed on), with field
 * data InvertedTrianglesBefore, InvertedTrianglesAfter, AuxiliaryPoints, MinimumDetJ (one value
 * per plane, planes in patient z order), MinimumJacobian3D and FoldedVoxels (the 3D Jacobian of
 * the output -> reference map over the voxels: 0 folded with RepairBlend),
 * LinearBlendMinimumDetJ (the smallest det J of the plain linear combination over the slices
 * between planes; <= 0 where it folds), FoldedBlendSlices (slices where it folds) and
 * RepairedSlices;
 * 1 the displacement field (3-component point scalars `Displacement` = reference position -
 * output position, on the output grid; a vtkGridTransform with it as displacement grid is the
 * output -> reference map, e.g. as vtkImageReslice's ResliceTransform), when
 * ProduceDisplacementField is on (else empty); 2 the planes' triangulations as vtkPolyData
 * (patient positions, point data ReferencePosition and VertexKind 0 control / 1 frame anchor /
 * 2 auxiliary, cell data PlaneId and DetJ: NaN for a triangle flat to rounding, e.g. at an edge
 * midpoint on the hull, which has no area and holds no voxel).
 *
 * Bad input (no control points, unequal counts, duplicate or collinear points, points outside
 * the output box, planes in the wrong order, a non-axis-aligned image, an empty image, NaN) is an
 * error naming it, and RequestData returns 0.
 *
 * @sa vtkAnthropometricScaling vtkImageReslice vtkGridTransform
 */
#ifndef vtkPiecewiseAffineImageWarp_h
#define vtkPiecewiseAffineImageWarp_h

#include "pamtkFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <vector>

class vtkDataArray;
namespace pamtk
{
namespace personalization
{
struct ControlPlane;
}
}

class PAMTKFILTERS_EXPORT vtkPiecewiseAffineImageWarp : public vtkImageAlgorithm
{
public:
  static vtkPiecewiseAffineImageWarp* New();
  vtkTypeMacro(vtkPiecewiseAffineImageWarp, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InterpolationModes
  {
    NEAREST = 0,
    LINEAR = 1
  };

  ///@{
  /** The array to warp (point data); null or empty: the active scalars. */
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  ///@{
  /** NEAREST (default, labels) or LINEAR (intensities). */
  vtkSetClampMacro(Interpolation, int, NEAREST, LINEAR);
  vtkGetMacro(Interpolation, int);
  ///@}

  ///@{
  /** The value where the reference position leaves the input. Default 0 (background). */
  vtkSetMacro(OutsideValue, double);
  vtkGetMacro(OutsideValue, double);
  ///@}

  ///@{
  /** Spacing of the auxiliary grid for untangling; 0 (default): a twentieth of the box. */
  vtkSetClampMacro(AuxiliaryGridSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AuxiliaryGridSpacing, double);
  ///@}

  ///@{
  /**
   * Repair the slices between planes where the linear combination of the planes' maps folds
   * (the 3D Jacobian stays positive). Default on; off: the paper's plain linear combination,
   * folds reported in FoldedVoxels with a warning.
   */
  vtkSetMacro(RepairBlend, bool);
  vtkGetMacro(RepairBlend, bool);
  vtkBooleanMacro(RepairBlend, bool);
  ///@}

  ///@{
  /** Fill output 1 with the displacement field. Default off. */
  vtkSetMacro(ProduceDisplacementField, bool);
  vtkGetMacro(ProduceDisplacementField, bool);
  vtkBooleanMacro(ProduceDisplacementField, bool);
  ///@}

  ///@{
  /** The output grid when input 2 is not connected; used when OutputExtent is non-empty. */
  vtkSetVector3Macro(OutputOrigin, double);
  vtkGetVector3Macro(OutputOrigin, double);
  vtkSetVector3Macro(OutputSpacing, double);
  vtkGetVector3Macro(OutputSpacing, double);
  vtkSetVector6Macro(OutputExtent, int);
  vtkGetVector6Macro(OutputExtent, int);
  ///@}

  /** Control points: shorthand for SetInputConnection(1, ...). */
  void SetControlPointsConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  /** Output geometry: shorthand for SetInputConnection(2, ...). */
  void SetInformationInputConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }

protected:
  vtkPiecewiseAffineImageWarp();
  ~vtkPiecewiseAffineImageWarp() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* ArrayName = nullptr;
  int Interpolation = NEAREST;
  double OutsideValue = 0.0;
  double AuxiliaryGridSpacing = 0.0;
  bool ProduceDisplacementField = false;
  bool RepairBlend = true;
  double OutputOrigin[3] = { 0.0, 0.0, 0.0 };
  double OutputSpacing[3] = { 1.0, 1.0, 1.0 };
  int OutputExtent[6] = { 0, -1, 0, -1, 0, -1 };

  // RequestData's checks: the image is axis-aligned and has the array to warp, the control
  // points read into planes, the settings fit the array; the array, or null after an error.
  vtkDataArray* CheckInputs(vtkImageData* input, vtkImageData* geometry, vtkDataObject* controls,
    std::vector<pamtk::personalization::ControlPlane>& planes);

private:
  vtkPiecewiseAffineImageWarp(const vtkPiecewiseAffineImageWarp&) = delete;
  void operator=(const vtkPiecewiseAffineImageWarp&) = delete;
};

#endif
