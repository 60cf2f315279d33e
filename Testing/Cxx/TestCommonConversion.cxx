// The adapters' conversion layer (Filters/Common): VTK tet grids <-> pamtk::TetMesh with the
// orientation, flat-tet and material checks every adapter relies on, images <-> grids.
#include "pamtkImageConversion.h"
#include "pamtkLandmarkConversion.h"
#include "pamtkTetMeshConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
/// Two tets sharing the face (1, 2, 3): the first right-handed, the second left-handed.
vtkNew<vtkUnstructuredGrid> TwoTets()
{
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> p;
  for (const auto& x :
    { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } })
    p->InsertNextPoint(x.data());
  g->SetPoints(p);
  const vtkIdType a[4] = { 0, 1, 2, 3 }, b[4] = { 4, 1, 2, 3 };
  g->InsertNextCell(VTK_TETRA, 4, a);
  g->InsertNextCell(VTK_TETRA, 4, b);
  vtkNew<vtkIntArray> m;
  m->SetName("Material");
  m->InsertNextValue(2);
  m->InsertNextValue(5);
  g->GetCellData()->AddArray(m);
  return g;
}
}

TEST(CommonConversion, ReadOrientsAndScales)
{
  auto g = TwoTets();
  pamtk::TetMesh mesh;
  std::string error;
  pamtk::TetReadOptions o;
  o.LengthUnit = 1e-3;
  ASSERT_TRUE(pamtk::ReadTetMesh(g, mesh, error, o)) << error;
  ASSERT_EQ(mesh.Tets.size(), 2u);
  EXPECT_EQ(mesh.Materials[1], 5);
  EXPECT_DOUBLE_EQ(mesh.Points[4][0], 1e-3);
  for (std::size_t t = 0; t < 2; ++t)
    EXPECT_GT(pamtk::MeasureTet(mesh, t).SixVolume, 0.0) << t;
  // As it is, without orienting: the second stays left-handed.
  o.Orient = false;
  o.FlatIsError = false;
  ASSERT_TRUE(pamtk::ReadTetMesh(g, mesh, error, o));
  EXPECT_LT(pamtk::MeasureTet(mesh, 1).SixVolume, 0.0);
}

TEST(CommonConversion, ReadErrorsNameTheCell)
{
  pamtk::TetMesh mesh;
  std::string error;
  {
    auto g = TwoTets();
    g->GetPoints()->SetPoint(4, 0.5, 0.5, 0.0); // on the shared face's plane
    vtkNew<vtkStringArray> names;
    names->SetName("TissueNames");
    for (const char* n : { "", "", "", "", "", "Fat" })
      names->InsertNextValue(n);
    g->GetFieldData()->AddArray(names);
    EXPECT_FALSE(pamtk::ReadTetMesh(g, mesh, error));
    EXPECT_NE(error.find("Cell 1 (Material 5 'Fat') is flat"), std::string::npos) << error;
  }
  {
    auto g = TwoTets();
    g->GetCellData()->RemoveArray("Material");
    EXPECT_FALSE(pamtk::ReadTetMesh(g, mesh, error));
    EXPECT_NE(error.find("cell data Material"), std::string::npos) << error;
    pamtk::TetReadOptions none;
    none.MaterialArray = nullptr;
    EXPECT_TRUE(pamtk::ReadTetMesh(g, mesh, error, none)) << error;
    EXPECT_TRUE(mesh.Materials.empty());
  }
  {
    auto g = TwoTets();
    const vtkIdType tri[3] = { 0, 1, 2 };
    g->InsertNextCell(VTK_TRIANGLE, 3, tri);
    vtkIntArray::SafeDownCast(g->GetCellData()->GetArray("Material"))->InsertNextValue(1);
    EXPECT_FALSE(pamtk::ReadTetMesh(g, mesh, error));
    EXPECT_NE(error.find("Cell 2 is not a linear tetrahedron"), std::string::npos) << error;
  }
  {
    auto g = TwoTets();
    g->GetPoints()->SetPoint(0, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    EXPECT_FALSE(pamtk::ReadTetMesh(g, mesh, error));
    EXPECT_NE(error.find("Point 0 of the input is not finite"), std::string::npos) << error;
  }
  vtkNew<vtkUnstructuredGrid> empty;
  EXPECT_FALSE(pamtk::ReadTetMesh(empty, mesh, error));
  EXPECT_NE(error.find("no cells"), std::string::npos);
}

TEST(CommonConversion, ReadsEveryStorageAlike)
{
  // Float points and 32-bit cell arrays (as XML readers give them) read as doubles and 64 bits.
  auto reference = TwoTets();
  pamtk::TetMesh expected, mesh;
  std::string error;
  ASSERT_TRUE(pamtk::ReadTetMesh(reference, expected, error)) << error;
  auto g = TwoTets();
  vtkNew<vtkPoints> asFloat;
  asFloat->SetDataTypeToFloat();
  for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p)
    asFloat->InsertNextPoint(g->GetPoint(p));
  g->SetPoints(asFloat);
  vtkNew<vtkCellArray> cells32;
  cells32->DeepCopy(g->GetCells());
  ASSERT_TRUE(cells32->ConvertTo32BitStorage());
  ASSERT_FALSE(cells32->IsStorage64Bit());
  g->SetCells(VTK_TETRA, cells32);
  ASSERT_EQ(g->GetPoints()->GetDataType(), VTK_FLOAT);
  ASSERT_TRUE(pamtk::ReadTetMesh(g, mesh, error)) << error;
  EXPECT_EQ(mesh.Tets, expected.Tets);
  EXPECT_EQ(mesh.Points, expected.Points); // the corners are exact in float
  EXPECT_EQ(mesh.Materials, expected.Materials);

  // Broken cell arrays: a point id outside the points, a tetrahedron of three points.
  {
    auto bad = TwoTets();
    const vtkIdType ids[4] = { 0, 1, 2, 9 };
    bad->InsertNextCell(VTK_TETRA, 4, ids);
    vtkIntArray::SafeDownCast(bad->GetCellData()->GetArray("Material"))->InsertNextValue(1);
    EXPECT_FALSE(pamtk::ReadTetMesh(bad, mesh, error));
    EXPECT_NE(
      error.find("Cell 2 has the point id 9, outside the input's 5 points"), std::string::npos)
      << error;
  }
  {
    auto bad = TwoTets();
    const vtkIdType ids[3] = { 0, 1, 2 };
    bad->InsertNextCell(VTK_TETRA, 3, ids);
    vtkIntArray::SafeDownCast(bad->GetCellData()->GetArray("Material"))->InsertNextValue(1);
    EXPECT_FALSE(pamtk::ReadTetMesh(bad, mesh, error));
    EXPECT_NE(error.find("Cell 2 is a tetrahedron of 3 points"), std::string::npos) << error;
  }
}

TEST(CommonConversion, WriteRoundTripAndImageGrids)
{
  auto g = TwoTets();
  pamtk::TetMesh mesh;
  std::string error;
  ASSERT_TRUE(pamtk::ReadTetMesh(g, mesh, error));
  vtkNew<vtkUnstructuredGrid> out;
  pamtk::WriteTetMesh(mesh, out);
  EXPECT_EQ(out->GetNumberOfCells(), 2);
  EXPECT_EQ(out->GetCellType(1), VTK_TETRA);
  EXPECT_EQ(out->GetCellData()->GetScalars()->GetTuple1(1), 5.0);
  pamtk::TetMesh back;
  ASSERT_TRUE(pamtk::ReadTetMesh(out, back, error));
  EXPECT_EQ(back.Tets, mesh.Tets);

  vtkNew<vtkImageData> image;
  image->SetExtent(2, 5, 0, 3, -1, 1);
  image->SetOrigin(10.0, 0.0, 0.0);
  image->SetSpacing(0.5, 2.0, 3.0);
  const pamtk::GridGeometry grid = pamtk::GridOfImage(image);
  EXPECT_EQ(grid.Dimensions, (std::array<int, 3>{ 4, 4, 3 }));
  EXPECT_DOUBLE_EQ(grid.Origin[0], 11.0);
  EXPECT_DOUBLE_EQ(grid.Origin[2], -3.0);
  vtkNew<vtkImageData> copy;
  pamtk::SetImageGrid(copy, grid);
  double x[3];
  copy->GetPoint(0, x);
  EXPECT_DOUBLE_EQ(x[0], 11.0);
  EXPECT_EQ(copy->GetNumberOfPoints(), 48);
}

TEST(CommonConversion, LandmarksAsNamedVertices)
{
  vtkNew<vtkPolyData> out;
  pamtk::WriteLandmarks(
    { { "RightHand", { 1.0, 2.0, 3.0 } }, { "RightFoot", { 4.0, 5.0, 6.0 } } }, out);
  ASSERT_EQ(out->GetNumberOfPoints(), 2);
  EXPECT_EQ(out->GetNumberOfVerts(), 2);
  auto* names = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("Name"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(1), "RightFoot");
  EXPECT_DOUBLE_EQ(out->GetPoint(1)[2], 6.0);
}

TEST(CommonConversion, PlaceInImageMirrorsKeepOrientation)
{
  pamtk::TetMesh mesh;
  mesh.Points = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 0, 0, 2 } };
  mesh.Tets = { { 0, 1, 2, 3 } };
  vtkNew<vtkImageData> image;
  image->SetExtent(1, 4, 0, 3, 0, 3);
  image->SetOrigin(10.0, 0.0, 0.0);
  image->SetSpacing(-2.0, 2.0, 2.0); // mirrored in x
  pamtk::PlaceInImage(mesh, image);
  // (index - extent start) x |spacing| = 0 at the extent's first voxel: x = 10 + 1 x (-2).
  EXPECT_DOUBLE_EQ(mesh.Points[0][0], 8.0);
  EXPECT_DOUBLE_EQ(mesh.Points[1][0], 6.0);
  EXPECT_GT(pamtk::MeasureTet(mesh, 0).SixVolume, 0.0);
}
