#include "vtkICRPPhantomReader.h"

#include "pamtkImageConversion.h"
#include "pamtkLandmarkConversion.h"

#include "ICRPPhantom.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <filesystem>
#include <set>
#include <sstream>

namespace pa = pamtk::anatomy;

vtkStandardNewMacro(vtkICRPPhantomReader);

namespace
{
bool Given(const char* s)
{
  return s && *s;
}
}

vtkICRPPhantomReader::vtkICRPPhantomReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

int vtkICRPPhantomReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

vtkICRPPhantomReader::~vtkICRPPhantomReader()
{
  this->SetDirectoryName(nullptr);
  this->SetFileName(nullptr);
  this->SetPhantom(nullptr);
  this->SetOrganFileName(nullptr);
  this->SetOrganTissueFileName(nullptr);
}

namespace
{
/// A FileName naming one of the slice files (`*.g4dat`, as ParaView's file dialog gives) stands
/// for its folder.
bool IsSliceFile(const char* file)
{
  const std::size_t n = Given(file) ? std::strlen(file) : 0;
  return n > 6 && std::strcmp(file + n - 6, ".g4dat") == 0;
}

/// The phantom's name from the settings, or "" with `error` saying what to set.
std::string PhantomName(
  const char* directory, const char* file, const char* phantom, std::string& error)
{
  if (Given(directory) == Given(file))
  {
    error = Given(directory)
      ? "Both DirectoryName and FileName are set: give one (the slices' folder or AM.dat/AF.dat)."
      : "No DirectoryName or FileName: give the folder of the AM_slice*.g4dat / AF_slice*.g4dat "
        "files or the path of AM.dat / AF.dat.";
    return "";
  }
  std::string name = Given(phantom) ? phantom : "";
  if (!name.empty() && name != "AM" && name != "AF")
  {
    error = "Phantom '" + name + "' is neither AM nor AF.";
    return "";
  }
  const std::string found =
    Given(directory) ? pa::PhantomOfSlices(directory) : pa::PhantomOfFileName(file);
  if (name.empty())
    name = found;
  if (name.empty())
    error = Given(directory)
      ? std::string("No AM_slice1.g4dat or AF_slice1.g4dat in ") + directory +
        ": give the folder of the slices."
      : std::string("Cannot tell AM from AF by the name of ") + file + ": set Phantom.";
  return name;
}
}

int vtkICRPPhantomReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  std::string error;
  const std::string name = PhantomName(this->DirectoryName, this->FileName, this->Phantom, error);
  if (name.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const pa::ICRPGeometry g = pa::PublishedGeometry(name);
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, g.Dimensions[0] - 1, 0, g.Dimensions[1] - 1, 0, g.Dimensions[2] - 1 };
  const double origin[3] = { 0.5 * g.Spacing[0], 0.5 * g.Spacing[1], 0.5 * g.Spacing[2] };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::SPACING(), g.Spacing.data(), 3);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkICRPPhantomReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* landmarks = vtkPolyData::GetData(outputVector, 1);
  std::string error;
  const std::string name = PhantomName(this->DirectoryName, this->FileName, this->Phantom, error);
  if (name.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const bool fromSlices = Given(this->DirectoryName) || IsSliceFile(this->FileName);
  const std::string path = Given(this->DirectoryName) ? std::string(this->DirectoryName)
    : fromSlices ? std::filesystem::path(this->FileName).parent_path().string()
                 : std::string(this->FileName);
  pa::ICRPPhantom phantom;
  std::vector<pa::ICRPOrgan> organs;
  pa::OrganTissues tissues;
  try
  {
    const std::string organFile = Given(this->OrganFileName)
      ? std::string(this->OrganFileName)
      : pa::FindOrganTable(path, fromSlices, name);
    if (organFile.empty())
    {
      vtkErrorMacro("No " << name << "_organs.dat beside " << path
                          << " or in ICRP's layout (../P110_data_V1.2/" << name
                          << "/): set OrganFileName.");
      return 0;
    }
    organs = pa::ReadOrganTable(organFile);
    tissues = Given(this->OrganTissueFileName) ? pa::ReadOrganTissues(this->OrganTissueFileName)
                                               : pa::ShippedOrganTissues();
    this->UpdateProgress(0.05);
    phantom =
      fromSlices ? pa::ReadSlices(path, name) : pa::ReadArray(path, pa::PublishedGeometry(name));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(0.8);

  // Every organ id in the data: in the organ table (or the end slices' skin), and mapped.
  try
  {
    pa::CheckOrganIds(phantom, organs, tissues);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const std::vector<std::string> organNames = pa::OrganNames(organs);

  // The landmarks on the phantom as published (on its skin, where a skin layer's outer surface
  // comes when RemoveSkin takes the skin voxels out).
  std::vector<pa::ICRPLandmark> found;
  std::string landmarkError;
  try
  {
    found = pa::FindLandmarks(phantom);
  }
  catch (const std::exception& e)
  {
    landmarkError = e.what();
  }
  const std::size_t removedSkin =
    this->RemoveSkin ? pa::ClearTissue(phantom, tissues, "Skin (Dry)") : 0;

  const pa::ICRPGeometry& g = phantom.Geometry;
  pamtk::SetImageGrid(output, g);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetNumberOfTuples(vtkIdType(phantom.Organs.size()));
  vtkNew<vtkStringArray> tissueNames;
  tissueNames->SetName("TissueNames");
  if (this->MergeTissues)
  {
    std::vector<std::string> byLabel;
    try
    {
      const std::vector<std::uint8_t> merged = pa::MergeTissues(phantom, tissues, byLabel);
      std::copy(merged.begin(), merged.end(), labels->GetPointer(0));
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
    labels->SetName("Tissue");
    for (const std::string& n : byLabel)
      tissueNames->InsertNextValue(n);
  }
  else
  {
    std::copy(phantom.Organs.begin(), phantom.Organs.end(), labels->GetPointer(0));
    labels->SetName("OrganId");
    int last = 0;
    for (const auto& row : tissues)
      last = std::max(last, row.first);
    for (int id = 0; id <= std::max(last, pa::EndSlicesSkinId); ++id)
    {
      const auto it = tissues.find(id);
      tissueNames->InsertNextValue(it == tissues.end() ? "" : it->second);
    }
    vtkNew<vtkStringArray> names;
    names->SetName("OrganNames");
    for (int id = 0; id < tissueNames->GetNumberOfValues(); ++id)
      names->InsertNextValue(id == 0 ? "Outside" : organNames[std::size_t(id)]);
    output->GetFieldData()->AddArray(names);
  }
  output->GetPointData()->SetScalars(labels);
  output->GetFieldData()->AddArray(tissueNames);
  vtkNew<vtkStringArray> phantomName;
  phantomName->SetName("Phantom");
  phantomName->InsertNextValue(g.Name);
  output->GetFieldData()->AddArray(phantomName);
  if (this->RemoveSkin)
  {
    vtkNew<vtkIdTypeArray> removed;
    removed->SetName("RemovedSkinVoxels");
    removed->InsertNextValue(vtkIdType(removedSkin));
    output->GetFieldData()->AddArray(removed);
  }

  // Output 1: the electrode landmarks.
  pamtk::WriteLandmarks(found, landmarks);
  if (!landmarkError.empty())
    vtkWarningMacro("No landmarks: " << landmarkError);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkICRPPhantomReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DirectoryName: " << (this->DirectoryName ? this->DirectoryName : "(none)")
     << "\n"
     << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n"
     << indent << "Phantom: " << (this->Phantom ? this->Phantom : "(from the files)") << "\n"
     << indent << "OrganFileName: " << (this->OrganFileName ? this->OrganFileName : "(found)")
     << "\n"
     << indent << "OrganTissueFileName: "
     << (this->OrganTissueFileName ? this->OrganTissueFileName : "(shipped)") << "\n"
     << indent << "MergeTissues: " << this->MergeTissues << "\n"
     << indent << "RemoveSkin: " << this->RemoveSkin << "\n";
}
