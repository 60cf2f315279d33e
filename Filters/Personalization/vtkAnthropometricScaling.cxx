#include "vtkAnthropometricScaling.h"

#include "BodyParts.h"
#include "pamtkImageConversion.h"

#include "pamtkInputChecks.h"

#include "PartScaling.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkAnthropometricScaling);

int vtkAnthropometricScaling::GetNumberOfDefaultParts()
{
  return pamtk::DefaultBodyPartCount;
}

double vtkAnthropometricScaling::GetDefaultPartBorder(int i)
{
  return i >= 0 && i <= pamtk::DefaultBodyPartCount ? pamtk::DefaultBodyPartBorders[std::size_t(i)]
                                                    : -1.0;
}

const char* vtkAnthropometricScaling::GetDefaultPartName(int i)
{
  return i >= 0 && i < pamtk::DefaultBodyPartCount ? pamtk::DefaultBodyPartNames[std::size_t(i)]
                                                   : "";
}

namespace pp = pamtk::personalization;

struct vtkAnthropometricScaling::vtkInternals
{
  std::unique_ptr<pp::PartScaling> Plan;
  vtkMTimeType Built = 0; // the largest of the input's and the filter's MTime at the build
};

vtkAnthropometricScaling::vtkAnthropometricScaling()
  : Internals(new vtkInternals)
{
}

vtkAnthropometricScaling::~vtkAnthropometricScaling()
{
  this->SetArrayName(nullptr);
  delete this->Internals;
}

namespace
{
vtkDataArray* LabelArray(vtkImageData* image, const char* name)
{
  const bool named = name && *name;
  vtkDataArray* a =
    named ? image->GetPointData()->GetArray(name) : image->GetPointData()->GetScalars();
  return a && a->GetNumberOfComponents() == 1 ? a : nullptr;
}

template <class T>
void Survey(const T* labels, const pp::VolumeGrid& g, std::array<double, 2>& extent,
  std::array<double, 2>& centroid)
{
  extent = pp::BodyExtent(labels, g);
  double sx = 0.0, sy = 0.0, n = 0.0;
  for (int k = 0; k < g.Dimensions[2]; ++k)
    for (int j = 0; j < g.Dimensions[1]; ++j)
      for (int i = 0; i < g.Dimensions[0]; ++i)
        if (labels[(std::size_t(k) * g.Dimensions[1] + j) * g.Dimensions[0] + i] != T(0))
        {
          sx += g.Origin[0] + i * g.Spacing[0];
          sy += g.Origin[1] + j * g.Spacing[1];
          n += 1.0;
        }
  centroid = { sx / n, sy / n };
}
}

/// The scaling of `input` by the current settings; throws std::invalid_argument.
static std::unique_ptr<pp::PartScaling> Plan(vtkImageData* input, const char* arrayName,
  const std::vector<double>& patientParts, const std::vector<double>& userParts, bool centroid,
  const double axis[2], double blend)
{
  if (!input || input->GetNumberOfPoints() == 0)
    throw std::invalid_argument("the input image is empty: give a labeled vtkImageData");
  vtkMatrix3x3* m = input->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (m->GetElement(r, c) != (r == c ? 1.0 : 0.0))
        throw std::invalid_argument("the image has a direction matrix other than the identity: "
                                    "resample it axis-aligned first (vtkImageReslice)");
  vtkDataArray* labels = LabelArray(input, arrayName);
  if (!labels)
    throw std::invalid_argument("the input has no one-component label array: set ArrayName or "
                                "the active point scalars");
  const pp::VolumeGrid g = pamtk::GridOfImage(input);
  std::array<double, 2> extent{ 0.0, 0.0 }, bodyCentroid{ 0.0, 0.0 };
  switch (labels->GetDataType())
  {
    vtkTemplateMacro(
      Survey(static_cast<const VTK_TT*>(labels->GetVoidPointer(0)), g, extent, bodyCentroid));
    default:
      throw std::invalid_argument("the label array has an unsupported type");
  }
  const std::array<double, 2> center =
    centroid ? bodyCentroid : std::array<double, 2>{ axis[0], axis[1] };
  std::vector<pp::BodyPart> parts;
  if (!userParts.empty())
  {
    if (!patientParts.empty())
      throw std::invalid_argument("both user parts (AddPart) and patient values of the default "
                                  "parts (AddPatientPart) are set: use one");
    for (std::size_t i = 0; i + 4 < userParts.size(); i += 5)
    {
      pp::BodyPart p;
      p.ReferenceBottom = userParts[i];
      p.ReferenceTop = userParts[i + 1];
      p.PatientHeight = userParts[i + 2];
      p.WidthX = userParts[i + 3];
      p.WidthY = userParts[i + 4];
      parts.push_back(p);
    }
  }
  else
  {
    parts = pp::DefaultParts(extent[0], extent[1]);
    if (!patientParts.empty())
    {
      if (patientParts.size() != 3 * parts.size())
        throw std::invalid_argument("AddPatientPart was called " +
          std::to_string(patientParts.size() / 3) + " times: give all " +
          std::to_string(parts.size()) +
          " default parts (Feet, Shanks, Thighs, Pelvis, Trunk, Neck, Head) or none");
      for (std::size_t i = 0; i < parts.size(); ++i)
      {
        parts[i].PatientHeight = patientParts[3 * i];
        parts[i].WidthX = patientParts[3 * i + 1];
        parts[i].WidthY = patientParts[3 * i + 2];
      }
    }
  }
  return std::make_unique<pp::PartScaling>(parts, g, center, blend);
}

int vtkAnthropometricScaling::UpdatePlan(vtkImageData* input)
{
  const vtkMTimeType now = std::max(input ? input->GetMTime() : 0, this->GetMTime());
  if (this->Internals->Plan && this->Internals->Built == now)
    return 1;
  this->Internals->Plan.reset();
  if (std::string error; (input && !pamtk::ValidImageGeometry(input, error)) ||
      !pamtk::FiniteParameters(
        { { "BlendLength", this->BlendLength }, { "BodyAxis[0]", this->BodyAxis[0] },
          { "BodyAxis[1]", this->BodyAxis[1] } },
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  try
  {
    this->Internals->Plan = Plan(input, this->ArrayName, this->PatientParts, this->Parts,
      this->UseBodyCentroid, this->BodyAxis, this->BlendLength);
  }
  catch (const std::invalid_argument& e)
  {
    vtkErrorMacro("Anthropometric scaling: " << e.what() << ".");
    return 0;
  }
  this->Internals->Built = now;
  return 1;
}

int vtkAnthropometricScaling::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The output grid depends on the body (its extent, its centroid): bring the input up to date.
  vtkAlgorithm* upstream = this->GetInputAlgorithm(0, 0);
  if (!upstream)
    return 0;
  upstream->UpdateWholeExtent();
  if (!this->UpdatePlan(vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0))))
    return 0;
  const pp::VolumeGrid& o = this->Internals->Plan->Output();
  int extent[6] = { 0, o.Dimensions[0] - 1, 0, o.Dimensions[1] - 1, 0, o.Dimensions[2] - 1 };
  vtkInformation* out = outputVector->GetInformationObject(0);
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  out->Set(vtkDataObject::ORIGIN(), o.Origin.data(), 3);
  out->Set(vtkDataObject::SPACING(), o.Spacing.data(), 3);
  return 1;
}

int vtkAnthropometricScaling::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

int vtkAnthropometricScaling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!this->UpdatePlan(input))
    return 0;
  const pp::PartScaling* plan = this->Internals->Plan.get();
  const pp::VolumeGrid& o = plan->Output();
  pamtk::SetImageGrid(output, o);
  vtkDataArray* labels = LabelArray(input, this->ArrayName);
  vtkSmartPointer<vtkDataArray> scaled = vtk::TakeSmartPointer(labels->NewInstance());
  scaled->SetName(labels->GetName());
  scaled->SetNumberOfTuples(vtkIdType(o.Count()));
  switch (labels->GetDataType())
  {
    vtkTemplateMacro(plan->Scale(static_cast<const VTK_TT*>(labels->GetVoidPointer(0)),
      static_cast<VTK_TT*>(scaled->GetVoidPointer(0)), VTK_TT(0)));
  }
  output->GetPointData()->SetScalars(scaled);
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkStringArray> names;
  names->SetName("PartNames");
  for (const pp::BodyPart& p : plan->Parts())
    names->InsertNextValue(p.Name.empty() ? "Part" : p.Name);
  vtkNew<vtkDoubleArray> borders;
  borders->SetName("PatientBorders");
  for (double z : plan->PatientBorders())
    borders->InsertNextValue(z);
  vtkNew<vtkDoubleArray> referenceBorders;
  referenceBorders->SetName("ReferenceBorders");
  vtkNew<vtkDoubleArray> widths;
  widths->SetName("PartWidthFactors");
  widths->SetNumberOfComponents(2);
  for (const pp::BodyPart& p : plan->Parts())
  {
    referenceBorders->InsertNextValue(p.ReferenceBottom);
    widths->InsertNextTuple2(p.WidthX, p.WidthY);
  }
  referenceBorders->InsertNextValue(plan->Parts().back().ReferenceTop);
  vtkNew<vtkDoubleArray> axis;
  axis->SetName("BodyAxis");
  axis->SetNumberOfComponents(2);
  axis->InsertNextTuple2(plan->Axis()[0], plan->Axis()[1]);
  for (vtkAbstractArray* a :
    std::initializer_list<vtkAbstractArray*>{ names, borders, referenceBorders, widths, axis })
    output->GetFieldData()->AddArray(a);
  return 1;
}

void vtkAnthropometricScaling::AddPatientPart(double height, double widthX, double widthY)
{
  this->PatientParts.insert(this->PatientParts.end(), { height, widthX, widthY });
  this->Modified();
}

void vtkAnthropometricScaling::RemoveAllPatientParts()
{
  if (!this->PatientParts.empty())
  {
    this->PatientParts.clear();
    this->Modified();
  }
}

void vtkAnthropometricScaling::AddPart(
  double bottom, double top, double height, double widthX, double widthY)
{
  this->Parts.insert(this->Parts.end(), { bottom, top, height, widthX, widthY });
  this->Modified();
}

void vtkAnthropometricScaling::RemoveAllParts()
{
  if (!this->Parts.empty())
  {
    this->Parts.clear();
    this->Modified();
  }
}

void vtkAnthropometricScaling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(active scalars)") << "\n"
     << indent << "PatientParts: " << this->PatientParts.size() / 3 << "\n"
     << indent << "Parts: " << this->Parts.size() / 5 << "\n"
     << indent << "BodyAxis: " << this->BodyAxis[0] << " " << this->BodyAxis[1] << "\n"
     << indent << "UseBodyCentroid: " << this->UseBodyCentroid << "\n"
     << indent << "BlendLength: " << this->BlendLength << "\n";
}
