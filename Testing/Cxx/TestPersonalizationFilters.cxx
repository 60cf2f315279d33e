// vtkPiecewiseAffineImageWarp and vtkAnthropometricScaling through VTK: control points as a
// vtkTable, the output grid from an information input, trilinear intensities reproducing an
// affine ramp exactly, the displacement field; the scaling's part heights; bad input.
#include "vtkAnthropometricScaling.h"
#include "vtkPiecewiseAffineImageWarp.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
/// A 41 x 41 x 9 image, 1 mm, origin (-20, -20, 0): float scalars f = 2x + 3y + z + 100.
vtkSmartPointer<vtkImageData> Ramp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(41, 41, 9);
  image->SetOrigin(-20.0, -20.0, 0.0);
  vtkNew<vtkFloatArray> f;
  f->SetName("intensity");
  f->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    f->SetValue(p, float(2.0 * x[0] + 3.0 * x[1] + x[2] + 100.0));
  }
  image->GetPointData()->SetScalars(f);
  return image;
}

/// The control point table of one plane at z (patient = reference scaled by `s` about 0).
vtkSmartPointer<vtkTable> Table(double z, double s, int plane = 0)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const char* name :
    { "PlaneId", "PatientX", "PatientY", "PatientZ", "ReferenceX", "ReferenceY", "ReferenceZ" })
  {
    vtkNew<vtkDoubleArray> c;
    c->SetName(name);
    table->AddColumn(c);
  }
  for (int a = 0; a < 8; ++a)
  {
    const double x = 12.0 * std::cos(a * M_PI / 4.0), y = 12.0 * std::sin(a * M_PI / 4.0);
    table->InsertNextBlankRow();
    const double row[7] = { double(plane), s * x, s * y, z, x, y, z };
    for (int c = 0; c < 7; ++c)
      table->SetValue(table->GetNumberOfRows() - 1, c, row[c]);
  }
  return table;
}
}

TEST(PiecewiseAffineImageWarp, LinearInterpolationReproducesAnAffineRamp)
{
  // Patient = 1.2 x reference in-plane: inside the points' ring the reference position is
  // x / 1.2, so the warped ramp is 2x/1.2 + 3y/1.2 + z + 100 exactly (trilinear of a linear field).
  auto image = Ramp();
  vtkNew<vtkPiecewiseAffineImageWarp> warp;
  warp->SetInputData(image);
  warp->SetInputData(1, Table(4.0, 1.2));
  warp->SetInterpolation(vtkPiecewiseAffineImageWarp::LINEAR);
  warp->SetProduceDisplacementField(true);
  ASSERT_TRUE(warp->GetExecutive()->Update());
  vtkImageData* out = warp->GetOutput();
  auto* f = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  ASSERT_NE(f, nullptr);
  double worst = 0.0;
  int checked = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double x[3];
    out->GetPoint(p, x);
    if (std::hypot(x[0], x[1]) > 1.2 * 12.0 * std::cos(M_PI / 8.0) - 1e-9)
      continue;
    ++checked;
    worst = std::max(
      worst, std::abs(f->GetValue(p) - (2.0 * x[0] / 1.2 + 3.0 * x[1] / 1.2 + x[2] + 100.0)));
  }
  std::cout << "measured: " << checked << " voxels, largest error " << worst << "\n";
  EXPECT_GT(checked, 1500);
  EXPECT_LT(worst, 1e-4);
  // The displacement field: reference - output position.
  vtkImageData* field = vtkImageData::SafeDownCast(warp->GetOutputDataObject(1));
  vtkDataArray* d = field->GetPointData()->GetArray("Displacement");
  ASSERT_NE(d, nullptr);
  const vtkIdType centre = field->ComputePointId(std::array<int, 3>{ 30, 20, 4 }.data());
  double x[3];
  field->GetPoint(centre, x);
  EXPECT_NEAR(d->GetComponent(centre, 0), x[0] / 1.2 - x[0], 1e-12);
  EXPECT_NEAR(d->GetComponent(centre, 2), 0.0, 1e-12);
  EXPECT_NEAR(out->GetFieldData()->GetArray("MinimumJacobian3D")->GetTuple1(0), 1.0 / 1.44, 1e-9);
}

TEST(PiecewiseAffineImageWarp, OutputGridFromAnInformationInput)
{
  auto image = Ramp();
  vtkNew<vtkImageData> patient; // a finer, shifted grid
  patient->SetDimensions(61, 61, 5);
  patient->SetSpacing(0.5, 0.5, 2.0);
  patient->SetOrigin(-15.0, -15.0, 0.0);
  patient->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkPiecewiseAffineImageWarp> warp;
  warp->SetInputData(image);
  warp->SetInputData(1, Table(4.0, 1.0));
  warp->SetInputData(2, patient);
  ASSERT_TRUE(warp->GetExecutive()->Update());
  vtkImageData* out = warp->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  EXPECT_EQ(dims[0], 61);
  EXPECT_EQ(dims[2], 5);
  EXPECT_DOUBLE_EQ(out->GetSpacing()[0], 0.5);
  // Identity points: each output voxel takes the input's nearest voxel.
  double x[3];
  const vtkIdType p = out->ComputePointId(std::array<int, 3>{ 10, 20, 2 }.data());
  out->GetPoint(p, x);
  const double nearest = 2.0 * std::floor(x[0] + 0.5) + 3.0 * std::floor(x[1] + 0.5) + x[2] + 100.0;
  EXPECT_NEAR(out->GetPointData()->GetScalars()->GetTuple1(p), nearest, 1e-5);
}

TEST(PiecewiseAffineImageWarp, BadInputIsAnError)
{
  auto image = Ramp();
  vtkNew<vtkPiecewiseAffineImageWarp> warp;
  warp->SetInputData(image);
  // A vtkPolyData without ReferencePosition.
  vtkNew<vtkPolyData> bare;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 4);
  bare->SetPoints(points);
  warp->SetInputData(1, bare);
  EXPECT_EQ(warp->GetExecutive()->Update(), 0);
  // One plane whose points have two patient z.
  auto table = Table(4.0, 1.0);
  table->SetValue(3, 3, 5.0);
  warp->SetInputData(1, table);
  EXPECT_EQ(warp->GetExecutive()->Update(), 0);
  // A missing column.
  auto partial = Table(4.0, 1.0);
  partial->RemoveColumnByName("ReferenceY");
  warp->SetInputData(1, partial);
  EXPECT_EQ(warp->GetExecutive()->Update(), 0);
  // A rotated image.
  warp->SetInputData(1, Table(4.0, 1.0));
  auto rotated = Ramp();
  const double m[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  rotated->SetDirectionMatrix(m);
  warp->SetInputData(rotated);
  EXPECT_EQ(warp->GetExecutive()->Update(), 0);
  // And the good case still works.
  warp->SetInputData(image);
  EXPECT_EQ(warp->GetExecutive()->Update(), 1);
}

TEST(AnthropometricScaling, UserPartsTakeThePatientHeights)
{
  // A column of labels 1 (z 10..49) and 2 (z 50..89), 1 mm: two parts scaled to 55 and 30 mm,
  // the lower one 1.5x wider in x.
  vtkNew<vtkImageData> image;
  image->SetDimensions(30, 20, 100);
  image->SetOrigin(-14.5, -9.5, 0.0);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const bool inside = std::abs(x[0]) < 5.0 && std::abs(x[1]) < 5.0 && x[2] >= 10.0 && x[2] < 90.0;
    labels->SetValue(p, inside ? (x[2] < 50.0 ? 1 : 2) : 0);
  }
  image->GetPointData()->SetScalars(labels);
  vtkNew<vtkAnthropometricScaling> scaling;
  scaling->SetInputData(image);
  scaling->AddPart(9.5, 49.5, 55.0, 1.5, 1.0);
  scaling->AddPart(49.5, 89.5, 30.0, 1.0, 1.0);
  ASSERT_TRUE(scaling->GetExecutive()->Update());
  vtkImageData* out = scaling->GetOutput();
  int count[3] = { 0, 0, 0 }, dims[3];
  out->GetDimensions(dims);
  for (int k = 0; k < dims[2]; ++k)
  {
    bool seen[3] = { false, false, false };
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        seen[int(out->GetScalarComponentAsDouble(i, j, k, 0))] = true;
    count[1] += seen[1];
    count[2] += seen[2];
  }
  std::cout << "measured: part heights " << count[1] << " and " << count[2] << " mm\n";
  EXPECT_NEAR(count[1], 55, 1);
  EXPECT_NEAR(count[2], 30, 1);
  auto* borders = out->GetFieldData()->GetArray("PatientBorders");
  ASSERT_NE(borders, nullptr);
  EXPECT_DOUBLE_EQ(borders->GetTuple1(2) - borders->GetTuple1(0), 85.0);
  // The lower part is 1.5 x 10 = 15 mm wide in x (blended to 10 near the border).
  int wide = 0;
  const int k = int(std::lround(30.0 - out->GetOrigin()[2]));
  for (int i = 0; i < dims[0]; ++i)
    wide += out->GetScalarComponentAsDouble(i, dims[1] / 2, k, 0) == 1.0;
  EXPECT_NEAR(wide, 15, 1);

  scaling->AddPart(89.5, 80.0, 10.0, 1.0, 1.0); // a part upside down
  EXPECT_EQ(scaling->GetExecutive()->Update(), 0);
  scaling->RemoveAllParts();
  scaling->AddPatientPart(100.0, 1.0, 1.0); // one of seven default parts
  EXPECT_EQ(scaling->GetExecutive()->Update(), 0);
}
