/**
 * @class   vtkAnthropometricScaling
 * @brief   scales a labeled reference body part by part to a patient's heights and widths (the
 *          paper's Sect. 9.3.2, first step)
 *
 * Input: a labeled vtkImageData (active scalars or ArrayName, any numeric type), axis-aligned,
 * z the body axis (feet at low z, as vtkReferenceBodySource). The body is cut along z into
 * parts, either
 * - the default seven (Feet, Shanks, Thighs, Pelvis, Trunk, Neck, Head) between the body's
 *   lowest and highest voxel faces by Drillis & Contini's segment proportions (1966; the
 *   proportions vtkReferenceBodySource is built on), each given its patient values by
 *   AddPatientPart(height, widthX, widthY) in that order (all seven, or none: unchanged), or
 * - the user's parts, AddPart(bottom, top, height, widthX, widthY): reference z of the part's
 *   bottom and top (contiguous, from the feet up), the patient's height of the part and the width
 *   factors (patient / reference) in x and y.
 * Each part's height is scaled to the patient's (the output's total body height is the sum of the
 * patient's part heights, to a voxel) and its widths about the body axis (BodyAxis, or by
 * default the centroid of the body's voxels in x, y), the width factors blended linearly across
 * each border over BlendLength (default 20 mm, at most half the shorter part) so that no seam or
 * gap appears. Labels are resampled by nearest neighbour: only the input's labels appear. The
 * output keeps the spacing, starts at the input's first slice and is widened in x and y for the
 * largest factors.
 *
 * Output: the scaled image, the input's field data (TissueNames) passed on, plus field data
 * PartNames, PatientBorders and ReferenceBorders (each part's bottom z in the patient and the
 * reference, then the top), PartWidthFactors (x, y per part) and BodyAxis (x, y): with them a
 * point of the reference maps forward (pamtk.personalization.scale_points).
 *
 * Bad input (an empty image or no body, non-contiguous or unordered parts, a non-positive height
 * or factor, a count of patient parts other than seven, a non-axis-aligned image) is an error
 * naming it, and RequestData returns 0.
 *
 * @sa vtkPiecewiseAffineImageWarp vtkReferenceBodySource
 */
#ifndef vtkAnthropometricScaling_h
#define vtkAnthropometricScaling_h

#include "pamtkFiltersModule.h"
#include "vtkImageAlgorithm.h"

class vtkImageData;

#include <vector>

class PAMTKFILTERS_EXPORT vtkAnthropometricScaling : public vtkImageAlgorithm
{
public:
  static vtkAnthropometricScaling* New();
  vtkTypeMacro(vtkAnthropometricScaling, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The label array (point data); null or empty: the active scalars. */
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  ///@{
  /** The patient's values of the default parts, feet first (see the class description). */
  void AddPatientPart(double height, double widthX, double widthY);

  /**
   * The default parts (Drillis & Contini 1966): their number (7) and, for i in 0..7, the height
   * of border i as a fraction of the body's height from its sole (0: the sole, 7: the vertex;
   * -1 outside), and the name of part i ("" outside), so that scripts size AddPatientPart from
   * the same proportions the filter cuts by.
   */
  static int GetNumberOfDefaultParts();
  static double GetDefaultPartBorder(int i);
  static const char* GetDefaultPartName(int i);
  void RemoveAllPatientParts();
  ///@}

  ///@{
  /** User parts: reference bottom and top z, patient height, width factors x and y. */
  void AddPart(double bottom, double top, double height, double widthX, double widthY);
  void RemoveAllParts();
  ///@}

  ///@{
  /** The body axis (x, y) widths scale about; used when UseBodyCentroid is off. */
  vtkSetVector2Macro(BodyAxis, double);
  vtkGetVector2Macro(BodyAxis, double);
  vtkSetMacro(UseBodyCentroid, bool);
  vtkGetMacro(UseBodyCentroid, bool);
  vtkBooleanMacro(UseBodyCentroid, bool);
  ///@}

  ///@{
  /** The length over which width factors change at a border [image units]. Default 20. */
  vtkSetClampMacro(BlendLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BlendLength, double);
  ///@}

protected:
  vtkAnthropometricScaling();
  ~vtkAnthropometricScaling() override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The scaling of `input` by the current settings, kept in Internals and rebuilt only when the
  /// input or a setting changed (RequestInformation and RequestData share it); 0 on an error.
  int UpdatePlan(vtkImageData* input);
  struct vtkInternals;
  vtkInternals* Internals;

  char* ArrayName = nullptr;
  std::vector<double> PatientParts; // height, widthX, widthY per default part
  std::vector<double> Parts;        // bottom, top, height, widthX, widthY per user part
  double BodyAxis[2] = { 0.0, 0.0 };
  bool UseBodyCentroid = true;
  double BlendLength = 20.0;

private:
  vtkAnthropometricScaling(const vtkAnthropometricScaling&) = delete;
  void operator=(const vtkAnthropometricScaling&) = delete;
};

#endif
