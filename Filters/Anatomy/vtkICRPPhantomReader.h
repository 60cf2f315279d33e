/**
 * @class   vtkICRPPhantomReader
 * @brief   reads an ICRP Publication 110 adult reference phantom (AM or AF) as a labeled image
 *
 * The voxel phantoms of ICRP Publication 110 (ICRP 2009, Adult Reference Computational
 * Phantoms, Ann. ICRP 39(2)), from a user's own copy (pamtk ships none), in either layout:
 * - SetDirectoryName(folder): the per-slice files `AM_slice1.g4dat` .. `AM_slice222.g4dat` (or
 *   AF's 348) as Geant4's ICRP110 example distributes them;
 * - SetFileName(path): the single-file array `AM.dat` / `AF.dat` of ICRP's CD-ROM (16 ids to a
 *   line, rows continuing mid-line); the phantom is told by the file's name (AM... / AF...) or
 *   by SetPhantom. A FileName that is one of the slice files (`AM_slice1.g4dat`, as ParaView's
 *   file dialog gives it) reads that file's folder of slices.
 * The organ table (`AM_organs.dat` / `AF_organs.dat`) is OrganFileName, or found beside the
 * array, in the slices' folder, or in ICRP's layout (`../P110_data_V1.2/AM/AM_organs.dat` from the
 * slices' folder).
 *
 * Output: vtkImageData on the published grid (AM 254 x 127 x 222 voxels of 2.137 x 2.137 x 8.0
 * mm, AF 299 x 137 x 348 of 1.775 x 1.775 x 4.84 mm), LPS axes as DICOM's (+x the body's left,
 * +y posterior, +z superior: columns from the right, rows from the front, slices from the toes),
 * origin half a voxel so that the phantom's box starts at 0. Point scalars (unsigned char):
 * - MergeTissues off (default): `OrganId`, ICRP's organ ids (0 outside, 141 the skin of the end
 *   slices); field data `OrganNames` (indexed by organ id, from the organ table) and
 *   `TissueNames` (indexed by organ id: each organ's tissue, so that the mesher and the
 *   bioimpedance solver take the organ ids as labels);
 * - MergeTissues on: `Tissue`, one label per tissue of the organ -> tissue table (0
 *   Background, then the table's tissues in alphabetical order, the same labels for AM and AF);
 *   field data `TissueNames` indexed by label.
 * Field data `Phantom` ("AM" or "AF"). Output 1: vtkPolyData of electrode landmarks (point data
 * `Name`), named as vtkReferenceBodySource's: RightHand, RightWrist, RightFoot, RightAnkle
 * (from the hand, forearm, foot and shank bones), RightShoulder, HipJointRight, RightKnee
 * (from the humerus and femur: the limb axes' joints) and, on the surface, RightHandDorsum,
 * RightWristDorsum (posterior), RightFootDorsum (top), RightAnkleFront (anterior), and the left
 * ones (pamtk::anatomy::FindLandmarks says how each is found). The organ -> tissue table is
 * OrganTissueFileName (a tab-separated OrganId, Tissue table) or pamtk's shipped one
 * (Filters/Anatomy/Data/icrp110_organ_tissues.tsv: tissues of Gabriel et al. 1996, each choice
 * that is not obvious documented there; air inside the body is Background, not conducting).
 *
 * Bad input is an error naming it, and RequestData returns 0: no or both of DirectoryName and
 * FileName, no slice 1, a missing slice, a slice or array with the wrong count of ids (truncated),
 * dimensions of neither phantom, an id that is not a number 0..255, an organ id in the data that
 * is neither in the organ table nor 141, an organ that the tissue table does not map, an
 * unreadable or malformed table.
 *
 * @sa vtkReferenceBodySource vtkLabelImageTetrahedralMesher vtkAssignTissueNames
 */
#ifndef vtkICRPPhantomReader_h
#define vtkICRPPhantomReader_h

#include "pamtkFiltersModule.h"
#include "vtkImageAlgorithm.h"

class PAMTKFILTERS_EXPORT vtkICRPPhantomReader : public vtkImageAlgorithm
{
public:
  static vtkICRPPhantomReader* New();
  vtkTypeMacro(vtkICRPPhantomReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The folder of the per-slice files (AM_slice*.g4dat or AF_slice*.g4dat). */
  vtkSetStringMacro(DirectoryName);
  vtkGetStringMacro(DirectoryName);
  ///@}

  ///@{
  /** The single-file array AM.dat or AF.dat, or one slice file (instead of DirectoryName). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** "AM" or "AF"; null or empty (default): told by the files' names. */
  vtkSetStringMacro(Phantom);
  vtkGetStringMacro(Phantom);
  ///@}

  ///@{
  /** The organ table (AM_organs.dat / AF_organs.dat); null or empty: found as described. */
  vtkSetStringMacro(OrganFileName);
  vtkGetStringMacro(OrganFileName);
  ///@}

  ///@{
  /** A tab-separated OrganId, Tissue table; null or empty (default): pamtk's shipped table. */
  vtkSetStringMacro(OrganTissueFileName);
  vtkGetStringMacro(OrganTissueFileName);
  ///@}

  ///@{
  /** Label voxels by tissue (organs merged) instead of organ id. Default off. */
  vtkSetMacro(MergeTissues, bool);
  vtkGetMacro(MergeTissues, bool);
  vtkBooleanMacro(MergeTissues, bool);
  ///@}

  ///@{
  /**
   * Remove the phantom's skin (the organs the tissue table maps to "Skin (Dry)": one voxel,
   * 2.1 x 2.1 x 8 mm in AM, cut into diagonal fragments by the slices) so that the body ends at
   * the tissue under it, for a chain that puts the paper's prism skin layer on the body
   * (vtkSurfaceLayerExtrusion). The landmarks stay those of the phantom with its skin (on the
   * skin voxels, about where the layer's outer surface comes). Field data
   * `RemovedSkinVoxels`. Default off.
   */
  vtkSetMacro(RemoveSkin, bool);
  vtkGetMacro(RemoveSkin, bool);
  vtkBooleanMacro(RemoveSkin, bool);
  ///@}

protected:
  vtkICRPPhantomReader();
  ~vtkICRPPhantomReader() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* DirectoryName = nullptr;
  char* FileName = nullptr;
  char* Phantom = nullptr;
  char* OrganFileName = nullptr;
  char* OrganTissueFileName = nullptr;
  bool MergeTissues = false;
  bool RemoveSkin = false;

private:
  vtkICRPPhantomReader(const vtkICRPPhantomReader&) = delete;
  void operator=(const vtkICRPPhantomReader&) = delete;
};

#endif
