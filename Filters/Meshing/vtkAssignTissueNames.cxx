#include "vtkAssignTissueNames.h"

#include "pamtkLabelArrays.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <map>
#include <set>
#include <string>

vtkStandardNewMacro(vtkAssignTissueNames);

vtkAssignTissueNames::vtkAssignTissueNames()
{
  this->SetNumberOfInputPorts(2);
}

vtkAssignTissueNames::~vtkAssignTissueNames()
{
  this->SetLabelArrayName(nullptr);
}

int vtkAssignTissueNames::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkImageData" : "vtkTable");
  return 1;
}

namespace
{
/// A label column value as an integer 0..255, or -1.
int LabelValue(vtkAbstractArray* column, vtkIdType row)
{
  bool ok = false;
  const double v = column->GetVariantValue(row).ToDouble(&ok);
  if (!ok || !(v >= 0.0 && v <= 255.0) || v != std::floor(v))
    return -1;
  return int(v);
}
}

int vtkAssignTissueNames::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkTable* table = vtkTable::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input image is empty: give a labeled vtkImageData.");
    return 0;
  }
  if (!table || table->GetNumberOfRows() == 0)
  {
    vtkErrorMacro("No tissue table: connect a vtkTable with columns Label and Tissue to input 1.");
    return 0;
  }
  std::string error;
  vtkDataArray* labels = pamtk::labels::Find(input, this->LabelArrayName, error);
  std::vector<std::uint8_t> voxels;
  if (!labels || !pamtk::labels::ToBytes(labels, voxels, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  vtkAbstractArray* labelColumn = table->GetColumnByName("Label");
  vtkAbstractArray* tissueColumn = table->GetColumnByName("Tissue");
  if (!labelColumn && table->GetNumberOfColumns() > 0)
    labelColumn = table->GetColumn(0);
  if (!tissueColumn)
    for (vtkIdType c = 0; c < table->GetNumberOfColumns() && !tissueColumn; ++c)
      if (vtkStringArray::SafeDownCast(table->GetColumn(c)))
        tissueColumn = table->GetColumn(c);
  if (tissueColumn && !vtkStringArray::SafeDownCast(tissueColumn))
  {
    vtkErrorMacro("The tissue table's column `Tissue` is a " << tissueColumn->GetClassName()
                                                             << ", not a string column of names.");
    return 0;
  }
  if (!labelColumn || !tissueColumn || labelColumn == tissueColumn)
  {
    vtkErrorMacro("The tissue table needs a label column and a tissue-name column (named "
                  "`Label` and `Tissue`, e.g. a CSV file with the header Label,Tissue).");
    return 0;
  }
  std::map<int, std::string> names;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    const int label = LabelValue(labelColumn, r);
    if (label < 0)
    {
      vtkErrorMacro("Row " << r << " of the tissue table has the label \""
                           << labelColumn->GetVariantValue(r).ToString()
                           << "\": labels are integers 0..255.");
      return 0;
    }
    if (!names.emplace(label, tissueColumn->GetVariantValue(r).ToString()).second)
    {
      vtkErrorMacro("Label " << label << " has two rows in the tissue table: keep one.");
      return 0;
    }
  }
  const std::set<int> present(voxels.begin(), voxels.end());
  for (int label : present)
    if (label != 0 && !names.count(label))
    {
      vtkErrorMacro("Label " << label
                             << " of the image has no row in the tissue table: add a row "
                                "(Label, Tissue) for every label of the image.");
      return 0;
    }

  int largest = present.empty() ? 0 : *present.rbegin();
  if (!names.empty())
    largest = std::max(largest, names.rbegin()->first);
  vtkNew<vtkStringArray> tissueNames;
  tissueNames->SetName("TissueNames");
  tissueNames->SetNumberOfValues(largest + 1);
  for (int label = 0; label <= largest; ++label)
  {
    auto it = names.find(label);
    tissueNames->SetValue(
      label, it != names.end() ? it->second : (label == 0 ? "Background" : std::string()));
  }
  output->ShallowCopy(input);
  output->GetFieldData()->RemoveArray("TissueNames");
  output->GetFieldData()->AddArray(tissueNames);
  return 1;
}

void vtkAssignTissueNames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
}
