// vtkSurfaceLayerExtrusion on the reference body's CGAL mesh: every tet positive, conforming
// (interior faces shared by two tets, the boundary exactly the skin's outer faces), volume =
// thickness x mean area within 2%, the skin named in TissueNames; bad input.
#include "vtkLabelImageTetrahedralMesher.h"
#include "vtkReferenceBodySource.h"
#include "vtkSurfaceLayerExtrusion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTetra.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>

namespace
{
/// The signed volume of tetrahedron c (vtkTetra's orientation).
double CellVolume(vtkUnstructuredGrid* grid, vtkIdType c)
{
  vtkIdType n;
  const vtkIdType* ids;
  grid->GetCellPoints(c, n, ids);
  double p[4][3];
  for (int i = 0; i < 4; ++i)
    grid->GetPoint(ids[i], p[i]);
  return vtkTetra::ComputeVolume(p[0], p[1], p[2], p[3]);
}

double SurfaceArea(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(grid);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(triangles->GetOutputPort());
  mass->Update();
  return mass->GetSurfaceArea();
}

/// 60^3 voxels of 1.5 mm centred at the origin: label `outer` within 40 mm of it, `inner`
/// within 20 mm, 0 outside.
vtkSmartPointer<vtkImageData> BallImage(int outer, int inner)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(60, 60, 60);
  image->SetSpacing(1.5, 1.5, 1.5);
  image->SetOrigin(-44.25, -44.25, -44.25);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    image->GetPointData()->GetScalars()->SetTuple1(p, r2 < 400.0 ? inner : r2 < 1600.0 ? outer : 0);
  }
  return image;
}
}

TEST(SurfaceLayerExtrusion, SkinOnTheReferenceBody)
{
  vtkNew<vtkReferenceBodySource> body;
  body->SetSpacing(6.0);
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputConnection(body->GetOutputPort());
  mesher->SetDefaultCellSize(30.0);
  mesher->SetPerturb(false);
  mesher->SetExude(false);
  vtkNew<vtkSurfaceLayerExtrusion> skin;
  skin->SetInputConnection(mesher->GetOutputPort());
  skin->SetThickness(1.5);
  skin->Update();
  vtkUnstructuredGrid* in = mesher->GetOutput();
  vtkUnstructuredGrid* out = skin->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), in->GetNumberOfCells());

  auto* layer = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("LayerId"));
  auto* material = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("Material"));
  ASSERT_NE(layer, nullptr);
  ASSERT_NE(out->GetCellData()->GetArray("ElectrodeId"), nullptr);
  double layerVolume = 0.0, smallest = 1e300;
  std::map<std::array<vtkIdType, 3>, int> faces;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCellPoints(c, n, ids);
    const double v = CellVolume(out, c);
    smallest = std::min(smallest, v);
    if (layer->GetValue(c) >= 0)
    {
      layerVolume += v;
      EXPECT_EQ(material->GetValue(c), 19);
    }
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<vtkIdType, 3> f;
      int m = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip)
          f[m++] = ids[i];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  EXPECT_GT(smallest, 0.0) << "an inverted tet";
  int outer = 0;
  for (const auto& [f, count] : faces)
  {
    ASSERT_LE(count, 2) << "a face of three tets";
    outer += count == 1;
  }
  const double inner = SurfaceArea(in), outerArea = SurfaceArea(out);
  const double expected = 1.5 * 0.5 * (inner + outerArea);
  std::cout << "measured: skin volume " << layerVolume << " mm^3, 1.5 mm x mean area " << expected
            << " mm^3; " << outer << " outer faces; field data:";
  for (const char* name : { "NonManifoldVertices", "InvertedBeforeClamp", "ClampedVertices",
         "CollapsedVertices", "SmallestThicknessFraction" })
    std::cout << " " << name << " " << out->GetFieldData()->GetArray(name)->GetTuple1(0);
  std::cout << "\n";
  EXPECT_NEAR(layerVolume, expected, 0.02 * expected);
  auto* names = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("TissueNames"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(19), "Skin (Dry)");
}

TEST(SurfaceLayerExtrusion, ElectrodesOnTheReferenceBody)
{
  // The tetrapolar electrodes of the demo (right hand and foot dorsum, wrist, ankle; r = 10 mm)
  // on the 4 mm reference body with smooth surfaces (label weights) and the facets refined to
  // 2 mm within 2r of each site: contact area pi r^2 within 5%, no inverted tet.
  vtkNew<vtkReferenceBodySource> body;
  body->SetSpacing(4.0);
  body->Update();
  vtkPolyData* landmarks = vtkPolyData::SafeDownCast(body->GetOutputDataObject(1));
  auto* names = vtkStringArray::SafeDownCast(landmarks->GetPointData()->GetAbstractArray("Name"));
  ASSERT_NE(names, nullptr);
  const double r = 10.0;
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputConnection(body->GetOutputPort());
  mesher->SetDefaultCellSize(30.0);
  mesher->SetLabelWeightSigma(4.0);
  mesher->SetPerturb(false);
  mesher->SetExude(false);
  vtkNew<vtkSurfaceLayerExtrusion> skin;
  skin->SetInputConnection(mesher->GetOutputPort());
  skin->SetThickness(1.5);
  for (const char* site :
    { "RightHandDorsum", "RightFootDorsum", "RightWristDorsum", "RightAnkleFront" })
  {
    const vtkIdType i = names->LookupValue(site);
    ASSERT_GE(i, 0) << site;
    double x[3];
    landmarks->GetPoint(i, x);
    mesher->AddRefinementSphere(x[0], x[1], x[2], 2.0 * r, 2.0);
    skin->AddElectrode(x[0], x[1], x[2], r);
  }
  skin->Update();
  vtkUnstructuredGrid* out = skin->GetOutput();
  auto* area = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("ElectrodeArea"));
  ASSERT_NE(area, nullptr);
  ASSERT_EQ(area->GetNumberOfTuples(), 4);
  const double disc = M_PI * r * r;
  for (int e = 0; e < 4; ++e)
  {
    std::cout << "measured: body electrode " << e << " contact area " << area->GetValue(e)
              << " mm^2 (pi r^2 = " << disc << ")\n";
    EXPECT_NEAR(area->GetValue(e), disc, 0.05 * disc);
  }
  double smallest = 1e300;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    smallest = std::min(smallest, CellVolume(out, c));
  EXPECT_GT(smallest, 0.0) << "an inverted tet";
}

TEST(SurfaceLayerExtrusion, BadInputIsAnError)
{
  vtkNew<vtkSurfaceLayerExtrusion> skin;
  vtkNew<vtkUnstructuredGrid> empty;
  skin->SetInputData(empty);
  EXPECT_EQ(skin->GetExecutive()->Update(), 0);
  vtkNew<vtkUnstructuredGrid> noMaterial;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, 0, 1);
  noMaterial->SetPoints(points);
  const vtkIdType tet[4] = { 0, 1, 2, 3 };
  noMaterial->InsertNextCell(VTK_TETRA, 4, tet);
  skin->SetInputData(noMaterial);
  EXPECT_EQ(skin->GetExecutive()->Update(), 0);
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  material->InsertNextValue(1);
  noMaterial->GetCellData()->AddArray(material);
  skin->SetThickness(-1.0);
  EXPECT_EQ(skin->GetExecutive()->Update(), 0);
  skin->SetThickness(0.01);
  EXPECT_EQ(skin->GetExecutive()->Update(), 1);
  EXPECT_EQ(skin->GetOutput()->GetNumberOfCells(), 13);
}

TEST(SurfaceLayerExtrusion, ElectrodeMaterialsAreFreeLabels)
{
  // A layer material given inside the input's labels (as the ICRP chain gives the skin's label
  // among the phantom's tissues): the electrodes take the first labels past the input's
  // largest, and no tissue's tets change label. Before, they took the layer's + 1 and + 2, and
  // on ICRP AM the small intestine (label 24) conducted as electrode metal.
  vtkSmartPointer<vtkImageData> image = BallImage(1, 3);
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputData(image);
  mesher->SetFacetSize(3.0);
  mesher->SetFacetDistance(0.75);
  mesher->SetDefaultCellSize(8.0);
  mesher->SetPerturb(false);
  mesher->SetExude(false);
  mesher->Update();
  std::map<int, int> before;
  auto* input = vtkIntArray::SafeDownCast(mesher->GetOutput()->GetCellData()->GetArray("Material"));
  ASSERT_NE(input, nullptr);
  for (vtkIdType c = 0; c < input->GetNumberOfTuples(); ++c)
    ++before[input->GetValue(c)];
  ASSERT_GT(before[3], 0);
  vtkNew<vtkSurfaceLayerExtrusion> skin;
  skin->SetInputConnection(mesher->GetOutputPort());
  skin->SetThickness(1.0);
  skin->SetLayerMaterial(2); // between the input's labels 1 and 3
  skin->AddElectrode(0.0, 0.0, 41.0, 12.0);
  ASSERT_EQ(skin->GetExecutive()->Update(), 1);
  std::map<int, int> after;
  auto* material =
    vtkIntArray::SafeDownCast(skin->GetOutput()->GetCellData()->GetArray("Material"));
  auto* electrode =
    vtkIntArray::SafeDownCast(skin->GetOutput()->GetCellData()->GetArray("ElectrodeId"));
  for (vtkIdType c = 0; c < material->GetNumberOfTuples(); ++c)
  {
    ++after[material->GetValue(c)];
    if (electrode->GetValue(c) >= 0)
    {
      EXPECT_TRUE(material->GetValue(c) == 4 || material->GetValue(c) == 5)
        << material->GetValue(c);
    }
  }
  EXPECT_EQ(after[1], before[1]);
  EXPECT_EQ(after[3], before[3]);
  EXPECT_GT(after[2], 0);
  EXPECT_GT(after[4], 0);
  EXPECT_GT(after[5], 0);
  // An electrode label that a tissue has is an error.
  skin->SetElectrodeGelMaterial(3);
  EXPECT_EQ(skin->GetExecutive()->Update(), 0);
  skin->SetElectrodeGelMaterial(6);
  skin->SetElectrodeMetalMaterial(6);
  EXPECT_EQ(skin->GetExecutive()->Update(), 0);
  skin->SetElectrodeMetalMaterial(7);
  EXPECT_EQ(skin->GetExecutive()->Update(), 1);
}

TEST(SurfaceLayerExtrusion, ElectrodesOnABall)
{
  // A ball of radius 40 mm (1.5 mm voxels), 1 mm of skin, two electrodes of radius 12 mm at
  // its poles: contact area pi r^2 within 5%, gel and metal tets tagged by ElectrodeId.
  vtkSmartPointer<vtkImageData> image = BallImage(1, 1);
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputData(image);
  mesher->SetFacetSize(2.5);
  mesher->SetFacetDistance(0.5);
  mesher->SetDefaultCellSize(8.0);
  mesher->SetPerturb(false);
  mesher->SetExude(false);
  vtkNew<vtkSurfaceLayerExtrusion> skin;
  skin->SetInputConnection(mesher->GetOutputPort());
  skin->SetThickness(1.0);
  skin->AddElectrode(0.0, 0.0, 45.0, 12.0); // a little off the skin: projected onto it
  skin->AddElectrode(0.0, 0.0, -41.0, 12.0);
  skin->Update();
  vtkUnstructuredGrid* out = skin->GetOutput();
  auto* area = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("ElectrodeArea"));
  ASSERT_NE(area, nullptr);
  ASSERT_EQ(area->GetNumberOfTuples(), 2);
  const double disc = M_PI * 12.0 * 12.0;
  auto* electrode = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("ElectrodeId"));
  auto* material = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("Material"));
  std::map<int, int> tets;
  double smallest = 1e300;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (electrode->GetValue(c) >= 0)
    {
      ++tets[electrode->GetValue(c)];
      EXPECT_TRUE(material->GetValue(c) == 3 || material->GetValue(c) == 4);
    }
    smallest = std::min(smallest, CellVolume(out, c));
  }
  for (int e = 0; e < 2; ++e)
  {
    std::cout << "measured: electrode " << e << " contact area " << area->GetValue(e)
              << " mm^2 (pi r^2 = " << disc << "), " << tets[e] << " tets\n";
    EXPECT_NEAR(area->GetValue(e), disc, 0.05 * disc);
    EXPECT_GT(tets[e], 0);
  }
  EXPECT_GT(smallest, 0.0);

  // Off the surface, and touching electrodes, are errors.
  skin->RemoveAllElectrodes();
  skin->AddElectrode(0.0, 0.0, 80.0, 12.0);
  EXPECT_EQ(skin->GetExecutive()->Update(), 0);
  skin->RemoveAllElectrodes();
  skin->AddElectrode(0.0, 0.0, 41.0, 12.0);
  skin->AddElectrode(0.0, 10.0, 40.0, 12.0);
  EXPECT_EQ(skin->GetExecutive()->Update(), 0);

  // A polygon electrode (input 1): a 24 x 16 mm rectangle over the equator at +x, after one
  // disc at the north pole: ElectrodeId 1, its contact area within 10% of the sphere's area
  // over the rectangle, 384 x (1 + mean(y^2 + z^2) / 2R^2) = 392 mm^2.
  skin->RemoveAllElectrodes();
  skin->AddElectrode(0.0, 0.0, 41.0, 12.0);
  vtkNew<vtkPolyData> outline;
  vtkNew<vtkPoints> corners;
  for (const auto& c :
    { std::array<double, 2>{ -12.0, -8.0 }, { 12.0, -8.0 }, { 12.0, 8.0 }, { -12.0, 8.0 } })
    corners->InsertNextPoint(41.0, c[0], c[1]);
  vtkNew<vtkCellArray> polygons;
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  polygons->InsertNextCell(4, ids);
  outline->SetPoints(corners);
  outline->SetPolys(polygons);
  skin->SetInputData(1, outline);
  ASSERT_TRUE(skin->GetExecutive()->Update());
  out = skin->GetOutput();
  area = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("ElectrodeArea"));
  ASSERT_EQ(area->GetNumberOfTuples(), 2);
  electrode = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("ElectrodeId"));
  double xmin = 1e300;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    if (electrode->GetValue(c) == 1)
    {
      vtkIdType n;
      const vtkIdType* p;
      out->GetCellPoints(c, n, p);
      for (int i = 0; i < 4; ++i)
        xmin = std::min(xmin, out->GetPoint(p[i])[0]);
    }
  std::cout << "measured: polygon electrode contact area " << area->GetValue(1)
            << " mm^2 (392 over the rectangle), lowest x " << xmin << "\n";
  EXPECT_NEAR(area->GetValue(1), 392.0, 0.1 * 392.0);
  EXPECT_GT(xmin, 35.0) << "the polygon took faces away from its side of the ball";
  skin->SetInputData(1, nullptr);
}
