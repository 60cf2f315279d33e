// vtkLabelImageTetrahedralMesher: volumes per material against the voxels, orientation, the
// image's origin and spacing, the size table, bad input.
#include "vtkCGALImageReader.h"
#include "vtkLabelImageTetrahedralMesher.h"
#include "vtkTetrahedralMeshQuality.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTable.h"
#include "vtkTetra.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVariant.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>

namespace
{
/// Two concentric balls (labels 2 inside 1) centred at the origin, radii 15 and 25 mm, 1.5 mm
/// voxels, the image origin off zero.
vtkNew<vtkImageData> Balls()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(40, 40, 40);
  image->SetSpacing(1.5, 1.5, 1.5);
  image->SetOrigin(-29.25, -29.25, -29.25);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* s = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    s->SetValue(p, r2 < 15.0 * 15.0 ? 2 : r2 < 25.0 * 25.0 ? 1 : 0);
  }
  return image;
}

std::map<int, double> Volumes(vtkUnstructuredGrid* mesh, double& smallest)
{
  std::map<int, double> v;
  smallest = 1e300;
  auto* material = vtkIntArray::SafeDownCast(mesh->GetCellData()->GetArray("Material"));
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double p[4][3];
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    for (int i = 0; i < 4; ++i)
      mesh->GetPoint(ids[i], p[i]);
    // vtkTetra's orientation: positive when the fourth point is on the side of the normal of
    // (p0, p1, p2) by the right-hand rule.
    const double vol = vtkTetra::ComputeVolume(p[0], p[1], p[2], p[3]);
    smallest = std::min(smallest, vol);
    v[material->GetValue(c)] += vol;
  }
  return v;
}
}

TEST(LabelImageTetrahedralMesher, BallsVolumesAndOrientation)
{
  vtkNew<vtkImageData> image = Balls();
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputData(image);
  // Surface within h / 3 of the interfaces, facets and cells of 2 and 2.7 voxels.
  mesher->SetFacetDistance(0.5);
  mesher->SetFacetSize(3.0);
  mesher->SetDefaultCellSize(4.0);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  ASSERT_GT(mesh->GetNumberOfCells(), 100);
  EXPECT_EQ(mesh->GetCellType(0), VTK_TETRA);
  double smallest;
  const auto volumes = Volumes(mesh, smallest);
  EXPECT_GT(smallest, 0.0) << "every tet positively oriented";
  // Voxel counts times the voxel volume.
  std::map<int, double> voxels;
  auto* s = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    if (s->GetTuple1(p) > 0)
      voxels[int(s->GetTuple1(p))] += 1.5 * 1.5 * 1.5;
  for (const auto& [label, volume] : voxels)
  {
    std::cout << "measured: label " << label << " mesh " << volumes.at(label) << " mm^3, voxels "
              << volume << " mm^3\n";
    EXPECT_NEAR(volumes.at(label), volume, 0.03 * volume) << "label " << label;
  }
  double bounds[6];
  mesh->GetBounds(bounds);
  for (int d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(bounds[2 * d], -25.0, 1.5);
    EXPECT_NEAR(bounds[2 * d + 1], 25.0, 1.5);
  }
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(mesh);
  quality->SetTetQualityMeasureToMinAngle();
  quality->Update();
  double range[2];
  quality->GetOutput()->GetCellData()->GetArray("Quality")->GetRange(range);
  std::cout << "measured: min dihedral (vtkMeshQuality) " << range[0] << " deg\n";
  EXPECT_GE(range[0], 10.0);
}

TEST(LabelImageTetrahedralMesher, SizeTableRefinesOneMaterial)
{
  vtkNew<vtkImageData> image = Balls();
  vtkNew<vtkTable> table;
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  vtkNew<vtkDoubleArray> size;
  size->SetName("CellSize");
  label->InsertNextValue(1);
  size->InsertNextValue(12.0);
  label->InsertNextValue(2);
  size->InsertNextValue(2.5);
  table->AddColumn(label);
  table->AddColumn(size);
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputData(0, image);
  mesher->SetInputData(1, table);
  mesher->Update();
  auto* material =
    vtkIntArray::SafeDownCast(mesher->GetOutput()->GetCellData()->GetArray("Material"));
  int inner = 0, outer = 0;
  for (vtkIdType c = 0; c < material->GetNumberOfTuples(); ++c)
    (material->GetValue(c) == 2 ? inner : outer)++;
  std::cout << "measured: inner ball (size 2.5) " << inner << " tets, shell (size 12) " << outer
            << " tets\n";
  // The inner ball is a fifth of the volume but finely meshed.
  EXPECT_GT(inner, outer);
}

TEST(LabelImageTetrahedralMesher, BadInputIsAnError)
{
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  vtkNew<vtkImageData> empty;
  mesher->SetInputData(empty);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);

  vtkNew<vtkImageData> background = Balls();
  background->GetPointData()->GetScalars()->Fill(0);
  mesher->SetInputData(background);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);

  vtkNew<vtkImageData> fractional = Balls();
  vtkNew<vtkFloatArray> f;
  f->SetName("labels");
  f->SetNumberOfTuples(fractional->GetNumberOfPoints());
  f->Fill(1.5);
  fractional->GetPointData()->SetScalars(f);
  mesher->SetInputData(fractional);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);

  vtkNew<vtkImageData> image = Balls();
  vtkNew<vtkTable> table; // label 2 missing
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  label->InsertNextValue(1);
  vtkNew<vtkDoubleArray> size;
  size->SetName("CellSize");
  size->InsertNextValue(5.0);
  table->AddColumn(label);
  table->AddColumn(size);
  mesher->SetInputData(0, image);
  mesher->SetInputData(1, table);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);
}

TEST(TetrahedralMeshQuality, KnownAnswersAndPerMaterialReport)
{
  // A regular tet (dihedral 70.53 deg everywhere, radius ratio 1) of material 1 and the
  // corner tet (54.74..90 deg) of material 2, inverted.
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (const auto& p : { std::array<double, 3>{ 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 },
         { -1, -1, 1 }, { 5, 0, 0 }, { 6, 0, 0 }, { 5, 1, 0 }, { 5, 0, 1 } })
    points->InsertNextPoint(p.data());
  grid->SetPoints(points);
  const vtkIdType regular[4] = { 0, 2, 1, 3 }, corner[4] = { 4, 6, 5, 7 }; // +, -
  grid->InsertNextCell(VTK_TETRA, 4, regular);
  grid->InsertNextCell(VTK_TETRA, 4, corner);
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  material->InsertNextValue(1);
  material->InsertNextValue(2);
  grid->GetCellData()->AddArray(material);
  vtkNew<vtkTetrahedralMeshQuality> quality;
  quality->SetInputData(grid);
  quality->Update();
  auto* out = vtkUnstructuredGrid::SafeDownCast(quality->GetOutputDataObject(0));
  vtkDataArray* minAngle = out->GetCellData()->GetArray("MinDihedralAngle");
  vtkDataArray* maxAngle = out->GetCellData()->GetArray("MaxDihedralAngle");
  vtkDataArray* ratio = out->GetCellData()->GetArray("RadiusRatio");
  EXPECT_NEAR(minAngle->GetTuple1(0), 70.5288, 1e-3);
  EXPECT_NEAR(maxAngle->GetTuple1(0), 70.5288, 1e-3);
  EXPECT_NEAR(ratio->GetTuple1(0), 1.0, 1e-9);
  EXPECT_NEAR(minAngle->GetTuple1(1), 54.7356, 1e-3);
  EXPECT_NEAR(maxAngle->GetTuple1(1), 90.0, 1e-9);
  auto* summary = vtkTable::SafeDownCast(quality->GetOutputDataObject(1));
  ASSERT_EQ(summary->GetNumberOfRows(), 2);
  EXPECT_EQ(summary->GetValueByName(0, "Inverted").ToInt(), 0);
  EXPECT_EQ(summary->GetValueByName(1, "Inverted").ToInt(), 1);
  auto* histogram = vtkTable::SafeDownCast(quality->GetOutputDataObject(2));
  EXPECT_EQ(histogram->GetNumberOfRows(), 18);
  EXPECT_EQ(histogram->GetValueByName(14, "Material_1").ToInt(), 1); // 70.5 in [70, 75)
  EXPECT_EQ(histogram->GetValueByName(10, "Material_2").ToInt(), 1); // 54.7 in [50, 55)
  EXPECT_EQ(histogram->GetValueByName(14, "All").ToInt(), 1);

  vtkNew<vtkUnstructuredGrid> empty;
  quality->SetInputData(empty);
  EXPECT_EQ(quality->GetExecutive()->Update(), 0);
}

TEST(CGALImageReader, ReadsTheLiver)
{
  vtkNew<vtkCGALImageReader> reader;
  reader->SetFileName(PAMTK_TEST_DATA_DIR "/images/liver.inr.gz");
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 438);
  EXPECT_EQ(dims[1], 353);
  EXPECT_EQ(dims[2], 165);
  EXPECT_NEAR(image->GetSpacing()[2], 1.33333, 1e-4);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_EQ(range[1], 255.0);
  reader->Modified(); // a second read gives the same image
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 438 * 353 * 165);
  reader->SetFileName("/nonexistent.inr");
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
}
