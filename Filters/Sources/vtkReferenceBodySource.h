/**
 * @class   vtkReferenceBodySource
 * @brief   pamtk's reference body: a labeled image of a standing adult (the embedded default)
 *
 * The Visible Human segmentation of the paper is not distributable, so pamtk builds its own
 * reference body from simple solids placed by published anthropometry: head, neck, trunk, arms
 * and legs with subcutaneous fat over muscle; cortical bone around marrow (skull, spine of
 * cancellous vertebral bodies, ribs, pelvis, humerus, radius and ulna, femur, tibia and fibula);
 * brain (grey and white matter, cerebrospinal fluid), lungs, heart with blood, liver, kidneys,
 * stomach, small intestine, colon, bladder, spleen; major arteries and veins as tubes of blood
 * (aorta, venae cavae, iliac, femoral, subclavian and brachial vessels). Proportions: segment
 * heights and widths as fractions of the stature from Drillis, Contini and Bluestein (1964),
 * Artificial Limbs 8:44-66, reproduced in Winter (2009), Biomechanics and Motor Control of
 * Human Movement, Fig. 4.1; girths from the ANSUR II survey means (Gordon et al. 2014); organs
 * schematic (see Filters/Sources/Core/ReferenceBody.h for every figure).
 *
 * Output 0: vtkImageData in mm, LPS axes (x to the subject's left, y posterior, z up; soles at
 * z = 0), unsigned char point scalars `Tissue` (0 background, labels 1..18), field data
 * `TissueNames` (string array indexed by label, names of the Gabriel et al. 1996 table
 * Filters/Bioimpedance/Data/gabriel1996_colecole.tsv). Output 1: vtkPolyData of landmarks (one
 * vertex each, point data `Name`): RightHand, LeftHand, RightWrist, RightFoot, RightAnkle,
 * RightKnee, HipJointRight, RightShoulder and the left ones, Vertex, Navel (inside the body),
 * and on its surface for electrodes RightHandDorsum, RightWristDorsum, RightFootDorsum,
 * RightAnkleFront and the left ones.
 *
 * Any real labeled image replaces it in the pipeline (pamtk.meshing.read_label_image reads
 * .nii/.nii.gz, .nrrd, .mha/.mhd; give its TissueNames the same way).
 *
 * Bad settings (non-positive sizes, fewer than 20 voxels over the height, more than 2^31
 * voxels) give an error and RequestData returns 0.
 *
 * @sa vtkLabelImageTetrahedralMesher
 */
#ifndef vtkReferenceBodySource_h
#define vtkReferenceBodySource_h

#include "pamtkFiltersModule.h"
#include "vtkImageAlgorithm.h"

class PAMTKFILTERS_EXPORT vtkReferenceBodySource : public vtkImageAlgorithm
{
public:
  static vtkReferenceBodySource* New();
  vtkTypeMacro(vtkReferenceBodySource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Stature [mm]. Default 1750. */
  vtkSetMacro(Height, double);
  vtkGetMacro(Height, double);
  ///@}
  ///@{
  /** Multiplies every transverse size (width, depth, radius, fat thickness), which are
   * fractions of the Height: volumes scale as Height^3 GirthScale^2. Default 1. */
  vtkSetMacro(GirthScale, double);
  vtkGetMacro(GirthScale, double);
  ///@}
  ///@{
  /** Voxel size [mm]. Default 2. */
  vtkSetMacro(Spacing, double);
  vtkGetMacro(Spacing, double);
  ///@}

protected:
  vtkReferenceBodySource();
  ~vtkReferenceBodySource() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Height = 1750.0;
  double GirthScale = 1.0;
  double Spacing = 2.0;

private:
  vtkReferenceBodySource(const vtkReferenceBodySource&) = delete;
  void operator=(const vtkReferenceBodySource&) = delete;
};

#endif
