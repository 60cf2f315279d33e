#include "vtkPiecewiseAffineImageWarp.h"

#include "pamtkImageConversion.h"

#include "PlaneWarp.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <cmath>
#include <exception>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPiecewiseAffineImageWarp);

namespace pp = pamtk::personalization;

vtkPiecewiseAffineImageWarp::vtkPiecewiseAffineImageWarp()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
}

vtkPiecewiseAffineImageWarp::~vtkPiecewiseAffineImageWarp()
{
  this->SetArrayName(nullptr);
}

int vtkPiecewiseAffineImageWarp::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 2)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkPiecewiseAffineImageWarp::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

int vtkPiecewiseAffineImageWarp::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* geometry = inputVector[2]->GetNumberOfInformationObjects() > 0
    ? inputVector[2]->GetInformationObject(0)
    : nullptr;
  int extent[6];
  double origin[3], spacing[3];
  if (geometry)
  {
    geometry->Get(SDDP::WHOLE_EXTENT(), extent);
    geometry->Get(vtkDataObject::ORIGIN(), origin);
    geometry->Get(vtkDataObject::SPACING(), spacing);
  }
  else if (this->OutputExtent[1] >= this->OutputExtent[0] &&
    this->OutputExtent[3] >= this->OutputExtent[2] &&
    this->OutputExtent[5] >= this->OutputExtent[4])
  {
    std::copy(this->OutputExtent, this->OutputExtent + 6, extent);
    std::copy(this->OutputOrigin, this->OutputOrigin + 3, origin);
    std::copy(this->OutputSpacing, this->OutputSpacing + 3, spacing);
  }
  else
  {
    in->Get(SDDP::WHOLE_EXTENT(), extent);
    in->Get(vtkDataObject::ORIGIN(), origin);
    in->Get(vtkDataObject::SPACING(), spacing);
  }
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* out = outputVector->GetInformationObject(port);
    out->Set(SDDP::WHOLE_EXTENT(), extent, 6);
    out->Set(vtkDataObject::ORIGIN(), origin, 3);
    out->Set(vtkDataObject::SPACING(), spacing, 3);
  }
  return 1;
}

int vtkPiecewiseAffineImageWarp::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  for (int port : { 0, 2 })
    if (inputVector[port]->GetNumberOfInformationObjects() > 0)
    {
      vtkInformation* in = inputVector[port]->GetInformationObject(0);
      // The whole reference image (any voxel may be needed); the geometry input's extent too.
      in->Set(SDDP::UPDATE_EXTENT(), in->Get(SDDP::WHOLE_EXTENT()), 6);
    }
  return 1;
}

namespace
{
struct ControlPoint
{
  int Plane;
  double Patient[3], Reference[3];
};

/// Control points from a vtkPolyData (points + ReferencePosition [+ PlaneId]) or a vtkTable.
bool ReadControlPoints(vtkDataObject* data, std::vector<ControlPoint>& points, std::string& error)
{
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    vtkDataArray* reference = poly->GetPointData()->GetArray("ReferencePosition");
    if (!reference || reference->GetNumberOfComponents() != 3)
    {
      error = "The control points (vtkPolyData) need point data ReferencePosition with 3 "
              "components: each patient point's paired reference position.";
      return false;
    }
    vtkDataArray* plane = poly->GetPointData()->GetArray("PlaneId");
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
    {
      ControlPoint p;
      poly->GetPoint(i, p.Patient);
      reference->GetTuple(i, p.Reference);
      p.Plane = plane ? int(plane->GetComponent(i, 0)) : -1;
      points.push_back(p);
    }
    return true;
  }
  auto* table = vtkTable::SafeDownCast(data);
  const char* names[7] = { "PlaneId", "PatientX", "PatientY", "PatientZ", "ReferenceX",
    "ReferenceY", "ReferenceZ" };
  vtkAbstractArray* columns[7];
  for (int c = 0; c < 7; ++c)
    if (!table || !(columns[c] = table->GetColumnByName(names[c])))
    {
      error = std::string("The control point table has no column ") + names[c] +
        " (columns: PlaneId, PatientX, PatientY, PatientZ, ReferenceX, ReferenceY, ReferenceZ).";
      return false;
    }
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    ControlPoint p;
    double v[7];
    for (int c = 0; c < 7; ++c)
    {
      bool ok = false;
      v[c] = columns[c]->GetVariantValue(r).ToDouble(&ok);
      if (!ok)
      {
        error = "Row " + std::to_string(r) + " of the control point table: column " + names[c] +
          " is not a number.";
        return false;
      }
    }
    p.Plane = int(v[0]);
    for (int d = 0; d < 3; ++d)
    {
      p.Patient[d] = v[1 + d];
      p.Reference[d] = v[4 + d];
    }
    points.push_back(p);
  }
  return true;
}

/// Points grouped into planes (by PlaneId, else by patient z); each plane's z must agree.
bool GroupIntoPlanes(const std::vector<ControlPoint>& points, std::vector<pp::ControlPlane>& planes,
  std::string& error)
{
  std::map<double, std::vector<const ControlPoint*>> groups;
  for (const ControlPoint& p : points)
  {
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(p.Patient[d]) || !std::isfinite(p.Reference[d]))
      {
        error = "A control point is not finite (NaN or infinite coordinates).";
        return false;
      }
    groups[p.Plane >= 0 ? double(p.Plane) : p.Patient[2]].push_back(&p);
  }
  for (const auto& [key, members] : groups)
  {
    pp::ControlPlane plane;
    plane.PatientPosition = members.front()->Patient[2];
    plane.ReferencePosition = members.front()->Reference[2];
    for (const ControlPoint* p : members)
    {
      if (std::abs(p->Patient[2] - plane.PatientPosition) >
          1e-6 * (1.0 + std::abs(plane.PatientPosition)) ||
        std::abs(p->Reference[2] - plane.ReferencePosition) >
          1e-6 * (1.0 + std::abs(plane.ReferencePosition)))
      {
        error = "The control points of one plane have different z (patient " +
          std::to_string(p->Patient[2]) + " vs " + std::to_string(plane.PatientPosition) +
          ", reference " + std::to_string(p->Reference[2]) + " vs " +
          std::to_string(plane.ReferencePosition) +
          "): control planes are z = const; give each plane's points one patient and one "
          "reference z (or PlaneId).";
        return false;
      }
      plane.Patient.push_back({ p->Patient[0], p->Patient[1] });
      plane.Reference.push_back({ p->Reference[0], p->Reference[1] });
    }
    planes.push_back(plane);
  }
  return true;
}

bool Axial(vtkImageData* image)
{
  vtkMatrix3x3* m = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (m->GetElement(r, c) != (r == c ? 1.0 : 0.0))
        return false;
  return true;
}

void AddPerPlane(vtkFieldData* fd, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (double v : values)
    a->InsertNextValue(v);
  fd->AddArray(a);
}
}

namespace
{
/// Per plane: inverted triangles before and after untangling, auxiliary points, min det J; the
/// 3D fold figures and the blend's repair.
void WritePlaneReport(vtkFieldData* fd, const pp::PlaneWarp& warp, const pp::WarpReport& report)
{
  std::vector<double> before, after, auxiliary, minDet;
  for (const pp::PlaneMap& map : warp.Maps())
  {
    before.push_back(map.InvertedBefore);
    after.push_back(map.InvertedAfter);
    auxiliary.push_back(map.AuxiliaryPoints);
    minDet.push_back(map.MinDetJ);
  }
  AddPerPlane(fd, "InvertedTrianglesBefore", before);
  AddPerPlane(fd, "InvertedTrianglesAfter", after);
  AddPerPlane(fd, "AuxiliaryPoints", auxiliary);
  AddPerPlane(fd, "MinimumDetJ", minDet);
  AddPerPlane(fd, "MinimumJacobian3D", { report.MinJacobian3D });
  AddPerPlane(fd, "FoldedVoxels", { double(report.FoldedVoxels) });
  AddPerPlane(fd, "LinearBlendMinimumDetJ", { warp.LinearBlendMinDetJ() });
  double foldedSlices = 0.0, repairedSlices = 0.0;
  for (const pp::PlaneWarp::PairRepair& pair : warp.Repairs())
  {
    foldedSlices += pair.FoldedSlices;
    repairedSlices += pair.RepairedSlices;
  }
  AddPerPlane(fd, "FoldedBlendSlices", { foldedSlices });
  AddPerPlane(fd, "RepairedSlices", { repairedSlices });
}

/// The planes' triangulations (output 2): patient positions with their reference positions,
/// vertex kinds, each triangle's plane and det J.
void WriteTriangulations(const pp::PlaneWarp& warp, vtkPolyData* triangulations)
{
  vtkNew<vtkPoints> vertices;
  vtkNew<vtkDoubleArray> reference;
  reference->SetName("ReferencePosition");
  reference->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> kind;
  kind->SetName("VertexKind");
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIntArray> planeId;
  planeId->SetName("PlaneId");
  vtkNew<vtkDoubleArray> detJ;
  detJ->SetName("DetJ");
  for (std::size_t k = 0; k < warp.Maps().size(); ++k)
  {
    const pp::PlaneMap& map = warp.Maps()[k];
    const pp::ControlPlane& plane = warp.Planes()[k];
    const vtkIdType first = vertices->GetNumberOfPoints();
    for (std::size_t v = 0; v < map.Patient.size(); ++v)
    {
      vertices->InsertNextPoint(map.Patient[v][0], map.Patient[v][1], plane.PatientPosition);
      reference->InsertNextTuple3(
        map.Reference[v][0], map.Reference[v][1], plane.ReferencePosition);
      kind->InsertNextValue(int(map.Kinds[v]));
    }
    for (std::size_t t = 0; t < map.Triangles.size(); ++t)
    {
      const vtkIdType ids[3] = { first + map.Triangles[t][0], first + map.Triangles[t][1],
        first + map.Triangles[t][2] };
      triangles->InsertNextCell(3, ids);
      planeId->InsertNextValue(int(k));
      // A triangle flat to rounding has no area and no meaningful det J.
      detJ->InsertNextValue(map.IsFlat(t) ? std::nan("") : map.DetJ(t));
    }
  }
  triangulations->SetPoints(vertices);
  triangulations->SetPolys(triangles);
  triangulations->GetPointData()->AddArray(reference);
  triangulations->GetPointData()->AddArray(kind);
  triangulations->GetCellData()->AddArray(planeId);
  triangulations->GetCellData()->AddArray(detJ);
}
}

vtkDataArray* vtkPiecewiseAffineImageWarp::CheckInputs(vtkImageData* input, vtkImageData* geometry,
  vtkDataObject* controls, std::vector<pamtk::personalization::ControlPlane>& planes)
{
  if (!Axial(input) || (geometry && !Axial(geometry)))
  {
    vtkErrorMacro("The image has a direction matrix other than the identity: the warp works on "
                  "axis-aligned images with z the body axis; resample first (vtkImageReslice).");
    return nullptr;
  }
  const bool named = this->ArrayName && *this->ArrayName;
  vtkDataArray* values =
    named ? input->GetPointData()->GetArray(this->ArrayName) : input->GetPointData()->GetScalars();
  if (!values || values->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The input has no one-component array "
      << (named ? this->ArrayName : "(active scalars)")
      << " to warp: set ArrayName or the active point scalars.");
    return nullptr;
  }
  std::vector<ControlPoint> points;
  std::string error;
  if (!controls)
  {
    vtkErrorMacro("No control points: connect a vtkPolyData or vtkTable of control points to "
                  "input 1 (see the class description).");
    return nullptr;
  }
  if (!ReadControlPoints(controls, points, error) || !GroupIntoPlanes(points, planes, error))
  {
    vtkErrorMacro(<< error);
    return nullptr;
  }
  if (planes.empty())
  {
    vtkErrorMacro("The control points are empty: give at least 3 points on one plane.");
    return nullptr;
  }

  if (!std::isfinite(this->AuxiliaryGridSpacing))
  {
    vtkErrorMacro("AuxiliaryGridSpacing is NaN or infinite: give a spacing >= 0 (0: automatic).");
    return nullptr;
  }
  if (!(this->OutsideValue >= values->GetDataTypeMin() &&
        this->OutsideValue <= values->GetDataTypeMax()))
  {
    vtkErrorMacro("OutsideValue " << this->OutsideValue << " is not a value of the image's type "
                                  << values->GetDataTypeAsString() << " ("
                                  << values->GetDataTypeMin() << " .. " << values->GetDataTypeMax()
                                  << "): give one in that range.");
    return nullptr;
  }
  return values;
}

int vtkPiecewiseAffineImageWarp::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkDataObject* controls = inputVector[1]->GetInformationObject(0)
    ? inputVector[1]->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT())
    : nullptr;
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkImageData* field = vtkImageData::GetData(outputVector, 1);
  vtkPolyData* triangulations = vtkPolyData::GetData(outputVector, 2);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input image is empty: give a reference vtkImageData.");
    return 0;
  }
  std::vector<pp::ControlPlane> planes;
  vtkDataArray* values =
    this->CheckInputs(input, vtkImageData::GetData(inputVector[2]), controls, planes);
  if (!values)
    return 0;

  int inExtent[6];
  input->GetExtent(inExtent);
  const pp::VolumeGrid in = pamtk::GridOfExtent(inExtent, input->GetOrigin(), input->GetSpacing());
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  double origin[3], spacing[3];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  outInfo->Get(vtkDataObject::ORIGIN(), origin);
  outInfo->Get(vtkDataObject::SPACING(), spacing);
  const pp::VolumeGrid grid = pamtk::GridOfExtent(extent, origin, spacing);
  pp::PlaneMapOptions options;
  options.AuxiliaryGridSpacing = this->AuxiliaryGridSpacing;
  std::unique_ptr<pp::PlaneWarp> warp;
  try
  {
    warp = std::make_unique<pp::PlaneWarp>(planes, grid, options, this->RepairBlend);
  }
  catch (const std::invalid_argument& e)
  {
    vtkErrorMacro("Control points: " << e.what());
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("The warp's maps could not be built: " << e.what());
    return 0;
  }
  this->UpdateProgress(0.2);

  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  vtkSmartPointer<vtkDataArray> warped = vtk::TakeSmartPointer(values->NewInstance());
  warped->SetName(values->GetName());
  warped->SetNumberOfTuples(vtkIdType(grid.Count()));
  std::vector<double> displacement(this->ProduceDisplacementField ? 3 * grid.Count() : 0);
  pp::WarpReport report;
  const bool linear = this->Interpolation == LINEAR;
  switch (values->GetDataType())
  {
    vtkTemplateMacro(report = warp->Warp(static_cast<const VTK_TT*>(values->GetVoidPointer(0)), in,
                       static_cast<VTK_TT*>(warped->GetVoidPointer(0)), linear,
                       static_cast<VTK_TT>(this->OutsideValue),
                       displacement.empty() ? nullptr : displacement.data()));
    default:
      vtkErrorMacro("The array " << values->GetName() << " has an unsupported type.");
      return 0;
  }
  output->GetPointData()->SetScalars(warped);
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  this->UpdateProgress(0.9);

  WritePlaneReport(output->GetFieldData(), *warp, report);
  if (report.FoldedVoxels > 0)
    vtkWarningMacro(<< report.FoldedVoxels
                    << " voxels fold between planes (3D Jacobian <= 0, smallest "
                    << report.MinJacobian3D << ") "
                    << (this->RepairBlend
                           ? "after the repair of the blend"
                           : "in the linear blend: turn RepairBlend on, add a plane between "
                             "them or move their points")
                    << ".");

  if (this->ProduceDisplacementField)
  {
    field->SetExtent(extent);
    field->SetOrigin(origin);
    field->SetSpacing(spacing);
    vtkNew<vtkDoubleArray> d;
    d->SetName("Displacement");
    d->SetNumberOfComponents(3);
    d->SetNumberOfTuples(vtkIdType(grid.Count()));
    std::copy(displacement.begin(), displacement.end(), d->GetPointer(0));
    field->GetPointData()->SetScalars(d);
  }
  else
    field->Initialize();

  WriteTriangulations(*warp, triangulations);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPiecewiseAffineImageWarp::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(active scalars)") << "\n"
     << indent << "Interpolation: " << (this->Interpolation == LINEAR ? "LINEAR" : "NEAREST")
     << "\n"
     << indent << "OutsideValue: " << this->OutsideValue << "\n"
     << indent << "AuxiliaryGridSpacing: " << this->AuxiliaryGridSpacing << "\n"
     << indent << "ProduceDisplacementField: " << this->ProduceDisplacementField << "\n"
     << indent << "RepairBlend: " << this->RepairBlend << "\n"
     << indent << "OutputOrigin: " << this->OutputOrigin[0] << " " << this->OutputOrigin[1] << " "
     << this->OutputOrigin[2] << "\n"
     << indent << "OutputSpacing: " << this->OutputSpacing[0] << " " << this->OutputSpacing[1]
     << " " << this->OutputSpacing[2] << "\n"
     << indent << "OutputExtent: " << this->OutputExtent[0] << " " << this->OutputExtent[1] << " "
     << this->OutputExtent[2] << " " << this->OutputExtent[3] << " " << this->OutputExtent[4] << " "
     << this->OutputExtent[5] << "\n";
}
