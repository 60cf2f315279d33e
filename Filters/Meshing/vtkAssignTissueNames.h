/**
 * @class   vtkAssignTissueNames
 * @brief   names the labels of a labeled image from a label -> tissue table
 *
 * For a real segmentation (e.g. read by vtkNIFTIImageReader, vtkNrrdReader,
 * vtkMetaImageReader or vtkCGALImageReader) in place of vtkReferenceBodySource: the tissue of
 * each label is what the mesher passes on and the conductivity model looks up.
 *
 * Input 0: a vtkImageData of integer labels (the active point scalars, or the point array
 * LabelArrayName). Input 1: a vtkTable with an integer column `Label` and a string column
 * `Tissue` (without those names: the first column and the first string column), one row per
 * label, names as in Gabriel et al. 1996 (Filters/Bioimpedance/Data/gabriel1996_colecole.tsv)
 * for the bioimpedance. In ParaView, a CSV or TSV file with the header `Label,Tissue` read by
 * the CSV reader is such a table; from Python, `pamtk.meshing.read_tissue_table` reads the
 * header-less `label<TAB>name` form.
 *
 * Output: the image (shallow copy) with field data `TissueNames`, a string array indexed by
 * label ("Background" for 0 unless the table names it, "" for labels neither present nor
 * named), replacing any earlier one.
 *
 * Bad input (no label array, a table without a label or tissue column, a label outside
 * 0..255 or not an integer, a label of the image without a row, a label with two rows) gives
 * an error naming it, and RequestData returns 0.
 *
 * @sa vtkLabelImageTetrahedralMesher vtkReferenceBodySource
 */
#ifndef vtkAssignTissueNames_h
#define vtkAssignTissueNames_h

#include "pamtkFiltersModule.h"
#include "vtkImageAlgorithm.h"

class PAMTKFILTERS_EXPORT vtkAssignTissueNames : public vtkImageAlgorithm
{
public:
  static vtkAssignTissueNames* New();
  vtkTypeMacro(vtkAssignTissueNames, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The label array (point data); null or empty: the active scalars. */
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  /** The table: shorthand for SetInputConnection(1, ...). */
  void SetTableConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkAssignTissueNames();
  ~vtkAssignTissueNames() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* LabelArrayName = nullptr;

private:
  vtkAssignTissueNames(const vtkAssignTissueNames&) = delete;
  void operator=(const vtkAssignTissueNames&) = delete;
};

#endif
